#include "options.h"

#include <string>

namespace narrowgap::planner_grid {
namespace {

// Every ranged option once: its key, its field and the values it accepts.
// parseOptions reads through it, Options::validate checks through it.
template <typename O, typename Visit>
void rangedOptions(O& o, Visit&& visit) {
  visit("step", o.step_mm, 0.05, 50.0);
  visit("max_step", o.max_step_mm, 0.05, 1000.0);
  visit("search_heuristic_weight", o.search_heuristic_weight, 1.0, 1000.0);
  visit("search_clearance_weight", o.search_clearance_weight, 0.0, 1e6);
  visit("refine_heuristic_weight", o.refine_heuristic_weight, 1.0, 1000.0);
  visit("clearance_weight", o.clearance_weight, 0.0, 1e6);
  visit("refine_radius", o.refine_radius_mm, 0.0, 1e6);
  visit("refine_nodes", o.refine_nodes, 0, 100000000);
  visit("time_limit", o.time_limit_s, 0.0, 3600.0);
  visit("max_nodes", o.max_nodes, 1000, 100000000);
  visit("shortcut_slack", o.shortcut_slack_mm, 0.0, 100.0);
  visit("clearance_tolerance", o.clearance_tolerance_mm, 0.001, 10.0);
}

}  // namespace

void Options::validate() const {
  rangedOptions(*this, OptionRangeCheck{});
  if (max_step_mm < step_mm) {
    throw OptionsError("max_step", {},
                       "max_step: max_step (" + std::to_string(max_step_mm) + " mm) must not be below step (" +
                           std::to_string(step_mm) + " mm)");
  }
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  rangedOptions(o, options.rangedReader());
  o.shortcut = options.get("shortcut", o.shortcut);
  options.checkAt([&] { o.validate(); });
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::planner_grid
