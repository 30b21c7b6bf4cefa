#include <dlfcn.h>

#include <stdexcept>

#include "narrowgap/conformance/ik_suite.h"
#include "narrowgap/plugin.h"

namespace narrowgap::conformance {

IkSolverFactory ikFactoryFromPlugin(const std::string& file) {
  // RTLD_LOCAL keeps each plugin's symbols (Ceres, FCL, ...) to itself; the
  // handle is never closed so instances never outlive their code.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load " + file + ": " + dlerror());
  using Entry = const PluginDescriptor* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, NARROWGAP_PLUGIN_ENTRY_POINT_NAME));
  if (!entry) throw std::runtime_error(file + ": no " + NARROWGAP_PLUGIN_ENTRY_POINT_NAME);
  const PluginDescriptor* d = entry();
  if (!d || d->api_major != NARROWGAP_API_VERSION_MAJOR || d->api_minor > NARROWGAP_API_VERSION_MINOR) {
    throw std::runtime_error(file + ": built for another plugin API version");
  }
  if (d->kind != PluginKind::kIk || !d->create_ik) throw std::runtime_error(file + ": not an IK plugin");
  const IkFactory create = d->create_ik;
  return [create](const IkSetup& setup, const PluginOptions& options) { return create(setup, options); };
}

}  // namespace narrowgap::conformance
