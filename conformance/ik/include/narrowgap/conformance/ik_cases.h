// Building blocks of the IK conformance cases, shared with the benchmarks:
// the free joints of a stance, seeded random configurations, the problems of a
// hand reach with a locked foot, and checks on results.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap::conformance {

// The joints of the `side` arm (from the root to the hand, the wrist rotation
// theta excluded) and of the stance leg on the same side: root, spine, one arm,
// one leg, as the insertion planner frees them.
std::vector<int> stanceFreeJoints(const ManikinModel& model, Side side);

// `base` with every joint of `free` drawn uniformly within its limits, and
// prismatic joints within base +- prismatic_range_mm as well.
Eigen::VectorXd randomConfiguration(const ManikinModel& model, const Eigen::VectorXd& base,
                                    const std::vector<int>& free, std::mt19937& rng, double prismatic_range_mm = 300.0);

// `q` with the free joints moved by uniform noise of +- revolute_rad (rad) and
// +- prismatic_mm (mm), clamped into the limits.
Eigen::VectorXd perturbed(const ManikinModel& model, const Eigen::VectorXd& q, const std::vector<int>& free,
                          std::mt19937& rng, double revolute_rad, double prismatic_mm);

// A reach with the `side` hand's end effector at its pose in `X_goal` (from
// forwardKinematics + updateFrames of a goal configuration) with `orientation`,
// and the same side's sole locked where it is in `X_goal` (kVerticalAxisFree).
IkProblem reachProblem(const ManikinModel& model, const KinematicsData& goal, Side side,
                       FrameTarget::Orientation orientation, const std::vector<int>& free);

// Forward kinematics, frames and shapes of `model` at q.
KinematicsData kinematicsAt(const ManikinModel& model, const Eigen::VectorXd& q);

// True when every joint lies within its limits (exactly: no tolerance).
bool withinLimits(const ManikinModel& model, const Eigen::VectorXd& q);

// True when every joint not in `free` has exactly the same bits in a and b.
bool othersUnchanged(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& free);

// Position error (mm) and orientation error (rad) of one target at q,
// measured independently of the solver.
struct MeasuredTarget {
  double position_mm = 0.0;
  double orientation_rad = 0.0;
};
MeasuredTarget measureTarget(const ManikinModel& model, const Eigen::VectorXd& q, const FrameTarget& target);

// True when q meets every target of `problem` within its tolerances, measured
// by measureTarget, with 1e-9 of slack for the rounding between the backend's
// and this forward kinematics.
bool allTargetsMet(const ManikinModel& model, const Eigen::VectorXd& q, const IkProblem& problem);

// The middle value (the upper one of an even count), 0 when empty.
double median(std::vector<double> values);

}  // namespace narrowgap::conformance
