#include "options.h"

#include <string>

namespace narrowgap::planner_ompl {
namespace {

// A field outside [lo, hi] fails in the words of PluginOptions::getInRange.
template <typename T>
void checkRange(const PluginOptions& given, const std::string& key, T value, T lo, T hi) {
  if (!(value < lo || value > hi)) return;
  const std::string got = given.has(key) ? given.values().at(key).text : std::to_string(value);
  given.fail(key, "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + got);
}

}  // namespace

const std::vector<std::string>& algorithmNames() {
  static const std::vector<std::string> kNames = {"RRTConnect", "RRTstar", "BITstar", "PRMstar"};
  return kNames;
}

bool isOptimizingAlgorithm(const std::string& algorithm) { return algorithm != "RRTConnect"; }

void Options::validate(const PluginOptions& given) const {
  checkRange(given, "time_limit", time_limit_s, 0.0, 3600.0);
  checkRange(given, "routes", routes, 1, 1000);
  checkRange(given, "max_rounds", max_rounds, 1, 20);
  checkRange(given, "route_rounds", route_rounds, 1, 20);
  checkRange(given, "max_iterations", max_iterations, 0, 100000000);
  checkRange(given, "range", range_mm, 0.0, 1e6);
  checkRange(given, "check_resolution", check_resolution_mm, 0.01, 1.0);
  checkRange(given, "medial_fraction", medial_fraction, 0.0, 1.0);
  checkRange(given, "line_fraction", line_fraction, 0.0, 1.0);
  checkRange(given, "simplify", simplify_rounds, 0, 100);
  checkRange(given, "smooth_iterations", smooth_iterations, 0, 10000);
  checkRange(given, "smooth_spacing", smooth_spacing_mm, 0.5, 100.0);
  checkRange(given, "max_stretch", max_stretch, 0.0, 10.0);
  checkRange(given, "clearance_weight", clearance_weight, 0.0, 1e6);
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.algorithm = options.getChoice("algorithm", o.algorithm, algorithmNames());
  o.time_limit_s = options.get("time_limit", o.time_limit_s);
  o.routes = options.get("routes", o.routes);
  o.max_rounds = options.get("max_rounds", o.max_rounds);
  o.route_rounds = options.get("route_rounds", o.route_rounds);
  o.max_iterations = options.get("max_iterations", o.max_iterations);
  o.range_mm = options.get("range", o.range_mm);
  o.check_resolution_mm = options.get("check_resolution", o.check_resolution_mm);
  o.medial_fraction = options.get("medial_fraction", o.medial_fraction);
  o.line_fraction = options.get("line_fraction", o.line_fraction);
  o.simplify_rounds = options.get("simplify", o.simplify_rounds);
  o.smooth_iterations = options.get("smooth_iterations", o.smooth_iterations);
  o.smooth_spacing_mm = options.get("smooth_spacing", o.smooth_spacing_mm);
  o.max_stretch = options.get("max_stretch", o.max_stretch);
  o.clearance_weight = options.get("clearance_weight", o.clearance_weight);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::planner_ompl
