// Options of the `ceres` IK backend, with their defaults and units, parsed
// from a study's `stack.ik.options` in exactly one place (parseOptions).
//
// Weights are chosen for q in rad (revolute) and mm (prismatic), positions in
// mm, and the manikin's comfort weights of order 1 per rad^2: a target residual
// of sqrt(target_weight) per mm makes a 0.1 mm miss cost (0.1 * 100)^2 = 100,
// far above a comfort term of (0.5 rad)^2 = 0.25, so the comfort optimum biases
// the targets by well under a micrometre; the final stage (see ceres_ik.h)
// removes what bias remains.
#pragma once

#include <string>
#include <vector>

#include "narrowgap/options.h"

namespace narrowgap::ik_ceres {

struct Options {
  // Upper bound on the Levenberg-Marquardt iterations of one solve (both
  // stages together); the effective bound is min(this, IkProblem::max_iterations).
  int max_iterations = 100;
  // Weight of a target's position residual, per mm^2 (residual sqrt(w) * mm).
  double target_weight = 1.0e4;
  // Length that turns an orientation error (rad) into a position-like one, mm
  // per rad: 0.1 degree weighs as 0.17 mm.
  double orientation_length_mm = 100.0;
  // Weight of the balance hinge, per mm^2 of horizontal COM excursion beyond
  // the support radius.
  double balance_weight = 10.0;
  // Multiplies eta of the repulsive potential (Eq. 3) for obstacles and for
  // self-collision pairs: 1 keeps the paper's scaling relative to comfort.
  double obstacle_scale = 1.0;
  // Multiplies eta for the self-collision pairs instead, in every stage: the
  // body's own shapes are not traded for target precision. 1e4 makes the
  // potential's slope below distance_floor_mm 100 per mm, as the target's
  // (sqrt(target_weight)), so 1 mm into the thigh costs as 1 mm off the
  // target; at 1 (the obstacles' scale) the forearm went 5 mm into the thigh
  // to reach a fitting at knee height (configs/studies/compression_fitting).
  double self_collision_scale = 1.0e4;
  // Distances below this are continued linearly (mm), so that a touching or
  // penetrating shape is still pushed out with a finite gradient.
  double distance_floor_mm = 1.0;
  // The closest self-collision pairs kept as residuals in one evaluation.
  int self_collision_slots = 8;
  // The first stage stops once every target is met and an accepted step has
  // lowered the cost by less than this fraction: comfort and repulsion need
  // not be optimal to the last digit, and along a trace the next solve goes
  // on from there.
  double soft_relative_tolerance = 1.0e-2;
  // At most this many iterations for the first stage, so that a long walk
  // toward comfort leaves the final stage room to meet the targets.
  int first_stage_iterations = 10;
  // When the first stage misses a target, a second stage multiplies comfort,
  // balance and repulsion by this factor and solves again from there.
  double final_stage_scale = 1.0e-4;
  // "dense_normal_cholesky" or "dense_qr".
  std::string linear_solver = "dense_normal_cholesky";
  // Levenberg-Marquardt's starting trust region of the first stage from a
  // warm start (every target within warm_start_position_mm and
  // warm_start_orientation_rad). Large, so that it takes Gauss-Newton steps at
  // once: LM damps a step by 1/radius relative to the Jacobi-scaled curvature,
  // and the curvature of comfort and repulsion in the targets' null space is
  // some 1e-9 of the targets' own, so a small radius freezes the soft terms.
  double warm_trust_region_radius = 1.0e10;
  double warm_start_position_mm = 20.0;
  double warm_start_orientation_rad = 0.1;
  // The starting trust region of the first stage from farther away, and of
  // the final stages: small, so that a far or bound-hugging start takes
  // damped, robust steps instead of long ones that end among the bounds.
  double cold_trust_region_radius = 1.0e4;
  // Ceres convergence tolerances, loose enough for warm starts.
  double function_tolerance = 1.0e-8;
  double gradient_tolerance = 1.0e-10;
  double parameter_tolerance = 1.0e-9;

  // Throws OptionsError naming the first field outside its range (for
  // options built in code; parseOptions checks the ranges as it reads, with
  // the study's place of the value).
  void validate() const;
};

// The names linear_solver accepts.
const std::vector<std::string>& linearSolverNames();

// Reads each key above once, validates, and rejects unknown keys (throws
// OptionsError naming the key).
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::ik_ceres
