// Small checks and problem builders of the gradient IK tests, measured with
// the framework's kinematics, not the solver's.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap::testing {

KinematicsData kinematicsAt(const ManikinModel& model, const Eigen::VectorXd& q);

// The right hand's end effector at its pose in `goal` (position, and the
// orientation when `orientation` is kFull), the right sole locked where it is
// in `goal` (kVerticalAxisFree).
IkProblem rightReach(const ManikinModel& model, const KinematicsData& goal, FrameTarget::Orientation orientation,
                     const std::vector<int>& free);

// `q` with the free joints moved by up to +- revolute_rad / prismatic_mm, clamped.
Eigen::VectorXd perturb(const ManikinModel& model, const Eigen::VectorXd& q, const std::vector<int>& free,
                        std::mt19937& rng, double revolute_rad, double prismatic_mm);

struct TargetError {
  double position_mm = 0.0;
  double orientation_rad = 0.0;  // 0 for position-only targets
};
TargetError measure(const ManikinModel& model, const Eigen::VectorXd& q, const FrameTarget& target);
bool allTargetsMet(const ManikinModel& model, const Eigen::VectorXd& q, const IkProblem& problem);

bool withinLimits(const ManikinModel& model, const Eigen::VectorXd& q);
// Every joint not in `free` has the same bits in a and b.
bool othersUnchanged(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& free);

double median(std::vector<double> values);

}  // namespace narrowgap::testing
