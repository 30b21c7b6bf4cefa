#include "narrowgap/conformance/plugin_factory.h"

#include <dlfcn.h>

#include <stdexcept>

namespace narrowgap::conformance {

const PluginDescriptor& pluginDescriptor(const std::string& library_path) {
  // RTLD_NODELETE with no dlclose: code of created instances never goes away.
  void* handle = dlopen(library_path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* error = dlerror();
    throw std::runtime_error(library_path + ": cannot load: " + (error != nullptr ? error : "unknown error"));
  }
  using EntryPoint = const PluginDescriptor* (*)();
  auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, NARROWGAP_PLUGIN_ENTRY_POINT_NAME));
  if (entry == nullptr) throw std::runtime_error(library_path + ": no " NARROWGAP_PLUGIN_ENTRY_POINT_NAME);
  const PluginDescriptor* descriptor = entry();
  if (descriptor == nullptr) throw std::runtime_error(library_path + ": the entry point returned null");
  if (descriptor->api_major != NARROWGAP_API_VERSION_MAJOR || descriptor->api_minor > NARROWGAP_API_VERSION_MINOR) {
    throw std::runtime_error(library_path + ": built for plugin API " + std::to_string(descriptor->api_major) + "." +
                             std::to_string(descriptor->api_minor) + ", this host has " +
                             std::to_string(NARROWGAP_API_VERSION_MAJOR) + "." +
                             std::to_string(NARROWGAP_API_VERSION_MINOR));
  }
  return *descriptor;
}

PlannerFactory plannerFactoryFromPlugin(const std::string& library_path) {
  const PluginDescriptor& descriptor = pluginDescriptor(library_path);
  if (descriptor.kind != PluginKind::kPlanner || descriptor.create_planner == nullptr) {
    throw std::runtime_error(library_path + ": a " + pluginKindName(descriptor.kind) + " plugin, not a planner");
  }
  return descriptor.create_planner;
}

}  // namespace narrowgap::conformance
