#include "options.h"

#include <limits>
#include <string>

namespace narrowgap::ik_gradient {
namespace {

// A field outside [lo, hi] fails in the words of PluginOptions::getInRange.
template <typename T>
void checkRange(const PluginOptions& given, const std::string& key, T value, T lo, T hi) {
  if (!(value < lo || value > hi)) return;
  const std::string got = given.has(key) ? given.values().at(key).text : std::to_string(value);
  given.fail(key, "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + got);
}

}  // namespace

void Options::validate(const PluginOptions& given) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  checkRange(given, "max_iterations", max_iterations, 1, 100000);
  checkRange(given, "damping", damping, 1e-15, 1e3);
  checkRange(given, "null_space_gain", null_space_gain, 0.0, 1.0);
  checkRange(given, "null_space_tolerance", null_space_tolerance, 0.0, kInf);
  checkRange(given, "max_step_rad", max_step_rad, 1e-6, 3.2);
  checkRange(given, "max_step_mm", max_step_mm, 1e-6, 1e4);
  checkRange(given, "balance_weight", balance_weight, 0.0, 1e6);
  checkRange(given, "min_distance_mm", min_distance_mm, 1e-3, 1e3);
  checkRange(given, "regularization", regularization, 1e-12, 1e3);
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.max_iterations = options.get("max_iterations", o.max_iterations);
  o.damping = options.get("damping", o.damping);
  o.null_space_gain = options.get("null_space_gain", o.null_space_gain);
  o.null_space_tolerance = options.get("null_space_tolerance", o.null_space_tolerance);
  o.max_step_rad = options.get("max_step_rad", o.max_step_rad);
  o.max_step_mm = options.get("max_step_mm", o.max_step_mm);
  o.balance_weight = options.get("balance_weight", o.balance_weight);
  o.min_distance_mm = options.get("min_distance_mm", o.min_distance_mm);
  o.regularization = options.get("regularization", o.regularization);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::ik_gradient
