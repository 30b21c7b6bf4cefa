// The `ompl` path planner backend: a collision-free path for the sphere S from
// p_I to p_G (paper, section 4.2) that keeps the preferred clearance where it can.
//
// A plan: the straight segment when it keeps the preferred clearance; otherwise
// a feasible path (that segment when it is merely free, or OMPL's planner, by
// default RRTConnect), OMPL's PathSimplifier, then the clearance smoothing, and
// a dense re-check of the final path (every segment sampled at most
// check_resolution apart). Repeatable: same request and seed, same path.
#pragma once

#include <memory>

#include "narrowgap/options.h"
#include "narrowgap/path_planner.h"
#include "options.h"

namespace narrowgap::planner_ompl {

class OmplPlanner final : public PathPlanner {
 public:
  OmplPlanner(const PlannerSetup& setup, const PluginOptions& options);
  OmplPlanner(const PlannerSetup& setup, const Options& options);

  PlannerCapabilities capabilities() const override;
  std::unique_ptr<PathPlanner> clone() const override;
  PathResult plan(const PathRequest& request, CollisionWorld& world) override;

  const Options& options() const { return options_; }

 private:
  PathResult planChecked(const PathRequest& request, CollisionWorld& world);

  PlannerSetup setup_;
  Options options_;
};

}  // namespace narrowgap::planner_ompl
