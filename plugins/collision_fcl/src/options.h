// The options of the `fcl` collision backend (the `options:` map of its
// stack entry in a study), with their defaults.
#pragma once

#include "narrowgap/collision_backend.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_fcl {

// `broadphase` (default true: an obstacle box tree) and `solid_meshes`
// (default true), as CollisionBackendOptions documents; fcl has no other.
struct Options : CollisionBackendOptions {
  // Throws OptionsError for a field out of its range; both fields are
  // free choices so far, so there is nothing to check.
  void validate() const {}
};

// Reads every key once, validates, refuses keys it did not read.
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::collision_fcl
