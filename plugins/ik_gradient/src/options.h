// Settings of the `gradient` IK plugin, read from the study's
// `stack.ik.options` map in exactly one place (parseOptions).
#pragma once

#include "narrowgap/options.h"

namespace narrowgap::ik_gradient {

struct Options {
  // Cap on the iterations of one solve; the effective limit is the smaller of
  // this and IkProblem::max_iterations.
  int max_iterations = 100;
  // Initial and smallest Levenberg-Marquardt damping of the hard-target step,
  // relative to the diagonal of J H^-1 J^T (dimensionless). Raised tenfold
  // after a rejected step, lowered tenfold after an accepted one.
  double damping = 1e-6;
  // Fraction of the secondary (comfort, balance, obstacle) Gauss-Newton step
  // taken in the null space of the hard targets per iteration, in [0, 1].
  double null_space_gain = 1.0;
  // Once every target is met, the solve stops when the secondary step would
  // lower the objective by less than this (objective units: comfort weight^2 rad^2).
  double null_space_tolerance = 1e-5;
  // Largest change of one joint in one iteration, rad and mm.
  double max_step_rad = 0.35;
  double max_step_mm = 60.0;
  // Weight of the balance penalty (the centre of mass's excess over the
  // margin), per mm; 0 turns balance off. (The hard row that follows a
  // penalty left short weighs 1 per mm, as the targets' mm rows.)
  double balance_weight = 10.0;
  // Below this signed distance (contact, penetration) the repulsive residual
  // of Eq. 3 continues linearly instead of growing as 1/d, mm.
  double min_distance_mm = 1.0;
  // Metric floor for joints without comfort weight, relative to the mean
  // squared comfort weight of the free revolute joints (prismatic joints: the
  // same per (100 mm)^2).
  double regularization = 1e-3;

  // Throws OptionsError naming the first field outside its range (for
  // options built in code; parseOptions checks the ranges as it reads, with
  // the study's place of the value).
  void validate() const;
};

// Reads each key above once, validates, and rejects unknown keys (throws
// OptionsError naming the key).
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::ik_gradient
