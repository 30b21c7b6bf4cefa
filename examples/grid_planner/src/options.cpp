#include "options.h"

#include <string>

namespace narrowgap::planner_grid {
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
  checkRange(given, "step", step_mm, 0.05, 50.0);
  checkRange(given, "max_step", max_step_mm, 0.05, 1000.0);
  checkRange(given, "search_heuristic_weight", search_heuristic_weight, 1.0, 1000.0);
  checkRange(given, "search_clearance_weight", search_clearance_weight, 0.0, 1e6);
  checkRange(given, "refine_heuristic_weight", refine_heuristic_weight, 1.0, 1000.0);
  checkRange(given, "clearance_weight", clearance_weight, 0.0, 1e6);
  checkRange(given, "refine_radius", refine_radius_mm, 0.0, 1e6);
  checkRange(given, "refine_nodes", refine_nodes, 0, 100000000);
  checkRange(given, "time_limit", time_limit_s, 0.0, 3600.0);
  checkRange(given, "max_nodes", max_nodes, 1000, 100000000);
  checkRange(given, "shortcut_slack", shortcut_slack_mm, 0.0, 100.0);
  checkRange(given, "clearance_tolerance", clearance_tolerance_mm, 0.001, 10.0);
  if (max_step_mm < step_mm) {
    given.fail(given.has("max_step") ? "max_step" : "step", "max_step (" + std::to_string(max_step_mm) +
                                                                " mm) must not be below step (" +
                                                                std::to_string(step_mm) + " mm)");
  }
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.step_mm = options.get("step", o.step_mm);
  o.max_step_mm = options.get("max_step", o.max_step_mm);
  o.search_heuristic_weight = options.get("search_heuristic_weight", o.search_heuristic_weight);
  o.search_clearance_weight = options.get("search_clearance_weight", o.search_clearance_weight);
  o.refine_heuristic_weight = options.get("refine_heuristic_weight", o.refine_heuristic_weight);
  o.clearance_weight = options.get("clearance_weight", o.clearance_weight);
  o.refine_radius_mm = options.get("refine_radius", o.refine_radius_mm);
  o.refine_nodes = options.get("refine_nodes", o.refine_nodes);
  o.time_limit_s = options.get("time_limit", o.time_limit_s);
  o.max_nodes = options.get("max_nodes", o.max_nodes);
  o.shortcut = options.get("shortcut", o.shortcut);
  o.shortcut_slack_mm = options.get("shortcut_slack", o.shortcut_slack_mm);
  o.clearance_tolerance_mm = options.get("clearance_tolerance", o.clearance_tolerance_mm);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::planner_grid
