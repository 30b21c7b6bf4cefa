#include "narrowgap/insertion/backends.h"

#include <set>
#include <vector>

#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {

Backends Backends::clone() const {
  Backends out;
  out.collision = collision->clone();
  out.ik = ik->clone();
  out.planner = planner->clone();
  return out;
}

IkProblem handIkProblem(const ManikinModel& model, Side side, const std::string& foot_lock,
                        const Eigen::VectorXd& q_feet) {
  const HandInfo& hand = model.hand(side);
  KinematicsData data(model);
  forwardKinematics(model, data, q_feet);
  updateFrames(model, data);

  IkProblem problem;
  FrameTarget fingertip;
  fingertip.frame = hand.end_effector;
  problem.targets.push_back(fingertip);

  std::vector<Side> locked;
  if (foot_lock == "right" || foot_lock == "both") locked.push_back(Side::kRight);
  if (foot_lock == "left" || foot_lock == "both") locked.push_back(Side::kLeft);

  // The links both legs hang from (the root joints and the pelvis) may move
  // only when a foot is locked to hold the body up.
  const int right_sole_link = model.frames[model.right_foot.sole].link;
  const int left_sole_link = model.frames[model.left_foot.sole].link;
  std::set<int> free;
  for (int link : model.chain(model.frames[hand.end_effector].link)) {
    const bool trunk_base = model.isAncestor(link, right_sole_link) && model.isAncestor(link, left_sole_link);
    if (link != hand.wrist_rotation && (!trunk_base || !locked.empty())) free.insert(link);
  }
  Eigen::Vector2d support = Eigen::Vector2d::Zero();
  for (Side s : locked) {
    const int sole = model.foot(s).sole;
    for (int link : model.chain(model.frames[sole].link)) free.insert(link);
    FrameTarget foot;
    foot.frame = sole;
    foot.p_W = data.X_WF[sole].translation();
    foot.orientation = FrameTarget::Orientation::kVerticalAxisFree;
    foot.R_W = data.X_WF[sole].linear();
    problem.targets.push_back(foot);
    support += foot.p_W.head<2>() / static_cast<double>(locked.size());
  }
  problem.free_joints.assign(free.begin(), free.end());
  problem.balance = !locked.empty();
  problem.support_center_W = support;
  problem.support_radius_mm = locked.size() == 2 ? 120.0 : 80.0;
  return problem;
}

}  // namespace narrowgap
