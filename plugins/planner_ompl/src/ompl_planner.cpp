#include "ompl_planner.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "clearance_smoother.h"
#include "deadline.h"
#include "narrowgap/collision_world.h"
#include "ompl_messages.h"
#include "ompl_search.h"
#include "path_check.h"
#include "sphere_probe.h"

namespace narrowgap::ompl_planner {
namespace {

// Share of the time limit the OMPL search may use; the rest is kept for the
// post-processing, which an anytime planner would otherwise never reach.
constexpr double kSearchShare = 0.85;
constexpr double kRetractSpacingMm = 2.0;  // waypoint spacing of a retracted path
// The optimizing planner's search: its own seed streams, its budget for a first
// solution, and the share of its samples drawn around the feasible path.
constexpr std::uint64_t kOptimizerAttempt = 1'000'000'000;  // beyond any count of RRTConnect attempts
constexpr std::uint64_t kSimplifierAttempt = kOptimizerAttempt + 1;
constexpr std::uint64_t kOptimizerFirstSolutionIterations = 20000;
constexpr double kHintFraction = 0.3;

unsigned int defaultImprovementIterations(const std::string& algorithm) {
  if (algorithm == "RRTstar") return 1000;
  if (algorithm == "BITstar") return 3000;
  if (algorithm == "PRMstar") return 300;
  return 0;
}

std::string mm(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

std::string point(const Eigen::Vector3d& p) { return "(" + mm(p.x()) + ", " + mm(p.y()) + ", " + mm(p.z()) + ") mm"; }

bool finite(const Eigen::Vector3d& p) { return p.allFinite(); }

PathResult failure(PathStatus status, std::string message) {
  PathResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

struct SearchAttempts {
  Polyline path;        // valid for the request's sphere; empty when nothing was found
  std::string summary;  // what was tried
};

// Attempts in a fixed order, so that which one succeeds depends on iteration
// counts, not on timing. A sphere shrunk to a share of its radius plans in
// dilated free space, where narrow passages are wider, and its path is then
// retracted to the true radius (Hsu et al.'s dilation of free space). The
// budgets double each round until the deadline.
struct Attempt {
  double radius_share;
  std::uint64_t iterations;
};
constexpr Attempt kAttempts[] = {{1.0, 1000}, {0.25, 2000}, {0.1, 4000}};
constexpr int kMaxBudgetDoublings = 10;

SearchAttempts searchFeasible(SphereProbe& probe, CollisionWorld& world, const Eigen::Vector3d& start,
                              const Eigen::Vector3d& goal, SearchSettings settings, const Deadline& deadline) {
  SearchAttempts out;
  std::uint64_t total_iterations = 0;
  std::string last_reason;
  int count = 0;
  for (int round = 0; !deadline.passed(); ++round) {
    for (const Attempt& a : kAttempts) {
      if (deadline.passed()) break;
      const double radius = a.radius_share * probe.radiusMm();
      SphereProbe stage(world, radius, checkMargin(radius, settings.check_resolution_mm), probe.bounds());
      settings.first_solution_iterations = a.iterations << std::min(round, kMaxBudgetDoublings);
      settings.attempt = static_cast<std::uint64_t>(++count);
      // The same geometry keeps the same objective: clearance grows by the radius removed.
      SearchSettings stage_settings = settings;
      stage_settings.preferred_clearance_mm += probe.radiusMm() - radius;
      const SearchOutcome outcome = searchWithOmpl(stage, start, goal, stage_settings, deadline);
      total_iterations += outcome.iterations;
      if (!outcome.solved) {
        last_reason = outcome.reason;
        continue;
      }
      Polyline path = outcome.path;
      if (a.radius_share < 1.0) {
        path = retractToFree(probe, path, kRetractSpacingMm, settings.check_resolution_mm, deadline);
        if (path.empty()) {
          last_reason = "a path for a sphere of radius " + mm(radius) + " mm could not be retracted to " +
                        mm(probe.radiusMm()) + " mm";
          continue;
        }
      }
      if (!checkPath(probe, path, settings.check_resolution_mm).free) {
        last_reason = "a path failed the dense re-check";
        continue;
      }
      out.path = std::move(path);
      out.summary = settings.algorithm + " attempt " + std::to_string(count) + " (sphere radius " + mm(radius) +
                    " mm), " + std::to_string(total_iterations) + " iterations";
      return out;
    }
  }
  std::string radii;
  for (const Attempt& a : kAttempts) radii += (radii.empty() ? "" : ", ") + mm(a.radius_share * probe.radiusMm());
  out.summary = std::to_string(count) + " RRTConnect attempts (sphere radius " + radii + " mm), " +
                std::to_string(total_iterations) + " iterations" +
                (last_reason.empty() ? "" : "; last: " + last_reason);
  return out;
}

}  // namespace

OmplPlanner::OmplPlanner(const PlannerSetup& setup, const PluginOptions& options)
    : OmplPlanner(setup, parseOptions(options)) {}

OmplPlanner::OmplPlanner(const PlannerSetup& setup, const OmplPlannerOptions& options)
    : setup_(setup), options_(options) {}

PlannerCapabilities OmplPlanner::capabilities() const {
  PlannerCapabilities caps;
  caps.optimizing = true;  // every algorithm ends with the clearance smoothing
  caps.deterministic = true;
  caps.algorithms = algorithmNames();
  return caps;
}

std::unique_ptr<PathPlanner> OmplPlanner::clone() const { return std::make_unique<OmplPlanner>(setup_, options_); }

PathResult OmplPlanner::plan(const PathRequest& request, CollisionWorld& world) {
  const Deadline clock(0.0);
  MessageCapture capture;
  PathResult result;
  try {
    result = planChecked(request, world);
  } catch (const std::exception& e) {
    result = failure(PathStatus::kFailed, std::string("internal error: ") + e.what());
  } catch (...) {
    result = failure(PathStatus::kFailed, "internal error: unknown exception");
  }
  if (!result.solved() && !capture.messages().empty()) result.message += " [OMPL: " + capture.summary() + "]";
  result.planning_time_s = clock.elapsedS();
  return result;
}

PathResult OmplPlanner::planChecked(const PathRequest& request, CollisionWorld& world) {
  const double radius = request.sphere_radius_mm;
  if (!std::isfinite(radius) || radius <= 0.0) {
    return failure(PathStatus::kFailed, "sphere_radius_mm must be positive, got " + mm(radius));
  }
  const Aabb& bounds = request.bounds;
  if (!finite(bounds.min_mm) || !finite(bounds.max_mm) || !(bounds.min_mm.array() < bounds.max_mm.array()).all()) {
    return failure(PathStatus::kFailed, "bounds must be finite with min < max on every axis, got " +
                                            point(bounds.min_mm) + " .. " + point(bounds.max_mm));
  }
  const double preferred = request.preferred_clearance_mm;
  if (!std::isfinite(preferred) || preferred < 0.0) {
    return failure(PathStatus::kFailed, "preferred_clearance_mm must be >= 0, got " + mm(preferred));
  }
  const double time_limit = options_.time_limit_s > 0.0 ? options_.time_limit_s : request.time_limit_s;
  if (!std::isfinite(time_limit) || time_limit <= 0.0) {
    return failure(PathStatus::kFailed, "time limit must be positive, got " + mm(time_limit) + " s");
  }
  const Deadline deadline(time_limit);
  const double resolution = options_.check_resolution_mm;
  SphereProbe probe(world, radius, checkMargin(radius, resolution), bounds);

  // The end points: inside the bounds and not touching anything.
  const auto endPointProblem = [&](const Eigen::Vector3d& p, const char* what) -> std::string {
    if (!finite(p)) return std::string(what) + " is not finite";
    if (!bounds.contains(p)) {
      return std::string(what) + " " + point(p) + " lies outside the bounds " + point(bounds.min_mm) + " .. " +
             point(bounds.max_mm);
    }
    int obstacle = -1;
    const double d = world.sphereDistance(p, radius, &obstacle);
    if (d > 0.0) return {};
    std::string name = "#" + std::to_string(obstacle);
    if (setup_.scene && obstacle >= 0 && obstacle < static_cast<int>(setup_.scene->obstacles.size())) {
      name = "'" + setup_.scene->obstacles[obstacle].name + "'";
    }
    return "the sphere (radius " + mm(radius) + " mm) at the " + what + " " + point(p) + " touches obstacle " + name +
           " (signed distance " + mm(d) + " mm)";
  };
  if (auto why = endPointProblem(request.start_W, "start"); !why.empty()) {
    return failure(PathStatus::kInvalidStart, why);
  }
  if (auto why = endPointProblem(request.goal_W, "goal"); !why.empty()) return failure(PathStatus::kInvalidGoal, why);

  const Eigen::Vector3d& start = request.start_W;
  const Eigen::Vector3d& goal = request.goal_W;
  std::string note;
  const auto finish = [&](const Polyline& path) {
    const PathReport report = checkPath(probe, path, resolution);
    if (!report.free) {
      return failure(PathStatus::kFailed,
                     "the final path failed the dense re-check at segment " + std::to_string(report.bad_segment));
    }
    PathResult r;
    r.status = PathStatus::kSolved;
    r.waypoints_W = path;
    r.length_mm = pathLength(path);
    r.min_clearance_mm = report.min_clearance_mm;
    r.message = note;
    return r;
  };

  if ((goal - start).norm() < 1e-9 || segmentKeepsClearance(probe, start, goal, preferred, resolution)) {
    return finish({start, goal});
  }

  // A feasible path: the straight segment when it is free, else RRTConnect
  // (in dilated free space if need be).
  const bool optimizing = isOptimizingAlgorithm(options_.algorithm);
  SearchSettings search;
  search.algorithm = "RRTConnect";
  search.range_mm = options_.range_mm;
  search.check_resolution_mm = resolution;
  search.medial_fraction = options_.medial_fraction;
  search.preferred_clearance_mm = preferred;
  search.clearance_weight = options_.clearance_weight;
  search.seed = request.seed;
  const Deadline search_deadline(kSearchShare * deadline.remainingS());
  Polyline feasible;
  if (segmentKeepsClearance(probe, start, goal, 0.0, resolution)) {
    feasible = {start, goal};
    note = "straight segment";
  } else {
    const SearchAttempts attempts = searchFeasible(probe, world, start, goal, search, search_deadline);
    if (attempts.path.empty()) {
      return failure(PathStatus::kNoPath, "no path after " + mm(deadline.elapsedS()) + " s of a " + mm(time_limit) +
                                              " s limit: " + attempts.summary);
    }
    feasible = attempts.path;
    note = attempts.summary;
  }

  // OMPL's simplifier shortens it (by length).
  search.attempt = kSimplifierAttempt;
  const Polyline shortened = simplifyWithOmpl(probe, feasible, search, options_.simplify_rounds, false, deadline);
  if (checkPath(probe, shortened, resolution).free) feasible = shortened;

  // An optimizing planner then searches for a better path at the true radius,
  // drawing a share of its samples around the feasible one: alone, RRT*, BIT*
  // and PRM* rarely find a narrow passage within seconds.
  if (optimizing && !search_deadline.passed()) {
    SearchSettings optimize = search;
    optimize.algorithm = options_.algorithm;
    optimize.first_solution_iterations = kOptimizerFirstSolutionIterations;
    optimize.improvement_iterations = options_.max_iterations > 0 ? static_cast<std::uint64_t>(options_.max_iterations)
                                                                  : defaultImprovementIterations(options_.algorithm);
    optimize.hint = std::make_shared<PathHint>(feasible, probe);
    optimize.hint_fraction = kHintFraction;
    optimize.attempt = kOptimizerAttempt;
    const SearchOutcome outcome = searchWithOmpl(probe, start, goal, optimize, search_deadline);
    if (outcome.solved && checkPath(probe, outcome.path, resolution).free) {
      // Shortcuts judged by the objective keep what the optimizer gained.
      const Polyline simplified =
          simplifyWithOmpl(probe, outcome.path, optimize, options_.simplify_rounds, true, deadline);
      feasible = checkPath(probe, simplified, resolution).free ? simplified : outcome.path;
      note += "; " + options_.algorithm + " optimised it (" + std::to_string(outcome.iterations) + " iterations)";
    } else {
      note += "; " + options_.algorithm + " found no path of its own (" + std::to_string(outcome.iterations) +
              " iterations)";
    }
    if (outcome.stopped_by_time) note += ", stopped by the time limit: runs may differ";
  }

  // Clearance.
  Polyline best = feasible;
  if (options_.smooth_iterations > 0 && preferred > 0.0 && !deadline.passed()) {
    SmoothingSettings smoothing;
    smoothing.preferred_clearance_mm = preferred;
    smoothing.spacing_mm = options_.smooth_spacing_mm;
    smoothing.iterations = options_.smooth_iterations;
    smoothing.check_spacing_mm = resolution;
    const Polyline smoothed = smoothForClearance(probe, feasible, smoothing, deadline);
    const Polyline reduced = reduceKeepingClearance(probe, smoothed, smoothing, deadline);
    if (checkPath(probe, reduced, resolution).free) {
      best = reduced;
    } else if (checkPath(probe, smoothed, resolution).free) {
      best = smoothed;
    }
  }
  return finish(best);
}

}  // namespace narrowgap::ompl_planner
