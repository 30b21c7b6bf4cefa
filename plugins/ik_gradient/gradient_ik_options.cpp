#include "gradient_ik_options.h"

#include <limits>

namespace narrowgap {

std::vector<std::string> GradientIkOptions::names() {
  return {"max_iterations", "damping",      "null_space_gain", "null_space_tolerance", "max_step_rad",
          "max_step_mm",    "balance_weight", "min_distance_mm", "regularization"};
}

GradientIkOptions GradientIkOptions::fromPluginOptions(const PluginOptions& options) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  GradientIkOptions o;
  o.max_iterations = options.getInRange<int>("max_iterations", o.max_iterations, 1, 100000);
  o.damping = options.getInRange<double>("damping", o.damping, 1e-15, 1e3);
  o.null_space_gain = options.getInRange<double>("null_space_gain", o.null_space_gain, 0.0, 1.0);
  o.null_space_tolerance = options.getInRange<double>("null_space_tolerance", o.null_space_tolerance, 0.0, kInf);
  o.max_step_rad = options.getInRange<double>("max_step_rad", o.max_step_rad, 1e-6, 3.2);
  o.max_step_mm = options.getInRange<double>("max_step_mm", o.max_step_mm, 1e-6, 1e4);
  o.balance_weight = options.getInRange<double>("balance_weight", o.balance_weight, 0.0, 1e6);
  o.min_distance_mm = options.getInRange<double>("min_distance_mm", o.min_distance_mm, 1e-3, 1e3);
  o.regularization = options.getInRange<double>("regularization", o.regularization, 1e-12, 1e3);
  options.rejectUnknown(names());
  return o;
}

bool GradientIkOptions::isValid(std::string* why) const {
  const auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(damping > 0.0)) return fail("damping must be positive");
  if (!(null_space_gain >= 0.0 && null_space_gain <= 1.0)) return fail("null_space_gain must lie in [0, 1]");
  if (!(null_space_tolerance >= 0.0)) return fail("null_space_tolerance must not be negative");
  if (!(max_step_rad > 0.0) || !(max_step_mm > 0.0)) return fail("max_step_rad and max_step_mm must be positive");
  if (!(balance_weight >= 0.0)) return fail("balance_weight must not be negative");
  if (!(min_distance_mm > 0.0)) return fail("min_distance_mm must be positive");
  if (!(regularization > 0.0)) return fail("regularization must be positive");
  return true;
}

}  // namespace narrowgap
