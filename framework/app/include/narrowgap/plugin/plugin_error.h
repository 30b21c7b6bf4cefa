// A plugin that misbehaved while the host was using it.
//
// The host hands out every backend instance behind a thin checking wrapper
// (framework/app/src/plugin/checked_backends.h): an exception thrown by a plugin,
// a NaN or a result outside the interface's contract (an index out of range, a
// non-finite joint value or waypoint) becomes this error, naming the plugin:
//
//   plugin fcl failed: sphereDistance returned NaN
//
// It is an internal error (exit status 1), not bad input: the study was valid
// and the backend broke its contract.
#pragma once

#include <stdexcept>
#include <string>

namespace narrowgap {

class PluginError : public std::runtime_error {
 public:
  PluginError(std::string plugin, const std::string& message)
      : std::runtime_error("plugin " + plugin + " failed: " + message), plugin_(std::move(plugin)) {}
  // The plugin's name as written in a study's stack, e.g. "fcl".
  const std::string& plugin() const { return plugin_; }

 private:
  std::string plugin_;
};

}  // namespace narrowgap
