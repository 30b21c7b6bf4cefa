// Gets a planner factory out of a plugin library, the way the host does
// (dlopen, narrowgap_plugin_descriptor, version check), so that conformance
// tests exercise the real shared object. The library stays loaded for the
// life of the process.
#pragma once

#include <string>

#include "narrowgap/plugin.h"

namespace narrowgap::conformance {

// Throws std::runtime_error naming the file and the reason when the library
// does not load, lacks the entry point, has another API major version (or a
// newer minor one), or is not a planner plugin.
PlannerFactory plannerFactoryFromPlugin(const std::string& library_path);

// The descriptor of a loaded plugin library (same checks, any kind).
const PluginDescriptor& pluginDescriptor(const std::string& library_path);

}  // namespace narrowgap::conformance
