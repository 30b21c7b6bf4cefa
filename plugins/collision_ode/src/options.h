// The options of the `ode` collision backend (the `options:` map of its
// stack entry in a study), with their defaults.
#pragma once

#include "narrowgap/collision_backend.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_ode {

// `broadphase` (default true: an ODE hash space) and `solid_meshes`
// (default true), as CollisionBackendOptions documents, and:
struct Options : CollisionBackendOptions {
  // The first inflation of an unbounded query, mm; it grows fourfold until a
  // contact is found, so it changes the work done, not the answers.
  double margin_mm = 50.0;

  // The range margin_mm must lie in.
  static constexpr double kMinMargin_mm = 1e-3;
  static constexpr double kMaxMargin_mm = 1e6;
  // Throws OptionsError naming the first field outside its range (for
  // options built in code; parseOptions checks the range as it reads).
  void validate() const;
};

// Reads every key once, validates, refuses keys it did not read.
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::collision_ode
