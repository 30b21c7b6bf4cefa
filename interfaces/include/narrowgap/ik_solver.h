// The IK backend: Eq. 2 of the paper. It finds joint values that meet the hard
// targets (end-effector frame, locked feet) while maximising comfort, keeping
// balance and, when collision avoidance is on, staying out of the obstacle
// repulsive potential of Eq. 3.
//
// Threading contract: an instance is used by one thread at a time (solvers keep
// problem structure and memory between solves). clone() may be called
// concurrently on a const instance; a clone shares the immutable model. The
// CollisionWorld handed in a problem belongs to the calling thread.
//
// Units: q as in ManikinModel (mm for prismatic joints, rad for revolute),
// positions mm in the world frame W.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/options.h"

namespace narrowgap {

struct ManikinModel;  // framework/model/include/narrowgap/manikin/model.h
class CollisionWorld;

struct IkCapabilities {
  bool orientation_targets = true;  // FrameTarget::Orientation::kFull
  bool vertical_axis_free = true;   // FrameTarget::Orientation::kVerticalAxisFree
  bool balance = true;
  bool obstacle_avoidance = true;
  bool self_collision_avoidance = true;
};

// A hard target on a model frame.
struct FrameTarget {
  enum class Orientation {
    kNone,              // position only
    kFull,              // R_WF must equal R_W
    kVerticalAxisFree,  // R_WF may differ from R_W only by a turn about world z (a locked foot)
  };
  int frame = -1;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // target origin, mm
  Orientation orientation = Orientation::kNone;
  Eigen::Matrix3d R_W = Eigen::Matrix3d::Identity();
};

// The obstacle repulsive potential of Eq. 3:
// h = -eta/2 (1/d - 1/d*)^2 for d <= d*, 0 beyond.
struct RepulsivePotential {
  double eta = 1.0;         // scaling, dimensionless (relative to the comfort weights)
  double d_star_mm = 20.0;  // barrier thickness
};

struct IkProblem {
  std::vector<FrameTarget> targets;
  // The joints (link indices) the solver may move; every other joint keeps its
  // warm-start value exactly. Fixed joints such as the wrist rotation theta are
  // left out of this list.
  std::vector<int> free_joints;
  // Keep the centre of mass above the support: its horizontal projection
  // within support_radius_mm of support_center_W (x, y, mm).
  bool balance = false;
  Eigen::Vector2d support_center_W = Eigen::Vector2d::Zero();
  double support_radius_mm = 60.0;
  // Obstacle potential over the body shapes listed (empty: none); needs `world`.
  CollisionWorld* world = nullptr;
  std::vector<int> avoid_shapes;
  RepulsivePotential repulsive;
  bool self_collision_avoidance = false;  // also through `world`
  // Tolerances that count a target as met.
  double position_tolerance_mm = 0.1;
  double orientation_tolerance_rad = 0.1 * 3.14159265358979323846 / 180.0;
  int max_iterations = 50;
};

enum class IkStatus {
  kConverged,      // every target met within tolerance
  kMaxIterations,  // stopped by the iteration limit; targets_met says which hold
  kStalled,        // no further progress, some target not met (out of reach, limits)
  kFailed,         // numerical failure; q is the warm start, unchanged
};

inline const char* ikStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kMaxIterations:
      return "max_iterations";
    case IkStatus::kStalled:
      return "stalled";
    case IkStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

struct IkResult {
  IkStatus status = IkStatus::kFailed;
  int iterations = 0;
  double position_error_mm = 0.0;      // largest over the targets
  double orientation_error_rad = 0.0;  // largest over the oriented targets
  std::vector<bool> targets_met;       // one per IkProblem::targets
  double objective = 0.0;              // final cost, for diagnostics
  std::string message;
  bool converged() const { return status == IkStatus::kConverged; }
};

class IkSolver {
 public:
  IkSolver() = default;
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;
  virtual ~IkSolver() = default;

  virtual IkCapabilities capabilities() const = 0;
  virtual std::unique_ptr<IkSolver> clone() const = 0;

  // Solves `problem` from the warm start q (in), writing the solution to q
  // (out). Joint limits always hold in the result. Never throws for an
  // unreachable target: that is a status.
  virtual IkResult solve(const IkProblem& problem, Eigen::VectorXd& q) = 0;
};

struct IkSetup {
  std::shared_ptr<const ManikinModel> model;
};

}  // namespace narrowgap
