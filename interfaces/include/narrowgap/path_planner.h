// The path planner backend: a collision-free path for the sphere S between two
// points, the first step of the paper's method (section 4.2).
//
// Threading contract: an instance is used by one thread at a time; clone() may
// be called concurrently on a const instance. The CollisionWorld handed to
// plan() belongs to the calling thread; a planner that wants threads of its own
// clones it.
//
// Units: millimetres, world frame W; seconds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/geometry.h"
#include "narrowgap/options.h"

namespace narrowgap {

class CollisionWorld;

struct PlannerCapabilities {
  bool optimizing = true;               // rewards clearance, not just feasibility
  bool deterministic = true;            // same seed and inputs give the same path
  std::vector<std::string> algorithms;  // names accepted by the `algorithm` option, if any
};

struct PathRequest {
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();  // p_I
  Eigen::Vector3d goal_W = Eigen::Vector3d::Zero();   // p_G
  double sphere_radius_mm = 5.0;
  // Clearance the planner tries to keep (not guaranteed), mm.
  double preferred_clearance_mm = 15.0;
  // A wall-clock guard, seconds. A planner stops on budgets of its own
  // (iterations, states) so that a seed gives one path however loaded the
  // machine; when this limit cuts it short it returns kTimeLimit, never a
  // path found in the time it happened to have.
  double time_limit_s = 2.0;
  Aabb bounds;  // where the sphere's centre may go
  std::uint64_t seed = 1;
  // (API 1.1) The hand's reach: a ball the sphere's centre must not leave, so
  // that no route goes where the arm cannot follow; radius infinity for none.
  // The host computes it from the manikin (docs/planner.md, "The reach").
  Eigen::Vector3d reach_center_W = Eigen::Vector3d::Zero();
  double reach_radius_mm = std::numeric_limits<double>::infinity();
};

enum class PathStatus {
  kSolved,
  kNoPath,        // none found within the planner's budget
  kInvalidStart,  // the sphere at the start touches an obstacle or leaves the bounds
  kInvalidGoal,
  kFailed,  // internal failure; message says why
  // (API 1.2) The wall-clock time limit cut the search before its budgets
  // were spent: no verdict, since a cut search gives a path that depends on
  // the machine's speed and load. The message names the limit and the stage.
  kTimeLimit,
};

inline const char* pathStatusName(PathStatus status) {
  switch (status) {
    case PathStatus::kSolved:
      return "solved";
    case PathStatus::kNoPath:
      return "no_path";
    case PathStatus::kInvalidStart:
      return "invalid_start";
    case PathStatus::kInvalidGoal:
      return "invalid_goal";
    case PathStatus::kFailed:
      return "failed";
    case PathStatus::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

struct PathResult {
  PathStatus status = PathStatus::kFailed;
  // Vertices of the piecewise-linear path, start first, goal last; every
  // segment is collision free for the sphere when checked densely.
  std::vector<Eigen::Vector3d> waypoints_W;
  double length_mm = 0.0;
  double min_clearance_mm = 0.0;  // least sphere clearance along the path
  double planning_time_s = 0.0;
  std::string message;
  bool solved() const { return status == PathStatus::kSolved; }
};

class PathPlanner {
 public:
  PathPlanner() = default;
  PathPlanner(const PathPlanner&) = delete;
  PathPlanner& operator=(const PathPlanner&) = delete;
  virtual ~PathPlanner() = default;

  virtual PlannerCapabilities capabilities() const = 0;
  virtual std::unique_ptr<PathPlanner> clone() const = 0;

  // Plans for the sphere using world.sphereDistance / sphereFree. Never throws
  // for "no path": that is a status.
  virtual PathResult plan(const PathRequest& request, CollisionWorld& world) = 0;
};

struct PlannerSetup {
  std::shared_ptr<const SceneGeometry> scene;
};

}  // namespace narrowgap
