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

namespace narrowgap::planner_ompl {
namespace {

constexpr double kRetractSpacingMm = 2.0;  // waypoint spacing of a retracted path
// The optimizing planner's search: its own seed streams, its budget for a first
// solution, and the share of its samples drawn around the feasible path.
constexpr std::uint64_t kOptimizerAttempt = 1'000'000'000;  // beyond any count of RRTConnect attempts
constexpr std::uint64_t kSimplifierAttempt = kOptimizerAttempt + 1;
constexpr std::uint64_t kOptimizerFirstSolutionIterations = 20000;
constexpr double kHintFraction = 0.3;
// Seed streams of the routes: route r uses attempts r * kAttemptsPerRoute + 1, ...
constexpr std::uint64_t kAttemptsPerRoute = 10'000;
// A route this close to the straight distance cannot be bettered by much: no
// further routes are searched.
constexpr double kGoodEnoughRatio = 1.05;
// String pulling of each route: vertex spacing, mm, and passes.
constexpr double kTautSpacingMm = 5.0;
constexpr int kTautPasses = 4;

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
  // When only a shrunk sphere found a route: the width of free space at its
  // narrowest point (twice the least centre clearance along it), mm; else NaN.
  double narrowest_passage_mm = std::numeric_limits<double>::quiet_NaN();
  bool stopped_by_time = false;
};

// Twice the least clearance of a point along the path: the width of the
// narrowest passage the path goes through, mm.
double narrowestPassageMm(CollisionWorld& world, const Polyline& path, double spacing_mm) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t s = 1; s < path.size(); ++s) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[s] - path[s - 1]).norm() / spacing_mm)));
    for (int i = 0; i <= n; ++i) {
      least = std::min(least, world.sphereDistance(path[s - 1] + (path[s] - path[s - 1]) * (double(i) / n), 0.0));
    }
  }
  return 2.0 * least;
}

// Attempts in a fixed order, so that which one succeeds depends on iteration
// counts, not on timing. A sphere shrunk to a share of its radius plans in
// dilated free space, where narrow passages are wider, and its path is then
// retracted to the true radius (Hsu et al.'s dilation of free space). The
// budgets double each round, a bounded number of rounds.
struct Attempt {
  double radius_share;
  std::uint64_t iterations;
};
constexpr Attempt kAttempts[] = {{1.0, 1000}, {0.25, 2000}, {0.1, 4000}};

// The first route found by the attempts in order, with budgets doubling each
// round for `rounds` rounds: a budget of iterations, so the route depends on
// the seed alone; the deadline only guards against a runaway search, and
// when it passes the attempts say so (stopped_by_time) whatever they found.
SearchAttempts searchFeasible(SphereProbe& probe, CollisionWorld& world, const Eigen::Vector3d& start,
                              const Eigen::Vector3d& goal, SearchSettings settings, int rounds,
                              std::uint64_t first_attempt, const Deadline& deadline) {
  SearchAttempts out;
  std::uint64_t total_iterations = 0;
  std::string last_reason;
  int count = 0;
  for (int round = 0; round < rounds; ++round) {
    for (const Attempt& a : kAttempts) {
      if (deadline.passed()) {
        out.stopped_by_time = true;
        break;
      }
      const double radius = a.radius_share * probe.radiusMm();
      SphereProbe stage(world, radius, checkMargin(radius, settings.check_resolution_mm), probe.region());
      settings.first_solution_iterations = a.iterations << round;
      settings.attempt = first_attempt + static_cast<std::uint64_t>(count++);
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
        const Polyline shrunk = path;
        path = retractToFree(probe, path, kRetractSpacingMm, settings.check_resolution_mm, deadline);
        if (path.empty()) {
          const double width = narrowestPassageMm(world, shrunk, settings.check_resolution_mm);
          if (!(out.narrowest_passage_mm >= width)) out.narrowest_passage_mm = width;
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
    if (out.stopped_by_time) break;
  }
  // A search or retraction the deadline ended in the last attempt leaves nothing to tell it from a failed one.
  if (deadline.passed()) out.stopped_by_time = true;
  std::string radii;
  for (const Attempt& a : kAttempts) radii += (radii.empty() ? "" : ", ") + mm(a.radius_share * probe.radiusMm());
  out.summary = std::to_string(count) + " RRTConnect attempts (sphere radius " + radii + " mm), " +
                std::to_string(total_iterations) + " iterations" +
                (last_reason.empty() ? "" : "; last: " + last_reason);
  return out;
}

// What makes the request unplannable, empty when nothing: the sphere, the
// bounds, the preferred clearance, the time limit and the reach ball must be
// ones the search can work with.
std::string requestProblem(const PathRequest& request, double time_limit) {
  const double radius = request.sphere_radius_mm;
  if (!std::isfinite(radius) || radius <= 0.0) return "sphere_radius_mm must be positive, got " + mm(radius);
  const Aabb& bounds = request.bounds;
  if (!finite(bounds.min_mm) || !finite(bounds.max_mm) || !(bounds.min_mm.array() < bounds.max_mm.array()).all()) {
    return "bounds must be finite with min < max on every axis, got " + point(bounds.min_mm) + " .. " +
           point(bounds.max_mm);
  }
  const double preferred = request.preferred_clearance_mm;
  if (!std::isfinite(preferred) || preferred < 0.0) return "preferred_clearance_mm must be >= 0, got " + mm(preferred);
  if (!std::isfinite(time_limit) || time_limit <= 0.0) {
    return "time limit must be positive, got " + mm(time_limit) + " s";
  }
  const double reach = request.reach_radius_mm;
  if (!finite(request.reach_center_W) || std::isnan(reach) || reach <= 0.0) {
    return "the reach ball must have a finite centre and a positive radius, got " + point(request.reach_center_W) +
           ", " + mm(reach) + " mm";
  }
  return {};
}

// The box, cut down to the reach ball's own box: the OMPL space samples no
// more than it must.
Region searchRegion(const PathRequest& request) {
  const double reach = request.reach_radius_mm;
  Region region;
  region.box = request.bounds;
  region.reach_center_W = request.reach_center_W;
  region.reach_radius_mm = reach;
  if (std::isfinite(reach)) {
    const Eigen::Vector3d extent = Eigen::Vector3d::Constant(reach);
    region.box.min_mm = request.bounds.min_mm.cwiseMax(request.reach_center_W - extent);
    region.box.max_mm = request.bounds.max_mm.cwiseMin(request.reach_center_W + extent);
  }
  return region;
}

// Why the end point `p` (the "start" or the "goal") cannot be planned from,
// empty when it can: it must lie inside the region and touch nothing.
std::string endPointProblem(const Eigen::Vector3d& p, const char* what, const PathRequest& request,
                            const Region& region, CollisionWorld& world, const PlannerSetup& setup) {
  const Aabb& bounds = request.bounds;
  const double radius = request.sphere_radius_mm;
  if (!finite(p)) return std::string(what) + " is not finite";
  if (!bounds.contains(p)) {
    return std::string(what) + " " + point(p) + " lies outside the bounds " + point(bounds.min_mm) + " .. " +
           point(bounds.max_mm);
  }
  if (!region.contains(p)) {
    return std::string(what) + " " + point(p) + " lies " + mm(region.beyondReachMm(p)) +
           " mm beyond the hand's reach (a ball of radius " + mm(request.reach_radius_mm) + " mm around " +
           point(request.reach_center_W) + ")";
  }
  int obstacle = -1;
  const double d = world.sphereDistance(p, radius, &obstacle);
  if (d > 0.0) return {};
  std::string name = "#" + std::to_string(obstacle);
  if (setup.scene && obstacle >= 0 && obstacle < static_cast<int>(setup.scene->obstacles.size())) {
    name = "'" + setup.scene->obstacles[obstacle].name + "'";
  }
  return "the sphere (radius " + mm(radius) + " mm) at the " + what + " " + point(p) + " touches obstacle " + name +
         " (signed distance " + mm(d) + " mm)";
}

// The solved result for `path` once the dense re-check passes it; a failure
// naming the first colliding segment otherwise.
PathResult checkedResult(SphereProbe& probe, const Polyline& path, double resolution, const std::string& note) {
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
}

// The settings shared by the route searches and the optimizing planner.
SearchSettings routeSearchSettings(const PathRequest& request, const Options& options, SphereProbe& probe) {
  SearchSettings search;
  search.algorithm = "RRTConnect";
  search.range_mm = options.range_mm;
  search.check_resolution_mm = options.check_resolution_mm;
  search.medial_fraction = options.medial_fraction;
  search.preferred_clearance_mm = request.preferred_clearance_mm;
  search.clearance_weight = options.clearance_weight;
  search.seed = request.seed;
  search.line_fraction = options.line_fraction;
  if (search.line_fraction > 0.0) {
    search.line = std::make_shared<PathHint>(Polyline{request.start_W, request.goal_W}, probe);
  }
  return search;
}

// A feasible route with what was done to find it; `no_path` says why there is
// none (then `path` is empty); `cut` names the stage the time limit cut short
// (then nothing of the route may be returned).
struct Route {
  Polyline path;
  std::string note;
  std::string cut;
  std::string no_path;
};

// The answer when the time limit cut `stage` short: no path, since one found
// in the time the machine happened to give would change with its load.
PathResult timeLimitResult(const std::string& stage, double time_limit) {
  return failure(PathStatus::kTimeLimit,
                 "cut at " + mm(time_limit) + " s by the time limit, in " + stage +
                     ", before the planner's budgets were spent; a path found in the time the machine happened to "
                     "give would change with its load, so none is returned: raise the planner's time_limit "
                     "(stack.planner.options.time_limit)");
}

// Why the first route's attempts found nothing, with the narrowest passage a
// shrunk sphere went through.
std::string noRouteMessage(const SearchAttempts& attempts, const PathRequest& request) {
  const double radius = request.sphere_radius_mm;
  const double reach = request.reach_radius_mm;
  std::string why = "no route for the sphere S (diameter " + mm(2.0 * radius) + " mm) from p_I to p_G";
  if (std::isfinite(reach)) why += " within the hand's reach (" + mm(reach) + " mm)";
  if (attempts.narrowest_passage_mm > 0.0) {
    why += "; the narrowest passage on the best route found is about " + mm(attempts.narrowest_passage_mm) +
           " mm wide, the sphere needs " + mm(2.0 * radius) + " mm";
  }
  return why + " (" + attempts.summary + ")";
}

// A found route shortened by OMPL's simplifier, then pulled taut, each step
// kept only when the path stays free.
Polyline shortenedRoute(SphereProbe& probe, const Polyline& found, const SearchSettings& search, int simplify_rounds,
                        const Deadline& deadline) {
  const double resolution = search.check_resolution_mm;
  Polyline path = simplifyWithOmpl(probe, found, search, simplify_rounds, false, deadline);
  if (!checkPath(probe, path, resolution).free) path = found;
  const Polyline taut = pullTaut(probe, path, kTautSpacingMm, resolution, kTautPasses);
  if (checkPath(probe, taut, resolution).free) path = taut;
  return path;
}

// The route: the straight segment when it is free; else the shortest of
// several RRTConnect routes, each shortened by OMPL's simplifier. One
// RRTConnect route is whichever way round the obstacles its trees happened
// to meet (over a panel rather than through its slot); the shortest of
// several independent ones is the route a hand would take.
Route feasibleRoute(SphereProbe& probe, CollisionWorld& world, const PathRequest& request, const Options& options,
                    SearchSettings search, const Deadline& deadline) {
  const Eigen::Vector3d& start = request.start_W;
  const Eigen::Vector3d& goal = request.goal_W;
  Route out;
  if (segmentKeepsClearance(probe, start, goal, 0.0, search.check_resolution_mm)) {
    out.path = {start, goal};
    out.note = "straight segment";
    return out;
  }
  const double direct = (goal - start).norm();
  double best_length = std::numeric_limits<double>::infinity();
  double longest = 0.0;
  int found = 0;
  int tried = 0;
  std::string first_summary;
  for (int route = 0; route < options.routes; ++route) {
    ++tried;
    // The first route may take every round (a narrow passage may need the
    // largest budgets); the others, route_rounds.
    const SearchAttempts attempts =
        searchFeasible(probe, world, start, goal, search, route == 0 ? options.max_rounds : options.route_rounds,
                       static_cast<std::uint64_t>(route) * kAttemptsPerRoute + 1, deadline);
    const std::string which = "route " + std::to_string(route + 1) + " of " + std::to_string(options.routes);
    if (attempts.stopped_by_time) {
      out.cut = "the search of " + which;
      return out;
    }
    if (attempts.path.empty()) {
      if (route > 0) continue;
      out.no_path = noRouteMessage(attempts, request);
      return out;
    }
    if (route == 0) first_summary = attempts.summary;
    search.attempt = kSimplifierAttempt + static_cast<std::uint64_t>(route) * kAttemptsPerRoute;
    Polyline path = shortenedRoute(probe, attempts.path, search, options.simplify_rounds, deadline);
    if (deadline.passed()) {
      out.cut = "the shortening of " + which;
      return out;
    }
    const double length = pathLength(path);
    ++found;
    longest = std::max(longest, length);
    if (length < best_length) {
      best_length = length;
      out.path = std::move(path);
    }
    if (best_length <= kGoodEnoughRatio * direct) break;
  }
  out.note = first_summary + "; shortest of " + std::to_string(found) + " route(s) in " + std::to_string(tried) +
             " searches: " + mm(best_length) + " mm (longest " + mm(longest) + " mm, straight distance " + mm(direct) +
             " mm)";
  return out;
}

// An optimizing planner then searches for a better path at the true radius,
// drawing a share of its samples around the feasible one: alone, RRT*, BIT*
// and PRM* rarely find a narrow passage within seconds. Its path replaces the
// route's unless it lengthens it by more than max_stretch.
void optimizeRoute(SphereProbe& probe, const PathRequest& request, const Options& options, const SearchSettings& search,
                   const Deadline& deadline, Route& route) {
  const double resolution = search.check_resolution_mm;
  SearchSettings optimize = search;
  optimize.algorithm = options.algorithm;
  optimize.first_solution_iterations = kOptimizerFirstSolutionIterations;
  optimize.improvement_iterations = options.max_iterations > 0 ? static_cast<std::uint64_t>(options.max_iterations)
                                                               : defaultImprovementIterations(options.algorithm);
  optimize.hint = std::make_shared<PathHint>(route.path, probe);
  optimize.hint_fraction = kHintFraction;
  optimize.attempt = kOptimizerAttempt;
  const SearchOutcome outcome = searchWithOmpl(probe, request.start_W, request.goal_W, optimize, deadline);
  if (outcome.stopped_by_time) {
    route.cut = options.algorithm + "'s optimisation";
    return;
  }
  const double longest = (1.0 + options.max_stretch) * pathLength(route.path);
  if (outcome.solved && pathLength(outcome.path) > longest) {
    route.note += "; " + options.algorithm + "'s path left out (it lengthened the route by more than " +
                  mm(100.0 * options.max_stretch) + " %)";
  } else if (outcome.solved && checkPath(probe, outcome.path, resolution).free) {
    // Shortcuts judged by the objective keep what the optimizer gained.
    const Polyline simplified =
        simplifyWithOmpl(probe, outcome.path, optimize, options.simplify_rounds, true, deadline);
    if (deadline.passed()) {
      route.cut = "the simplification of " + options.algorithm + "'s path";
      return;
    }
    route.path = checkPath(probe, simplified, resolution).free ? simplified : outcome.path;
    route.note += "; " + options.algorithm + " optimised it (" + std::to_string(outcome.iterations) + " iterations)";
  } else {
    route.note +=
        "; " + options.algorithm + " found no path of its own (" + std::to_string(outcome.iterations) + " iterations)";
  }
}

// Clearance, traded against length: the smoothing may lengthen the route
// by max_stretch at most, so that it does not become a detour of its own.
// Returns the route unchanged (and says so in its note) otherwise.
Polyline smoothedRoute(SphereProbe& probe, const Options& options, double preferred, const Deadline& deadline,
                       Route& route) {
  const double resolution = options.check_resolution_mm;
  SmoothingSettings smoothing;
  smoothing.preferred_clearance_mm = preferred;
  smoothing.spacing_mm = options.smooth_spacing_mm;
  smoothing.iterations = options.smooth_iterations;
  smoothing.check_spacing_mm = resolution;
  const Polyline smoothed = smoothForClearance(probe, route.path, smoothing, deadline);
  const Polyline reduced = reduceKeepingClearance(probe, smoothed, smoothing, deadline);
  if (deadline.passed()) {
    route.cut = "the clearance smoothing";
    return route.path;
  }
  const double longest = (1.0 + options.max_stretch) * pathLength(route.path);
  for (const Polyline* candidate : {&reduced, &smoothed}) {
    if (pathLength(*candidate) <= longest && checkPath(probe, *candidate, resolution).free) return *candidate;
  }
  route.note +=
      "; clearance smoothing left out (it lengthened the route by more than " + mm(100.0 * options.max_stretch) + " %)";
  return route.path;
}

}  // namespace

OmplPlanner::OmplPlanner(const PlannerSetup& setup, const PluginOptions& options)
    : OmplPlanner(setup, parseOptions(options)) {}

OmplPlanner::OmplPlanner(const PlannerSetup& setup, const Options& options) : setup_(setup), options_(options) {}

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
  const double time_limit = options_.time_limit_s > 0.0 ? options_.time_limit_s : request.time_limit_s;
  if (auto why = requestProblem(request, time_limit); !why.empty()) return failure(PathStatus::kFailed, why);
  const Deadline deadline(time_limit);
  const double radius = request.sphere_radius_mm;
  const double resolution = options_.check_resolution_mm;
  const double preferred = request.preferred_clearance_mm;
  const Region region = searchRegion(request);
  SphereProbe probe(world, radius, checkMargin(radius, resolution), region);
  if (auto why = endPointProblem(request.start_W, "start", request, region, world, setup_); !why.empty()) {
    return failure(PathStatus::kInvalidStart, why);
  }
  if (auto why = endPointProblem(request.goal_W, "goal", request, region, world, setup_); !why.empty()) {
    return failure(PathStatus::kInvalidGoal, why);
  }
  const Eigen::Vector3d& start = request.start_W;
  const Eigen::Vector3d& goal = request.goal_W;
  if ((goal - start).norm() < 1e-9 || segmentKeepsClearance(probe, start, goal, preferred, resolution)) {
    return checkedResult(probe, {start, goal}, resolution, "");
  }

  const SearchSettings search = routeSearchSettings(request, options_, probe);
  Route route = feasibleRoute(probe, world, request, options_, search, deadline);
  if (!route.cut.empty()) return timeLimitResult(route.cut, time_limit);
  if (!route.no_path.empty()) return failure(PathStatus::kNoPath, route.no_path);
  if (isOptimizingAlgorithm(options_.algorithm)) {
    optimizeRoute(probe, request, options_, search, deadline, route);
    if (!route.cut.empty()) return timeLimitResult(route.cut, time_limit);
  }
  Polyline best = route.path;
  if (options_.smooth_iterations > 0 && preferred > 0.0) {
    best = smoothedRoute(probe, options_, preferred, deadline, route);
    if (!route.cut.empty()) return timeLimitResult(route.cut, time_limit);
  }
  return checkedResult(probe, best, resolution, route.note);
}

}  // namespace narrowgap::planner_ompl
