#include "narrowgap/planner/reach.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

// Spine joints sampled beyond their corners, for a bound between them.
constexpr int kSpineSamples = 256;
// Corners are enumerated up to this many spine joints (2^n configurations).
constexpr int kMaxCornerJoints = 10;

}  // namespace

ReachBall handReach(const ManikinModel& model, Side side, const Eigen::VectorXd& q, const std::string& foot_lock) {
  const HandInfo& hand = model.hand(side);
  const int tip_link = model.frames[hand.end_effector].link;
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);

  ReachBall ball;
  ball.center_W = data.p_WJ[hand.shoulder_root];
  // The arm: joint origins from the first arm joint down to the fingertip.
  Eigen::Vector3d previous = ball.center_W;
  for (int link : model.chain(tip_link)) {
    if (!model.isAncestor(hand.shoulder_root, link)) continue;
    ball.arm_mm += (data.p_WJ[link] - previous).norm();
    previous = data.p_WJ[link];
  }
  ball.arm_mm += (data.X_WF[hand.end_effector].translation() - previous).norm();

  // The spine: revolute joints between the root's links (which carry both
  // legs) and the arm.
  const int right_sole = model.frames[model.right_foot.sole].link;
  const int left_sole = model.frames[model.left_foot.sole].link;
  std::vector<int> spine;
  int pelvis = -1;  // the last link both legs hang from: its joint turns about the hips
  for (int link : model.chain(model.links[hand.shoulder_root].parent)) {
    const bool trunk_base = model.isAncestor(link, right_sole) && model.isAncestor(link, left_sole);
    if (trunk_base) pelvis = link;
    if (!trunk_base && model.links[link].type == JointType::kRevolute) spine.push_back(link);
  }
  const auto displacement = [&](const Eigen::VectorXd& q_spine) {
    forwardKinematics(model, data, q_spine);
    return (data.p_WJ[hand.shoulder_root] - ball.center_W).norm();
  };
  Eigen::VectorXd q_try = q;
  if (static_cast<int>(spine.size()) <= kMaxCornerJoints) {
    for (unsigned corner = 0; corner < (1u << spine.size()); ++corner) {
      for (std::size_t j = 0; j < spine.size(); ++j) {
        const Link& l = model.links[spine[j]];
        q_try[spine[j]] = (corner >> j) & 1u ? l.upper : l.lower;
      }
      ball.trunk_mm = std::max(ball.trunk_mm, displacement(q_try));
    }
  }
  std::mt19937_64 rng(0x5EEDu);
  for (int k = 0; k < kSpineSamples; ++k) {
    for (int link : spine) {
      const Link& l = model.links[link];
      q_try[link] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    ball.trunk_mm = std::max(ball.trunk_mm, displacement(q_try));
  }

  // The pelvis over a locked foot: a lean about the hips, which carries the
  // arm's first joint on a circle of the hips' distance, and a shift.
  if (foot_lock != "none") {
    forwardKinematics(model, data, q);
    const Eigen::Vector3d hips = pelvis >= 0 ? data.p_WJ[pelvis] : ball.center_W;
    const double lever = (ball.center_W - hips).norm() + ball.trunk_mm;
    ball.lean_mm = 2.0 * lever * std::sin(0.5 * kMaxPelvisLeanDeg * std::numbers::pi / 180.0) + kMaxPelvisShiftMm;
  }
  ball.radius_mm = ball.arm_mm + ball.trunk_mm + ball.lean_mm;
  return ball;
}

}  // namespace narrowgap
