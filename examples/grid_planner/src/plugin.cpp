// Registers the grid planner with the narrowgap plugin host as `grid`.
#include "narrowgap/plugin.h"
#include "grid_planner.h"

#ifndef GRID_PLANNER_API_MAJOR_BUMP
NARROWGAP_REGISTER_PLANNER_PLUGIN("grid", "0.1.0", "A* over a clearance-adaptive 3D lattice, then shortcuts",
                                  narrowgap::planner_grid::GridPlanner)
#else
// Built with -DGRID_PLANNER_API_MAJOR_BUMP=ON only to show that a host refuses
// a plugin of another plugin API major version: the same descriptor as the
// macro writes, claiming the next major version.
extern "C" NARROWGAP_EXPORT const narrowgap::PluginDescriptor* NARROWGAP_PLUGIN_ENTRY_POINT() {
  static const narrowgap::PluginDescriptor descriptor = [] {
    narrowgap::PluginDescriptor d;
    d.api_major = NARROWGAP_API_VERSION_MAJOR + 1;
    d.kind = narrowgap::PluginKind::kPlanner;
    d.name = "grid";
    d.version = "0.1.0";
    d.summary = "grid planner claiming the next plugin API major version";
    d.create_planner = [](const narrowgap::PlannerSetup& setup,
                          const narrowgap::PluginOptions& options) -> std::unique_ptr<narrowgap::PathPlanner> {
      return std::make_unique<narrowgap::planner_grid::GridPlanner>(setup, options);
    };
    return d;
  }();
  return &descriptor;
}
#endif
