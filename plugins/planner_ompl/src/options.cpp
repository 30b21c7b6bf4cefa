#include "options.h"

#include <string>

namespace narrowgap::planner_ompl {
const std::vector<std::string>& algorithmNames() {
  static const std::vector<std::string> kNames = {"RRTConnect", "RRTstar", "BITstar", "PRMstar"};
  return kNames;
}

bool isOptimizingAlgorithm(const std::string& algorithm) { return algorithm != "RRTConnect"; }

namespace {

// Every ranged option once: its key, its field and the values it accepts.
// parseOptions reads through it, Options::validate checks through it.
template <typename O, typename Visit>
void rangedOptions(O& o, Visit&& visit) {
  visit("time_limit", o.time_limit_s, 0.0, 3600.0);
  visit("routes", o.routes, 1, 1000);
  visit("max_rounds", o.max_rounds, 1, 20);
  visit("route_rounds", o.route_rounds, 1, 20);
  visit("max_iterations", o.max_iterations, 0, 100000000);
  visit("range", o.range_mm, 0.0, 1e6);
  visit("check_resolution", o.check_resolution_mm, 0.01, 1.0);
  visit("medial_fraction", o.medial_fraction, 0.0, 1.0);
  visit("line_fraction", o.line_fraction, 0.0, 1.0);
  visit("simplify", o.simplify_rounds, 0, 100);
  visit("smooth_iterations", o.smooth_iterations, 0, 10000);
  visit("smooth_spacing", o.smooth_spacing_mm, 0.5, 100.0);
  visit("max_stretch", o.max_stretch, 0.0, 10.0);
  visit("clearance_weight", o.clearance_weight, 0.0, 1e6);
}

}  // namespace

void Options::validate() const { rangedOptions(*this, OptionRangeCheck{}); }

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.algorithm = options.getChoice("algorithm", o.algorithm, algorithmNames());
  rangedOptions(o, options.rangedReader());
  options.checkAt([&] { o.validate(); });
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::planner_ompl
