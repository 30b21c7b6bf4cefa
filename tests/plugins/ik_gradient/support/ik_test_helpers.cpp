#include "ik_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace narrowgap::testing {

KinematicsData kinematicsAt(const ManikinModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  updateShapes(model, data);
  return data;
}

IkProblem rightReach(const ManikinModel& model, const KinematicsData& goal, FrameTarget::Orientation orientation,
                     const std::vector<int>& free) {
  IkProblem p;
  FrameTarget hand;
  hand.frame = model.right_hand.end_effector;
  hand.p_W = goal.X_WF[hand.frame].translation();
  hand.orientation = orientation;
  hand.R_W = goal.X_WF[hand.frame].linear();
  FrameTarget foot;
  foot.frame = model.right_foot.sole;
  foot.p_W = goal.X_WF[foot.frame].translation();
  foot.orientation = FrameTarget::Orientation::kVerticalAxisFree;
  foot.R_W = goal.X_WF[foot.frame].linear();
  p.targets = {hand, foot};
  p.free_joints = free;
  return p;
}

Eigen::VectorXd perturb(const ManikinModel& model, const Eigen::VectorXd& q, const std::vector<int>& free,
                        std::mt19937& rng, double revolute_rad, double prismatic_mm) {
  Eigen::VectorXd out = q;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j : free) {
    const Link& l = model.links[j];
    const double amount = l.type == JointType::kPrismatic ? prismatic_mm : revolute_rad;
    out[j] = std::clamp(q[j] + amount * unit(rng), l.lower, l.upper);
  }
  return out;
}

TargetError measure(const ManikinModel& model, const Eigen::VectorXd& q, const FrameTarget& target) {
  const KinematicsData data = kinematicsAt(model, q);
  const Eigen::Isometry3d& X_WF = data.X_WF[target.frame];
  TargetError err;
  err.position_mm = (X_WF.translation() - target.p_W).norm();
  if (target.orientation == FrameTarget::Orientation::kFull) {
    err.orientation_rad = Eigen::AngleAxisd(target.R_W.transpose() * X_WF.linear()).angle();
  } else if (target.orientation == FrameTarget::Orientation::kVerticalAxisFree) {
    // The target's vertical, carried by the frame, must still be vertical.
    const Eigen::Vector3d up = X_WF.linear() * (target.R_W.transpose() * Eigen::Vector3d::UnitZ());
    err.orientation_rad = std::acos(std::clamp(up.z(), -1.0, 1.0));
  }
  return err;
}

bool allTargetsMet(const ManikinModel& model, const Eigen::VectorXd& q, const IkProblem& problem) {
  constexpr double kSlack = 1e-9;
  for (const FrameTarget& t : problem.targets) {
    const TargetError e = measure(model, q, t);
    if (!(e.position_mm <= problem.position_tolerance_mm + kSlack)) return false;
    if (!(e.orientation_rad <= problem.orientation_tolerance_rad + kSlack)) return false;
  }
  return true;
}

bool withinLimits(const ManikinModel& model, const Eigen::VectorXd& q) {
  for (int j = 0; j < model.dof(); ++j) {
    if (!(q[j] >= model.links[j].lower && q[j] <= model.links[j].upper)) return false;
  }
  return true;
}

bool othersUnchanged(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& free) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    if (std::find(free.begin(), free.end(), static_cast<int>(j)) != free.end()) continue;
    if (std::memcmp(&a[j], &b[j], sizeof(double)) != 0) return false;
  }
  return true;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace narrowgap::testing
