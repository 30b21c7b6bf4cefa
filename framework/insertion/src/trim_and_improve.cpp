#include "trim_and_improve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "narrowgap/insertion/gap_region.h"
#include "narrowgap/manikin/balance.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/scene/mesh_io.h"
#include "search_common.h"

namespace narrowgap::insertion_internal {

namespace {

// What is appended to a trimmed motion is checked as densely as the motion
// was before it is kept, so the motion's least distances are kept up to
// date here rather than re-checked at the end.
struct AppendedSteps {
  PoseEvaluator& eval;
  const InsertionOptions& opt;
  double least;
  double least_self;

  bool allowed(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) {
    const StepDistances d = stepDistances(eval, &qa, qb, opt.dense_step_mm, std::max(least, 0.0),
                                          std::max(least_self, opt.self_contact_mm), opt.self_contact_mm);
    if (d.obstacle_mm <= 0.0 || d.self_mm <= opt.self_contact_mm) return false;
    least = std::min(least, d.obstacle_mm);
    least_self = std::min(least_self, d.self_mm);
    return true;
  }
};

// The candidate's trace and insertion as one motion, densely checked and cut
// at its first bad configuration (kept: at least q_I); the contact is
// recorded in the motion. Returns the check.
DenseCheck trimAtFirstContact(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c, Motion& m) {
  PoseEvaluator& eval = search.evaluator();
  const ManikinModel& model = eval.model();
  const HandInfo& hand = model.hand(in.side);
  const InsertionOptions& opt = in.options;
  const Eigen::Vector3d direction = (in.waypoints.back() - c.p_T).normalized();
  m.theta_deg = sweepAngleDeg(in.parameters, c.angle_index);
  m.p_T = c.p_T;
  m.p_TS = c.p_TS;
  m.p_NS = c.p_NS;
  m.neg_dist_sum = c.score.neg_dist_sum;
  m.configurations = c.trace;
  m.configurations.insert(m.configurations.end(), c.insertion.begin(), c.insertion.end());
  const DenseCheck check = denseCheck(eval, m.configurations, opt.dense_step_mm, opt.self_contact_mm,
                                      search.sharedTrace().check, c.shared_length);
  if (check.first_bad < m.configurations.size()) {
    const Eigen::Vector3d tip = eval.framePosition(m.configurations[check.first_bad], hand.end_effector);
    m.first_contact_depth_mm = (tip - c.p_T).dot(direction);
    m.first_contact_shape = shapePart(search.rigid(), model, check.contact.shape);
    m.first_contact_self = check.bad_is_self;
    m.first_contact_obstacle = check.bad_is_self
                                   ? "the manikin's own " + shapePart(search.rigid(), model, check.contact.obstacle)
                                   : search.obstacleName(check.contact.obstacle);
    m.first_contact_point_W = check.contact.p_W_obstacle;
  }
  m.configurations.resize(std::max<std::size_t>(check.first_bad, 1));
  return check;
}

// The depth of the centre of mass in the support polygon of both soles at
// q; +infinity for a manikin without sole outlines (nothing to keep).
double balanceDepth(const ManikinModel& model, const Eigen::VectorXd& q) {
  if (model.right_foot.outline_F.empty() || model.left_foot.outline_F.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  return balanceState(model, data, {Side::kRight, Side::kLeft}).depth_mm;
}

// (2) the depth: the fingertip dragged on toward p_N. The hand first keeps
// the orientation the insertion gave it (inside the opening it translates,
// as it went in); where that cannot go on, it may turn, the wrist rotation
// held. An unreached solve is never kept. Then (1) the clearance: settle at
// the reached fingertip position with the repulsive potential on, kept when
// it adds clearance. Returns the clearance at the goal.
double dragAndSettle(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c, AppendedSteps& steps,
                     Motion& m) {
  PoseEvaluator& eval = search.evaluator();
  const HandInfo& hand = eval.model().hand(in.side);
  const InsertionOptions& opt = in.options;
  const auto stepFree = [&](const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) { return steps.allowed(qa, qb); };
  const Eigen::Matrix3d R_hold = eval.framePose(m.configurations.back(), hand.end_effector).linear();
  const DragSolve solve = [&](const Eigen::VectorXd& q, const Eigen::Vector3d& target,
                              bool turn) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd q_new = turn ? search.predictManikinConfig(q, target, q[hand.wrist_rotation], true, nullptr)
                                 : search.predictManikinConfig(q, target, c.theta_rad, true, &R_hold);
    if (!search.reached()) return std::nullopt;
    return q_new;
  };
  const std::vector<Eigen::VectorXd> dragged =
      dragToward(eval, hand.end_effector, m.configurations.back(), in.waypoints.back(),
                 {opt.drag_step_mm, opt.drag_min_step_mm, opt.drag_max_step_mm, opt.drag_max_steps}, solve, stepFree);
  m.configurations.insert(m.configurations.end(), dragged.begin(), dragged.end());
  const Eigen::VectorXd q = m.configurations.back();
  const Eigen::Vector3d tip = eval.framePosition(q, hand.end_effector);
  double goal_clearance = eval.signedDistance(q).distance_mm;
  const Eigen::VectorXd q_settled = search.predictManikinConfig(q, tip, c.theta_rad, true, &R_hold);
  if (search.reached() && (eval.framePosition(q_settled, hand.end_effector) - tip).norm() < 0.5) {
    const double d_settled = eval.signedDistance(q_settled).distance_mm;
    // Kept when it adds clearance without taking the goal out of balance
    // (below the margin and below where it was), or when it brings a goal
    // short of the margin nearer to it and stays clear.
    const double margin = in.stance.balance_margin_mm;
    const double depth = balanceDepth(eval.model(), q), depth_settled = balanceDepth(eval.model(), q_settled);
    const bool keeps_balance = depth_settled >= std::min(margin, depth);
    const bool steadier = depth < margin && depth_settled > depth && d_settled > 0.0;
    if (((d_settled > goal_clearance && keeps_balance) || steadier) && stepFree(q, q_settled)) {
      m.configurations.push_back(q_settled);
      goal_clearance = d_settled;
    }
  }
  return goal_clearance;
}

// Per body shape: 1 when it is on a foot (the sole frame's link or a link
// below it), whose shapes stand on the floor.
std::vector<char> footShapes(const ManikinModel& model) {
  std::vector<char> foot_link(model.links.size(), 0);
  for (Side s : {Side::kRight, Side::kLeft}) {
    const int sole = model.foot(s).sole;
    if (sole >= 0) foot_link[model.frames[sole].link] = 1;
  }
  for (std::size_t l = 0; l < model.links.size(); ++l) {  // parents come first
    const int parent = model.links[l].parent;
    if (parent >= 0 && foot_link[parent]) foot_link[l] = 1;
  }
  std::vector<char> out(model.body.shapes.size(), 0);
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = foot_link[model.body.shapes[s].link];
  return out;
}

}  // namespace

void checkStance(const ManikinModel& model, const Stance& stance, Motion& m) {
  KinematicsData data(model);
  const bool outlined = !model.right_foot.outline_F.empty() && !model.left_foot.outline_F.empty();
  m.balance_margin_mm = stance.balance_margin_mm;
  m.sole_lift_mm = 0.0;
  m.floor_lowest_mm = stance.floor ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  m.floor_shape.clear();
  m.floor_index = -1;
  const std::vector<char> on_feet = footShapes(model);
  for (std::size_t i = 0; i < m.configurations.size(); ++i) {
    forwardKinematics(model, data, m.configurations[i]);
    updateFrames(model, data);
    for (Side s : {Side::kRight, Side::kLeft}) {
      m.sole_lift_mm = std::max(m.sole_lift_mm, std::abs(data.X_WF[model.foot(s).sole].translation().z()));
    }
    if (stance.floor) {
      updateShapes(model, data);
      for (std::size_t s = 0; s < model.body.shapes.size(); ++s) {
        if (on_feet[s]) continue;
        const double height = shapeBounds(model.body.shapes[s].shape, data.X_WS[s]).min_mm.z();
        if (height < m.floor_lowest_mm) {
          m.floor_lowest_mm = height;
          m.floor_shape = model.body.shapes[s].link_name;
          m.floor_index = static_cast<int>(i);
        }
      }
    }
    if (!outlined) continue;
    const double depth = balanceState(model, data, {Side::kRight, Side::kLeft}).depth_mm;
    if (i == 0 || depth < m.least_balance_mm) {
      m.least_balance_mm = depth;
      m.least_balance_index = static_cast<int>(i);
    }
    if (i + 1 == m.configurations.size()) m.goal_balance_mm = depth;
  }
}

Motion trimAndImprove(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c) {
  PoseEvaluator& eval = search.evaluator();
  const HandInfo& hand = eval.model().hand(in.side);
  const InsertionOptions& opt = in.options;
  const Eigen::Vector3d direction = (in.waypoints.back() - c.p_T).normalized();

  Motion m;
  const DenseCheck check = trimAtFirstContact(search, in, c, m);
  AppendedSteps steps{eval, opt, check.min_distance_mm, check.min_self_distance_mm};
  const double goal_clearance = dragAndSettle(search, in, c, steps, m);

  // The kept prefix is free, and so is all that was appended; a motion bad
  // from its first configuration on is bad in the way that configuration is.
  m.collision_free = check.first_bad > 0 || check.bad_is_self;
  m.self_collision_free = check.first_bad > 0 || !check.bad_is_self;
  m.min_signed_distance_mm = steps.least;
  m.min_self_distance_mm = steps.least_self;
  m.goal_clearance_mm = goal_clearance;
  const Eigen::Vector3d p_final = eval.framePosition(m.configurations.back(), hand.end_effector);
  m.insertion_depth_mm = (p_final - c.p_T).dot(direction);
  const auto& gap = in.gap;
  m.inside_gap =
      gap ? gapContains(*gap, p_final) : m.insertion_depth_mm >= depthWithoutGapMm(opt, c.p_T, in.waypoints.back());
  checkStance(eval.model(), in.stance, m);
  return m;
}

}  // namespace narrowgap::insertion_internal
