#include "options.h"

#include <limits>

namespace narrowgap::ik_ceres {
namespace {

// A field outside [lo, hi] fails in the words of PluginOptions::getInRange.
template <typename T>
void checkRange(const PluginOptions& given, const std::string& key, T value, T lo, T hi) {
  if (!(value < lo || value > hi)) return;
  const std::string got = given.has(key) ? given.values().at(key).text : std::to_string(value);
  given.fail(key, "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + got);
}

}  // namespace

const std::vector<std::string>& linearSolverNames() {
  static const std::vector<std::string> kNames = {"dense_normal_cholesky", "dense_qr"};
  return kNames;
}

void Options::validate(const PluginOptions& given) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  checkRange(given, "max_iterations", max_iterations, 1, 100000);
  checkRange(given, "target_weight", target_weight, 1.0e-6, 1.0e12);
  checkRange(given, "orientation_length_mm", orientation_length_mm, 1.0e-3, 1.0e6);
  checkRange(given, "balance_weight", balance_weight, 0.0, 1.0e12);
  checkRange(given, "obstacle_scale", obstacle_scale, 0.0, 1.0e12);
  checkRange(given, "self_collision_scale", self_collision_scale, 0.0, 1.0e12);
  checkRange(given, "distance_floor_mm", distance_floor_mm, 1.0e-3, 100.0);
  checkRange(given, "self_collision_slots", self_collision_slots, 0, 1000);
  checkRange(given, "soft_relative_tolerance", soft_relative_tolerance, 0.0, 1.0);
  checkRange(given, "first_stage_iterations", first_stage_iterations, 1, 100000);
  checkRange(given, "final_stage_scale", final_stage_scale, 0.0, 1.0);
  checkRange(given, "warm_trust_region_radius", warm_trust_region_radius, 1.0e-6, 1.0e15);
  checkRange(given, "warm_start_position_mm", warm_start_position_mm, 0.0, kInf);
  checkRange(given, "warm_start_orientation_rad", warm_start_orientation_rad, 0.0, kInf);
  checkRange(given, "cold_trust_region_radius", cold_trust_region_radius, 1.0e-6, 1.0e15);
  checkRange(given, "function_tolerance", function_tolerance, 0.0, kInf);
  checkRange(given, "gradient_tolerance", gradient_tolerance, 0.0, kInf);
  checkRange(given, "parameter_tolerance", parameter_tolerance, 0.0, kInf);
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.max_iterations = options.get("max_iterations", o.max_iterations);
  o.target_weight = options.get("target_weight", o.target_weight);
  o.orientation_length_mm = options.get("orientation_length_mm", o.orientation_length_mm);
  o.balance_weight = options.get("balance_weight", o.balance_weight);
  o.obstacle_scale = options.get("obstacle_scale", o.obstacle_scale);
  o.self_collision_scale = options.get("self_collision_scale", o.self_collision_scale);
  o.distance_floor_mm = options.get("distance_floor_mm", o.distance_floor_mm);
  o.self_collision_slots = options.get("self_collision_slots", o.self_collision_slots);
  o.soft_relative_tolerance = options.get("soft_relative_tolerance", o.soft_relative_tolerance);
  o.first_stage_iterations = options.get("first_stage_iterations", o.first_stage_iterations);
  o.final_stage_scale = options.get("final_stage_scale", o.final_stage_scale);
  o.linear_solver = options.getChoice("linear_solver", o.linear_solver, linearSolverNames());
  o.warm_trust_region_radius = options.get("warm_trust_region_radius", o.warm_trust_region_radius);
  o.warm_start_position_mm = options.get("warm_start_position_mm", o.warm_start_position_mm);
  o.warm_start_orientation_rad = options.get("warm_start_orientation_rad", o.warm_start_orientation_rad);
  o.cold_trust_region_radius = options.get("cold_trust_region_radius", o.cold_trust_region_radius);
  o.function_tolerance = options.get("function_tolerance", o.function_tolerance);
  o.gradient_tolerance = options.get("gradient_tolerance", o.gradient_tolerance);
  o.parameter_tolerance = options.get("parameter_tolerance", o.parameter_tolerance);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::ik_ceres
