#include "options.h"

#include <algorithm>

namespace narrowgap::ompl_planner {

const std::vector<std::string>& algorithmNames() {
  static const std::vector<std::string> kNames = {"RRTConnect", "RRTstar", "BITstar", "PRMstar"};
  return kNames;
}

bool isOptimizingAlgorithm(const std::string& algorithm) { return algorithm != "RRTConnect"; }

OmplPlannerOptions parseOptions(const PluginOptions& options) {
  OmplPlannerOptions o;
  o.algorithm = options.getChoice("algorithm", o.algorithm, algorithmNames());
  o.time_limit_s = options.getInRange("time_limit", o.time_limit_s, 0.0, 3600.0);
  o.routes = options.getInRange("routes", o.routes, 1, 1000);
  o.max_rounds = options.getInRange("max_rounds", o.max_rounds, 1, 20);
  o.route_rounds = options.getInRange("route_rounds", o.route_rounds, 1, 20);
  o.max_iterations = options.getInRange("max_iterations", o.max_iterations, 0, 100000000);
  o.range_mm = options.getInRange("range", o.range_mm, 0.0, 1e6);
  o.check_resolution_mm = options.getInRange("check_resolution", o.check_resolution_mm, 0.01, 1.0);
  o.medial_fraction = options.getInRange("medial_fraction", o.medial_fraction, 0.0, 1.0);
  o.line_fraction = options.getInRange("line_fraction", o.line_fraction, 0.0, 1.0);
  o.simplify_rounds = options.getInRange("simplify", o.simplify_rounds, 0, 100);
  o.smooth_iterations = options.getInRange("smooth_iterations", o.smooth_iterations, 0, 10000);
  o.smooth_spacing_mm = options.getInRange("smooth_spacing", o.smooth_spacing_mm, 0.5, 100.0);
  o.max_stretch = options.getInRange("max_stretch", o.max_stretch, 0.0, 10.0);
  o.clearance_weight = options.getInRange("clearance_weight", o.clearance_weight, 0.0, 1e6);
  options.rejectUnknown({"algorithm", "time_limit", "routes", "max_rounds", "route_rounds", "max_iterations", "range", "check_resolution", "medial_fraction", "line_fraction",
                         "simplify", "smooth_iterations", "smooth_spacing", "max_stretch", "clearance_weight"});
  return o;
}

}  // namespace narrowgap::ompl_planner
