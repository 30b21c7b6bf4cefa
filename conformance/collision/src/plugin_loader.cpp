// Loads a collision factory from a plugin library file, as the host does.
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>

#include "narrowgap/conformance/collision_suite.h"
#include "narrowgap/plugin.h"

namespace narrowgap::conformance {
namespace {

CollisionFactory openCollisionPlugin(const std::string& plugin_file) {
  // Never closed: instances must not outlive their code.
  void* handle = dlopen(plugin_file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(plugin_file + ": cannot load: " + dlerror());
  using Entry = const PluginDescriptor* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, NARROWGAP_PLUGIN_ENTRY_POINT_NAME));
  if (!entry) throw std::runtime_error(plugin_file + ": no " NARROWGAP_PLUGIN_ENTRY_POINT_NAME);
  const PluginDescriptor* descriptor = entry();
  if (!descriptor || descriptor->api_major != NARROWGAP_API_VERSION_MAJOR ||
      descriptor->api_minor > NARROWGAP_API_VERSION_MINOR) {
    throw std::runtime_error(plugin_file + ": built against another plugin API version");
  }
  if (descriptor->kind != PluginKind::kCollision || !descriptor->create_collision) {
    throw std::runtime_error(plugin_file + ": not a collision plugin");
  }
  return descriptor->create_collision;
}

}  // namespace

CollisionWorldFactory loadCollisionFactory(const std::string& plugin_file, const PluginOptions& options) {
  // Opened on first use, so that a library that cannot be loaded fails the
  // tests that use it (with the reason) instead of the program's start.
  auto once = std::make_shared<std::once_flag>();
  auto create = std::make_shared<CollisionFactory>(nullptr);
  return [plugin_file, options, once, create](const CollisionSetup& setup) {
    std::call_once(*once, [&] { *create = openCollisionPlugin(plugin_file); });
    return (*create)(setup, options);
  };
}

}  // namespace narrowgap::conformance
