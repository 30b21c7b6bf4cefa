#include "grid_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "lattice_search.h"
#include "narrowgap/collision_world.h"
#include "segment_clearance.h"

namespace narrowgap::planner_grid {

namespace {

using Clock = std::chrono::steady_clock;

// The refinement's node budget: kRefineFactor times the first search's, at
// least kLeastRefineNodes, at most the refine_nodes option.
constexpr std::size_t kRefineFactor = 8;
constexpr std::size_t kLeastRefineNodes = 20000;

std::string mm(double v) { return std::to_string(v) + " mm"; }

// Why the sphere cannot be at p_W ("" when it can).
std::string invalidReason(const PathRequest& request, const Eigen::Vector3d& p_W, double clearance) {
  if (!std::isfinite(p_W.x()) || !std::isfinite(p_W.y()) || !std::isfinite(p_W.z())) return "is not finite";
  if (!request.bounds.contains(p_W)) return "lies outside the planning bounds";
  const double beyond = (p_W - request.reach_center_W).norm() - request.reach_radius_mm;
  if (beyond > 0.0) return "lies " + mm(beyond) + " beyond the hand's reach";
  if (!(clearance > 0.0)) return "makes the sphere touch an obstacle (clearance " + mm(clearance) + ")";
  return {};
}

// Greedy shortcuts: from each kept vertex, the farthest later vertex whose
// straight segment keeps the clearance of the vertices it replaces (at most
// the preferred clearance), less the slack.
LatticePath shortcut(const LatticePath& path, double preferred_mm, double slack_mm, const ClearanceFn& clearance) {
  LatticePath out;
  const std::size_t last = path.points_W.size() - 1;
  std::size_t i = 0;
  out.points_W.push_back(path.points_W[0]);
  out.clearances_mm.push_back(path.clearances_mm[0]);
  while (i < last) {
    std::size_t best = i + 1;
    double replaced = std::min(path.clearances_mm[i], path.clearances_mm[i + 1]);
    for (std::size_t j = i + 2; j <= last; ++j) {
      replaced = std::min(replaced, path.clearances_mm[j]);
      const double threshold = std::max(0.0, std::min(replaced, preferred_mm) - slack_mm);
      // Strictly positive: the segment must stay free.
      if (!clearanceAtLeast(clearance, path.points_W[i], path.clearances_mm[i], path.points_W[j], path.clearances_mm[j],
                            std::max(threshold, 1e-9))) {
        break;
      }
      best = j;
    }
    out.points_W.push_back(path.points_W[best]);
    out.clearances_mm.push_back(path.clearances_mm[best]);
    i = best;
  }
  return out;
}

// The lattice search from start to goal, then, with refine_nodes, a second
// search for more clearance near the first path. `how` says what was done.
SearchResult searchPath(const PathRequest& request, const Options& options, const ClearanceFn& clearance,
                        double c_start, double c_goal, Clock::time_point deadline, std::string& how) {
  SearchInputs inputs;
  inputs.request = &request;
  inputs.start_clearance_mm = c_start;
  inputs.goal_clearance_mm = c_goal;
  inputs.heuristic_weight = options.search_heuristic_weight;
  inputs.clearance_weight = options.search_clearance_weight;
  inputs.max_nodes = static_cast<std::size_t>(options.max_nodes);
  inputs.deadline = deadline;
  SearchResult search = searchLattice(inputs, options, clearance);
  if (search.outcome != SearchOutcome::kFound) return search;
  how = "search: " + search.message;
  if (options.refine_nodes > 0) {
    // More clearance near the first path, within a node budget (repeatable) and the time left.
    const LatticePath first = shortcut(search.path, 0.0, 0.0, clearance);
    inputs.heuristic_weight = options.refine_heuristic_weight;
    inputs.clearance_weight = options.clearance_weight;
    // Worth a few times the first search, not more: where the first search
    // was easy, a clearer path is rarely far.
    inputs.max_nodes = std::min(static_cast<std::size_t>(options.refine_nodes),
                                std::max<std::size_t>(kLeastRefineNodes, kRefineFactor * search.nodes));
    inputs.tube_W = &first.points_W;
    inputs.tube_radius_mm = options.refine_radius_mm;
    SearchResult refined = searchLattice(inputs, options, clearance);
    how += "; refinement: " + refined.message;
    // A refinement the clock cut would make the path depend on the machine's load.
    if (refined.outcome == SearchOutcome::kTimeLimit) return refined;
    if (refined.outcome == SearchOutcome::kFound) search = std::move(refined);
  }
  return search;
}

// The path's waypoints, length and least clearance (between the waypoints
// too, to the clearance tolerance) into `result`.
void measurePath(const LatticePath& path, double end_clearance_mm, double tolerance_mm, const ClearanceFn& clearance,
                 PathResult& result) {
  result.waypoints_W = path.points_W;
  result.length_mm = 0.0;
  result.min_clearance_mm = end_clearance_mm;
  for (std::size_t i = 1; i < path.points_W.size(); ++i) {
    result.length_mm += (path.points_W[i] - path.points_W[i - 1]).norm();
    result.min_clearance_mm =
        std::min(result.min_clearance_mm, leastClearance(clearance, path.points_W[i - 1], path.clearances_mm[i - 1],
                                                         path.points_W[i], path.clearances_mm[i], tolerance_mm));
  }
}

}  // namespace

GridPlanner::GridPlanner(const narrowgap::PlannerSetup& /*setup*/, const narrowgap::PluginOptions& options)
    : options_(parseOptions(options)) {}

GridPlanner::GridPlanner(const Options& options) : options_(options) {}

narrowgap::PlannerCapabilities GridPlanner::capabilities() const {
  narrowgap::PlannerCapabilities caps;
  caps.optimizing = true;  // the edge cost rewards clearance
  caps.deterministic = true;
  return caps;
}

std::unique_ptr<narrowgap::PathPlanner> GridPlanner::clone() const { return std::make_unique<GridPlanner>(options_); }

PathResult GridPlanner::plan(const PathRequest& request, narrowgap::CollisionWorld& world) {
  const auto t0 = Clock::now();
  const double time_limit_s = options_.time_limit_s > 0.0 ? options_.time_limit_s : request.time_limit_s;
  const double radius = request.sphere_radius_mm;
  // The reach ball enters as one more obstacle, its outside: the clearance is
  // the least of the sphere's and the depth inside the ball, still 1-Lipschitz,
  // so the lattice's and the shortcuts' conservative checks keep the path in it.
  const Eigen::Vector3d reach_center = request.reach_center_W;
  const double reach = request.reach_radius_mm;
  const ClearanceFn clearance = [&world, radius, reach_center, reach](const Eigen::Vector3d& p_W) {
    return std::min(world.sphereDistance(p_W, radius), reach - (p_W - reach_center).norm());
  };
  PathResult result;
  const auto finish = [&](PathStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  if (!(radius > 0.0)) return finish(PathStatus::kFailed, "the sphere radius must be positive, got " + mm(radius));

  const bool start_inside = request.bounds.contains(request.start_W);
  const bool goal_inside = request.bounds.contains(request.goal_W);
  const double c_start = start_inside ? clearance(request.start_W) : 0.0;
  const double c_goal = goal_inside ? clearance(request.goal_W) : 0.0;
  if (auto why = invalidReason(request, request.start_W, c_start); !why.empty()) {
    return finish(PathStatus::kInvalidStart, "the start " + why);
  }
  if (auto why = invalidReason(request, request.goal_W, c_goal); !why.empty()) {
    return finish(PathStatus::kInvalidGoal, "the goal " + why);
  }

  LatticePath path;
  std::string how;
  const double wanted = std::min({request.preferred_clearance_mm, c_start, c_goal}) - options_.shortcut_slack_mm;
  if (clearanceAtLeast(clearance, request.start_W, c_start, request.goal_W, c_goal, std::max(wanted, 1e-9))) {
    path.points_W = {request.start_W, request.goal_W};
    path.clearances_mm = {c_start, c_goal};
    how = "straight segment";
  } else {
    SearchResult search =
        searchPath(request, options_, clearance, c_start, c_goal,
                   t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit_s)), how);
    if (search.outcome == SearchOutcome::kTooLarge) return finish(PathStatus::kFailed, search.message);
    if (search.outcome == SearchOutcome::kTimeLimit) {
      return finish(PathStatus::kTimeLimit, "cut at " + mm(time_limit_s) + " s by the time limit (" + search.message +
                                                "): raise the planner's time_limit (stack.planner.options.time_limit)");
    }
    if (search.outcome != SearchOutcome::kFound) return finish(PathStatus::kNoPath, "no path: " + search.message);
    path = options_.shortcut
               ? shortcut(search.path, request.preferred_clearance_mm, options_.shortcut_slack_mm, clearance)
               : std::move(search.path);
    how += "; " + std::to_string(path.points_W.size()) + " waypoints after shortcuts";
  }

  measurePath(path, std::min(c_start, c_goal), options_.clearance_tolerance_mm, clearance, result);
  return finish(PathStatus::kSolved, how);
}

}  // namespace narrowgap::planner_grid
