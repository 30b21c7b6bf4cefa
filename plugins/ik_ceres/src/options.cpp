#include "options.h"

#include <limits>

namespace narrowgap::ik_ceres {
const std::vector<std::string>& linearSolverNames() {
  static const std::vector<std::string> kNames = {"dense_normal_cholesky", "dense_qr"};
  return kNames;
}

namespace {

// Every ranged option once: its key, its field and the values it accepts.
// parseOptions reads through it, Options::validate checks through it.
template <typename O, typename Visit>
void rangedOptions(O& o, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  visit("max_iterations", o.max_iterations, 1, 100000);
  visit("target_weight", o.target_weight, 1.0e-6, 1.0e12);
  visit("orientation_length_mm", o.orientation_length_mm, 1.0e-3, 1.0e6);
  visit("balance_weight", o.balance_weight, 0.0, 1.0e12);
  visit("obstacle_scale", o.obstacle_scale, 0.0, 1.0e12);
  visit("self_collision_scale", o.self_collision_scale, 0.0, 1.0e12);
  visit("distance_floor_mm", o.distance_floor_mm, 1.0e-3, 100.0);
  visit("self_collision_slots", o.self_collision_slots, 0, 1000);
  visit("soft_relative_tolerance", o.soft_relative_tolerance, 0.0, 1.0);
  visit("first_stage_iterations", o.first_stage_iterations, 1, 100000);
  visit("final_stage_scale", o.final_stage_scale, 0.0, 1.0);
  visit("warm_trust_region_radius", o.warm_trust_region_radius, 1.0e-6, 1.0e15);
  visit("warm_start_position_mm", o.warm_start_position_mm, 0.0, kInf);
  visit("warm_start_orientation_rad", o.warm_start_orientation_rad, 0.0, kInf);
  visit("cold_trust_region_radius", o.cold_trust_region_radius, 1.0e-6, 1.0e15);
  visit("function_tolerance", o.function_tolerance, 0.0, kInf);
  visit("gradient_tolerance", o.gradient_tolerance, 0.0, kInf);
  visit("parameter_tolerance", o.parameter_tolerance, 0.0, kInf);
}

}  // namespace

void Options::validate() const { rangedOptions(*this, OptionRangeCheck{}); }

Options parseOptions(const PluginOptions& options) {
  Options o;
  rangedOptions(o, options.rangedReader());
  o.linear_solver = options.getChoice("linear_solver", o.linear_solver, linearSolverNames());
  options.checkAt([&] { o.validate(); });
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::ik_ceres
