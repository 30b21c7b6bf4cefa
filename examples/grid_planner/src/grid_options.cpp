#include "grid_options.h"

#include <string>

namespace grid_planner {

GridPlannerOptions parseOptions(const narrowgap::PluginOptions& options) {
  GridPlannerOptions o;
  o.step_mm = options.getInRange("step", o.step_mm, 0.05, 50.0);
  o.max_step_mm = options.getInRange("max_step", o.max_step_mm, 0.05, 1000.0);
  o.search_heuristic_weight = options.getInRange("search_heuristic_weight", o.search_heuristic_weight, 1.0, 1000.0);
  o.search_clearance_weight = options.getInRange("search_clearance_weight", o.search_clearance_weight, 0.0, 1e6);
  o.refine_heuristic_weight = options.getInRange("refine_heuristic_weight", o.refine_heuristic_weight, 1.0, 1000.0);
  o.clearance_weight = options.getInRange("clearance_weight", o.clearance_weight, 0.0, 1e6);
  o.refine_radius_mm = options.getInRange("refine_radius", o.refine_radius_mm, 0.0, 1e6);
  o.refine_nodes = options.getInRange("refine_nodes", o.refine_nodes, 0, 100000000);
  o.time_limit_s = options.getInRange("time_limit", o.time_limit_s, 0.0, 3600.0);
  o.max_nodes = options.getInRange("max_nodes", o.max_nodes, 1000, 100000000);
  o.shortcut = options.get("shortcut", o.shortcut);
  o.shortcut_slack_mm = options.getInRange("shortcut_slack", o.shortcut_slack_mm, 0.0, 100.0);
  o.clearance_tolerance_mm = options.getInRange("clearance_tolerance", o.clearance_tolerance_mm, 0.001, 10.0);
  options.rejectUnknown({"step", "max_step", "search_heuristic_weight", "search_clearance_weight",
                         "refine_heuristic_weight", "clearance_weight", "refine_radius", "refine_nodes", "time_limit",
                         "max_nodes", "shortcut", "shortcut_slack", "clearance_tolerance"});
  if (o.max_step_mm < o.step_mm) {
    options.fail(options.has("max_step") ? "max_step" : "step",
                 "max_step (" + std::to_string(o.max_step_mm) + " mm) must not be below step (" +
                     std::to_string(o.step_mm) + " mm)");
  }
  return o;
}

}  // namespace grid_planner
