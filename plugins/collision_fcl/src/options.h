// The options of the `fcl` collision backend (the `options:` map of its
// stack entry in a study), with their defaults.
#pragma once

#include "narrowgap/options.h"

namespace narrowgap::collision_fcl {

struct Options {
  // Cull obstacles with a box tree; false tests every obstacle exactly (a
  // reference for the broad phase).
  bool broadphase = true;
  // Closed meshes are solids (a shape inside one is penetrating); false
  // treats every mesh as a surface.
  bool solid_meshes = true;

  // Throws OptionsError (through options.fail()) for a value out of its
  // range; parseOptions() calls it. Both fields are free choices so far.
  void validate(const PluginOptions& /*options*/) const {}
};

// Reads every key once, refuses keys it did not read.
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::collision_fcl
