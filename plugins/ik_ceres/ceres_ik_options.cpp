#include "ceres_ik_options.h"

#include <limits>

namespace narrowgap {

CeresIkOptions CeresIkOptions::fromPluginOptions(const PluginOptions& options) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const CeresIkOptions d;
  CeresIkOptions o;
  o.max_iterations = options.getInRange<int>("max_iterations", d.max_iterations, 1, 100000);
  o.target_weight = options.getInRange<double>("target_weight", d.target_weight, 1.0e-6, 1.0e12);
  o.orientation_length_mm =
      options.getInRange<double>("orientation_length_mm", d.orientation_length_mm, 1.0e-3, 1.0e6);
  o.balance_weight = options.getInRange<double>("balance_weight", d.balance_weight, 0.0, 1.0e12);
  o.obstacle_scale = options.getInRange<double>("obstacle_scale", d.obstacle_scale, 0.0, 1.0e12);
  o.self_collision_scale =
      options.getInRange<double>("self_collision_scale", d.self_collision_scale, 0.0, 1.0e12);
  o.distance_floor_mm = options.getInRange<double>("distance_floor_mm", d.distance_floor_mm, 1.0e-3, 100.0);
  o.self_collision_slots = options.getInRange<int>("self_collision_slots", d.self_collision_slots, 0, 1000);
  o.soft_relative_tolerance =
      options.getInRange<double>("soft_relative_tolerance", d.soft_relative_tolerance, 0.0, 1.0);
  o.first_stage_iterations =
      options.getInRange<int>("first_stage_iterations", d.first_stage_iterations, 1, 100000);
  o.final_stage_scale = options.getInRange<double>("final_stage_scale", d.final_stage_scale, 0.0, 1.0);
  o.linear_solver =
      options.getChoice("linear_solver", d.linear_solver, {"dense_normal_cholesky", "dense_qr"});
  o.warm_trust_region_radius =
      options.getInRange<double>("warm_trust_region_radius", d.warm_trust_region_radius, 1.0e-6, 1.0e15);
  o.warm_start_position_mm =
      options.getInRange<double>("warm_start_position_mm", d.warm_start_position_mm, 0.0, kInf);
  o.warm_start_orientation_rad =
      options.getInRange<double>("warm_start_orientation_rad", d.warm_start_orientation_rad, 0.0, kInf);
  o.cold_trust_region_radius =
      options.getInRange<double>("cold_trust_region_radius", d.cold_trust_region_radius, 1.0e-6, 1.0e15);
  o.function_tolerance = options.getInRange<double>("function_tolerance", d.function_tolerance, 0.0, kInf);
  o.gradient_tolerance = options.getInRange<double>("gradient_tolerance", d.gradient_tolerance, 0.0, kInf);
  o.parameter_tolerance = options.getInRange<double>("parameter_tolerance", d.parameter_tolerance, 0.0, kInf);
  options.rejectUnknown({"max_iterations", "target_weight", "orientation_length_mm", "balance_weight",
                         "obstacle_scale", "self_collision_scale", "distance_floor_mm", "self_collision_slots",
                         "soft_relative_tolerance", "first_stage_iterations", "final_stage_scale", "linear_solver",
                         "warm_trust_region_radius", "warm_start_position_mm", "warm_start_orientation_rad",
                         "cold_trust_region_radius", "function_tolerance", "gradient_tolerance",
                         "parameter_tolerance"});
  return o;
}

}  // namespace narrowgap
