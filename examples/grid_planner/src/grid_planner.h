// The `grid` path planner: A* over a clearance-adaptive 3D lattice
// (lattice_search.h), then a shortcut pass that straightens the path without
// giving up clearance. An example of a third-party narrowgap plugin, built out
// of tree against an installed narrowgap.
//
// A plan: the straight segment when it keeps the preferred clearance (or the
// ends' clearance, if less); otherwise a greedy lattice search for a path, a
// second search for more clearance in a tube around it (kept when it finishes
// within its node budget), the shortcut pass, and the least clearance of the
// final path bounded from below segment by segment. Deterministic: the seed is
// not used, the budgets are node counts (only the time limit, when reached,
// depends on the machine).
//
// Threading contract: as PathPlanner; an instance holds only its options.
// Units: mm, world frame W; seconds.
#pragma once

#include <memory>

#include "narrowgap/options.h"
#include "narrowgap/path_planner.h"
#include "options.h"

namespace narrowgap::planner_grid {

class GridPlanner final : public narrowgap::PathPlanner {
 public:
  GridPlanner(const narrowgap::PlannerSetup& setup, const narrowgap::PluginOptions& options);
  explicit GridPlanner(const Options& options);

  narrowgap::PlannerCapabilities capabilities() const override;
  std::unique_ptr<narrowgap::PathPlanner> clone() const override;
  narrowgap::PathResult plan(const narrowgap::PathRequest& request, narrowgap::CollisionWorld& world) override;

  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace narrowgap::planner_grid
