#include "narrowgap/conformance/ik_cases.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace narrowgap::conformance {

std::vector<int> stanceFreeJoints(const ManikinModel& model, Side side) {
  const HandInfo& hand = model.hand(side);
  std::vector<int> free = model.chain(model.frames[hand.end_effector].link);
  const std::vector<int> leg = model.chain(model.frames[model.foot(side).sole].link);
  free.insert(free.end(), leg.begin(), leg.end());
  std::sort(free.begin(), free.end());
  free.erase(std::unique(free.begin(), free.end()), free.end());
  free.erase(std::remove(free.begin(), free.end(), hand.wrist_rotation), free.end());
  return free;
}

Eigen::VectorXd randomConfiguration(const ManikinModel& model, const Eigen::VectorXd& base,
                                    const std::vector<int>& free, std::mt19937& rng, double prismatic_range_mm) {
  Eigen::VectorXd q = base;
  for (int j : free) {
    const Link& l = model.links[j];
    double lo = l.lower, hi = l.upper;
    if (l.type == JointType::kPrismatic) {
      lo = std::max(lo, base[j] - prismatic_range_mm);
      hi = std::min(hi, base[j] + prismatic_range_mm);
    }
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

Eigen::VectorXd perturbed(const ManikinModel& model, const Eigen::VectorXd& q, const std::vector<int>& free,
                          std::mt19937& rng, double revolute_rad, double prismatic_mm) {
  Eigen::VectorXd out = q;
  for (int j : free) {
    const Link& l = model.links[j];
    const double r = l.type == JointType::kPrismatic ? prismatic_mm : revolute_rad;
    out[j] = std::clamp(q[j] + std::uniform_real_distribution<double>(-r, r)(rng), l.lower, l.upper);
  }
  return out;
}

IkProblem reachProblem(const ManikinModel& model, const KinematicsData& goal, Side side,
                       FrameTarget::Orientation orientation, const std::vector<int>& free) {
  IkProblem p;
  p.free_joints = free;
  FrameTarget hand;
  hand.frame = model.hand(side).end_effector;
  hand.p_W = goal.X_WF[hand.frame].translation();
  hand.R_W = goal.X_WF[hand.frame].linear();
  hand.orientation = orientation;
  FrameTarget foot;
  foot.frame = model.foot(side).sole;
  foot.p_W = goal.X_WF[foot.frame].translation();
  foot.R_W = goal.X_WF[foot.frame].linear();
  foot.orientation = FrameTarget::Orientation::kVerticalAxisFree;
  p.targets = {hand, foot};
  return p;
}

KinematicsData kinematicsAt(const ManikinModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  updateShapes(model, data);
  return data;
}

bool withinLimits(const ManikinModel& model, const Eigen::VectorXd& q) {
  for (int j = 0; j < model.dof(); ++j) {
    if (!(q[j] >= model.links[j].lower && q[j] <= model.links[j].upper)) return false;
  }
  return true;
}

bool othersUnchanged(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& free) {
  if (a.size() != b.size()) return false;
  for (int j = 0; j < a.size(); ++j) {
    if (std::find(free.begin(), free.end(), j) != free.end()) continue;
    if (std::memcmp(&a[j], &b[j], sizeof(double)) != 0) return false;
  }
  return true;
}

MeasuredTarget measureTarget(const ManikinModel& model, const Eigen::VectorXd& q, const FrameTarget& target) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  const Eigen::Isometry3d& X = data.X_WF[target.frame];
  MeasuredTarget m;
  m.position_mm = (X.translation() - target.p_W).norm();
  if (target.orientation == FrameTarget::Orientation::kFull) {
    m.orientation_rad = Eigen::AngleAxisd(target.R_W.transpose() * X.linear()).angle();
  } else if (target.orientation == FrameTarget::Orientation::kVerticalAxisFree) {
    // The sole's "up" in the target must still point up: only a turn about z remains.
    const Eigen::Vector3d up = X.linear() * (target.R_W.transpose() * Eigen::Vector3d::UnitZ());
    m.orientation_rad = std::atan2(up.head<2>().norm(), up.z());
  }
  return m;
}

bool allTargetsMet(const ManikinModel& model, const Eigen::VectorXd& q, const IkProblem& problem) {
  constexpr double kSlack = 1e-9;
  for (const FrameTarget& t : problem.targets) {
    const MeasuredTarget m = measureTarget(model, q, t);
    if (!(m.position_mm <= problem.position_tolerance_mm + kSlack)) return false;
    if (!(m.orientation_rad <= problem.orientation_tolerance_rad + kSlack)) return false;
  }
  return true;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace narrowgap::conformance
