// The options of the `ode` collision backend (the `options:` map of its
// stack entry in a study), with their defaults.
#pragma once

#include "narrowgap/options.h"

namespace narrowgap::collision_ode {

struct Options {
  // Cull obstacles with an ODE hash space; false tests every obstacle (a
  // reference for the broad phase).
  bool broadphase = true;
  // Closed meshes are solids (a shape inside one is penetrating); false
  // treats every mesh as a surface.
  bool solid_meshes = true;
  // The first inflation of an unbounded query, mm; it grows fourfold until a
  // contact is found, so it changes the work done, not the answers.
  double margin_mm = 50.0;

  // The range each value must lie in; throws OptionsError naming the key.
  static constexpr double kMinMargin_mm = 1e-3;
  static constexpr double kMaxMargin_mm = 1e6;
  void validate(const PluginOptions& options) const;
};

// Reads every key once, validates, refuses keys it did not read.
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::collision_ode
