// The OMPL stage of a plan: a collision-free path for the sphere's centre in
// R^3 (RealVectorStateSpace(3) bounded by the request) found by the chosen
// planner, and OMPL's PathSimplifier. Units: mm.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "deadline.h"
#include "path_check.h"
#include "sphere_probe.h"
#include "sphere_sampler.h"

namespace narrowgap::planner_ompl {

struct SearchSettings {
  std::string algorithm = "RRTConnect";
  // Give up when no solution after this many iterations (0: only the deadline).
  std::uint64_t first_solution_iterations = 0;
  // Optimizing planners: iterations after the first solution (PRMstar: milestones).
  std::uint64_t improvement_iterations = 0;
  double range_mm = 0.0;             // 0: OMPL's default
  double check_resolution_mm = 1.0;  // motion check spacing
  double medial_fraction = 0.5;
  std::shared_ptr<const PathHint> hint;  // a known feasible path to sample around, if any
  double hint_fraction = 0.0;
  std::shared_ptr<const PathHint> line;  // the straight segment start -> goal, to sample around
  double line_fraction = 0.0;
  double preferred_clearance_mm = 15.0;
  double clearance_weight = 4.0;
  std::uint64_t seed = 1;
  std::uint64_t attempt = 0;  // separates the seed streams of successive attempts
};

struct SearchOutcome {
  bool solved = false;
  Polyline path;  // as the planner returned it, start first, goal last
  bool stopped_by_time = false;
  std::uint64_t iterations = 0;  // termination-condition checks (about one per planner iteration)
  std::string reason;            // why nothing was found
};

// The validity checker is probe.valid() (the probe's radius may be smaller than
// the request's: dilated free space); start and goal, already checked by the
// caller, are accepted as they are.
SearchOutcome searchWithOmpl(SphereProbe& probe, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                             const SearchSettings& settings, const Deadline& deadline);

// `rounds` of OMPL's vertex reduction, shortcutting and collapsing of close
// vertices, motions checked with probe.valid() every check_resolution_mm; the
// clearance objective decides shortcuts when `optimizing`. Returns the input
// when the result would not start and end at the same points.
Polyline simplifyWithOmpl(SphereProbe& probe, const Polyline& path, const SearchSettings& settings, int rounds,
                          bool optimizing, const Deadline& deadline);

}  // namespace narrowgap::planner_ompl
