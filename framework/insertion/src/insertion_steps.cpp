#include "narrowgap/insertion/insertion_steps.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "narrowgap/collision_world.h"

namespace narrowgap {
namespace {
constexpr int kPositionIterations = 50;
constexpr int kPoseIterations = 200;
}  // namespace

Eigen::Vector3d projectedShift(const Eigen::Vector3d& epsilon, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_N) {
  const Eigen::Vector3d n = (p_N - p_T).normalized();
  return epsilon - epsilon.dot(n) * n;
}

void configureStep(IkProblem& problem, const HandInfo& hand, const Eigen::Vector3d& p_target,
                   const Eigen::Matrix3d* R_target, bool avoid_obstacles, int body_shapes, CollisionWorld* world) {
  problem.targets[0].p_W = p_target;
  problem.targets[0].orientation = R_target ? FrameTarget::Orientation::kFull : FrameTarget::Orientation::kNone;
  auto& free = problem.free_joints;
  const auto wrist = std::find(free.begin(), free.end(), hand.wrist_rotation);
  // A full pose takes solvers more iterations than a position (Ceres: a
  // median of 11 on a warm-started trace, some far more).
  problem.max_iterations = R_target ? kPoseIterations : kPositionIterations;
  if (R_target) {
    problem.targets[0].R_W = *R_target;
    if (wrist == free.end())
      free.insert(std::upper_bound(free.begin(), free.end(), hand.wrist_rotation), hand.wrist_rotation);
  } else if (wrist != free.end()) {
    free.erase(wrist);
  }
  problem.world = world;
  problem.self_collision_avoidance = true;
  // Every body shape, or none; filled only when it changes (once per switch,
  // not once per solve).
  if (!avoid_obstacles) {
    problem.avoid_shapes.clear();
  } else if (static_cast<int>(problem.avoid_shapes.size()) != body_shapes) {
    problem.avoid_shapes.resize(static_cast<std::size_t>(body_shapes));
    std::iota(problem.avoid_shapes.begin(), problem.avoid_shapes.end(), 0);
  }
}

Eigen::Matrix3d insertionOrientation(const Eigen::Vector3d& direction_W, double theta_rad, Side side,
                                     const Eigen::Vector3d& medial_W, const Eigen::Vector3d& distal_EF,
                                     const Eigen::Vector3d& palmar_EF) {
  const Eigen::Vector3d d = direction_W.normalized();
  Eigen::Vector3d reference = medial_W - medial_W.dot(d) * d;
  if (reference.norm() < 0.1 * medial_W.norm()) reference = Eigen::Vector3d::UnitZ() - d.z() * d;
  reference.normalize();
  // Positive theta supinates: for the right hand a turn about the distal
  // axis from the medial side toward up, for the left hand the other way.
  const double roll = side == Side::kRight ? theta_rad : -theta_rad;
  const Eigen::Vector3d palmar_W = Eigen::AngleAxisd(roll, d) * reference;
  // The rotation taking (distal, palmar, distal x palmar) of EF onto (d, palmar_W, d x palmar_W).
  Eigen::Matrix3d target;
  target << d, palmar_W, d.cross(palmar_W);
  Eigen::Matrix3d own;
  const Eigen::Vector3d palmar = (palmar_EF - palmar_EF.dot(distal_EF) * distal_EF).normalized();
  own << distal_EF, palmar, distal_EF.cross(palmar);
  return target * own.transpose();
}

RigidHand rigidHand(PoseEvaluator& eval, const HandInfo& hand, const Eigen::VectorXd& q_I, Side side) {
  const ManikinModel& model = eval.model();
  eval.place(q_I);
  const KinematicsData& data = eval.data();
  const Eigen::Isometry3d X_WEF = data.X_WF[hand.end_effector];
  const Eigen::Isometry3d X_EFW = X_WEF.inverse();
  const Eigen::Vector3d wrist_W = data.p_WJ[hand.wrist_rotation];
  const Eigen::Vector3d tip_W = X_WEF.translation();
  RigidHand out;
  out.shapes = hand.hand_shapes;
  const Eigen::Vector3d distal_W = (tip_W - wrist_W).normalized();
  Eigen::Vector3d radial_W = data.X_WF[hand.index_tip].translation() - data.X_WF[hand.ring_tip].translation();
  radial_W = (radial_W - radial_W.dot(distal_W) * distal_W).normalized();
  // The palm faces the thumb's side turned a quarter about the distal axis:
  // radial x distal for the right hand, distal x radial for the left.
  const Eigen::Vector3d palmar_W = side == Side::kRight ? radial_W.cross(distal_W) : distal_W.cross(radial_W);
  out.distal_EF = X_EFW.linear() * distal_W;
  out.palmar_EF = X_EFW.linear() * palmar_W;
  const double length = (tip_W - wrist_W).norm();
  double widest_palm = 0.0;
  std::vector<double> radial_offset;
  for (int s : out.shapes) {
    out.X_EFS.push_back(X_EFW * data.X_WS[s]);
    const Eigen::Vector3d c = data.X_WS[s].translation() - wrist_W;
    const bool finger = c.dot(distal_W) > 0.6 * length;
    out.part.push_back(finger ? "fingers" : "palm");
    radial_offset.push_back(c.dot(radial_W));
    if (!finger) widest_palm = std::max(widest_palm, radial_offset.back());
  }
  // The thumb: the palm-level shape farthest to the radial side, when it
  // stands out from the others.
  for (std::size_t k = 0; k < out.shapes.size(); ++k) {
    if (out.part[k] != "palm" || radial_offset[k] < widest_palm) continue;
    double second = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < out.shapes.size(); ++j) {
      if (j != k && out.part[j] == "palm") second = std::max(second, radial_offset[j]);
    }
    if (radial_offset[k] > second + 3.0) out.part[k] = "thumb";
  }
  // The palm's breadth: its shapes' extent across the radial axis.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t k = 0; k < out.shapes.size(); ++k) {
    if (out.part[k] != "palm") continue;
    const BodyShape& shape = model.body.shapes[out.shapes[k]];
    const Eigen::Vector3d axis = data.X_WS[out.shapes[k]].linear().col(2);
    const double half =
        shape.shape.type == ShapeType::kCapsule ? 0.5 * shape.shape.length_mm * std::abs(axis.dot(radial_W)) : 0.0;
    low = std::min(low, radial_offset[k] - half - shape.shape.radius_mm);
    high = std::max(high, radial_offset[k] + half + shape.shape.radius_mm);
  }
  out.breadth_mm = high > low ? high - low : 0.0;
  return out;
}

ShapeDistance rigidHandDistance(PoseEvaluator& eval, const RigidHand& hand, const Eigen::Isometry3d& X_WEF,
                                std::vector<Eigen::Isometry3d>& poses, double max_distance_mm, int* part) {
  for (std::size_t k = 0; k < hand.shapes.size(); ++k) poses[hand.shapes[k]] = X_WEF * hand.X_EFS[k];
  const ShapeDistance d = eval.shapesDistance(poses, hand.shapes, max_distance_mm);
  if (part) {
    *part = -1;
    for (std::size_t k = 0; k < hand.shapes.size(); ++k) {
      if (hand.shapes[k] == d.shape) *part = static_cast<int>(k);
    }
  }
  return d;
}

HandSweep sweepRigidHand(PoseEvaluator& eval, const RigidHand& hand, std::vector<Eigen::Isometry3d>& poses,
                         const Eigen::Matrix3d& R_W, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                         const std::function<bool(const Eigen::Vector3d&)>& arrived, double min_step_mm,
                         double lookahead_mm) {
  HandSweep out;
  out.least_mm = lookahead_mm;
  const double length = (p_NS - p_TS).norm();
  const Eigen::Vector3d u = length > 1e-9 ? Eigen::Vector3d((p_NS - p_TS) / length) : Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WEF = Eigen::Isometry3d::Identity();
  X_WEF.linear() = R_W;
  // A coarse pass first, every lookahead: a hand too thick for the opening
  // penetrates over several of those, and one query that sees only contacts
  // refuses it. The first contact is then within one coarse step before.
  for (double s = lookahead_mm; s < length; s += lookahead_mm) {
    X_WEF.translation() = p_TS + s * u;
    if (arrived(X_WEF.translation())) break;
    int part = -1;
    const ShapeDistance d = rigidHandDistance(eval, hand, X_WEF, poses, 0.0, &part);
    if (d.distance_mm <= 0.0) {
      out.travel_mm = s;
      out.tip_W = X_WEF.translation();
      out.obstacle = d.obstacle;
      out.part = part;
      out.least_mm = d.distance_mm;
      return out;
    }
  }
  for (double s = 0.0;;) {
    X_WEF.translation() = p_TS + s * u;
    out.travel_mm = s;
    out.tip_W = X_WEF.translation();
    // Bounded: a hand farther than the bound from everything may move the bound.
    int part = -1;
    const ShapeDistance d = rigidHandDistance(eval, hand, X_WEF, poses, lookahead_mm, &part);
    out.least_mm = std::min(out.least_mm, d.distance_mm);
    if (d.distance_mm <= 0.0) {
      out.obstacle = d.obstacle;
      out.part = part;
      return out;
    }
    if (arrived(X_WEF.translation()) || s >= length) {
      out.passed = true;
      return out;
    }
    s = std::min(length, s + std::clamp(d.distance_mm, min_step_mm, lookahead_mm));
  }
}

StepDistances stepDistances(PoseEvaluator& eval, const Eigen::VectorXd* qa, const Eigen::VectorXd& qb, double step_mm,
                            double obstacle_bound, double self_bound, double self_contact_mm) {
  // A bounded query may omit whatever lies beyond the bound, and a backend's
  // broad phase (bounding boxes) cannot tell depths apart: a bound below 0
  // would hide every contact.
  obstacle_bound = std::max(obstacle_bound, 0.0);
  self_bound = std::max(self_bound, 0.0);
  StepDistances out;
  const int substeps = qa ? eval.substepsFor(*qa, qb, step_mm) : 1;
  for (int k = 1; k <= substeps; ++k) {
    const Eigen::VectorXd q = qa ? Eigen::VectorXd(*qa + (static_cast<double>(k) / substeps) * (qb - *qa)) : qb;
    const ShapeDistance d = eval.signedDistance(q, obstacle_bound);
    if (d.distance_mm < out.obstacle_mm) {
      out.obstacle_mm = d.distance_mm;
      out.obstacle_contact = d;
    }
    ShapeDistance pair;
    const double self = eval.selfDistance(q, self_bound, &pair);
    if (self < out.self_mm) {
      out.self_mm = self;
      out.self_contact = pair;
    }
    if (out.obstacle_mm <= 0.0 || out.self_mm <= self_contact_mm) break;
  }
  return out;
}

DenseCheck denseCheck(PoseEvaluator& eval, const std::vector<Eigen::VectorXd>& motion, double step_mm,
                      double self_contact_mm) {
  return denseCheck(eval, motion, step_mm, self_contact_mm, DenseCheck{}, 0);
}

DenseCheck denseCheck(PoseEvaluator& eval, const std::vector<Eigen::VectorXd>& motion, double step_mm,
                      double self_contact_mm, const DenseCheck& start, std::size_t length) {
  DenseCheck out;
  length = std::min(length, motion.size());
  if (start.first_bad < length) {  // bad within the shared start already
    out = start;
    out.least_until_mm.resize(out.first_bad);
    out.least_self_until_mm.resize(out.first_bad);
    return out;
  }
  if (length > 0) {
    out.least_until_mm.assign(start.least_until_mm.begin(), start.least_until_mm.begin() + static_cast<long>(length));
    out.least_self_until_mm.assign(start.least_self_until_mm.begin(),
                                   start.least_self_until_mm.begin() + static_cast<long>(length));
    out.min_distance_mm = out.least_until_mm.back();
    out.min_self_distance_mm = out.least_self_until_mm.back();
  }
  out.first_bad = motion.size();
  for (std::size_t k = length; k < motion.size(); ++k) {
    // Bounded by the least distances so far: the least stay exact.
    const StepDistances d =
        stepDistances(eval, k > 0 ? &motion[k - 1] : nullptr, motion[k], step_mm, std::max(out.min_distance_mm, 0.0),
                      std::max(out.min_self_distance_mm, self_contact_mm), self_contact_mm);
    if (d.obstacle_mm <= 0.0 || d.self_mm <= self_contact_mm) {
      out.first_bad = k;
      out.bad_is_self = d.obstacle_mm > 0.0;
      out.contact = out.bad_is_self ? d.self_contact : d.obstacle_contact;
      if (k == 0) out.min_distance_mm = d.obstacle_mm;
      break;
    }
    out.min_distance_mm = std::min(out.min_distance_mm, d.obstacle_mm);
    out.min_self_distance_mm = std::min(out.min_self_distance_mm, d.self_mm);
    out.least_until_mm.push_back(out.min_distance_mm);
    out.least_self_until_mm.push_back(out.min_self_distance_mm);
  }
  return out;
}

std::vector<Eigen::VectorXd> dragToward(PoseEvaluator& eval, int end_effector, const Eigen::VectorXd& q0,
                                        const Eigen::Vector3d& p_N, const DragSteps& steps, const DragSolve& solve,
                                        const StepAllowed& allowed) {
  std::vector<Eigen::VectorXd> kept;
  Eigen::VectorXd q = q0;
  Eigen::Vector3d tip = eval.framePosition(q, end_effector);
  double step = steps.step_mm;
  for (int k = 0; k < steps.max_steps && step >= steps.min_step_mm; ++k) {
    const Eigen::Vector3d remaining = p_N - tip;
    if (remaining.norm() < steps.min_step_mm) break;
    const Eigen::Vector3d target = tip + std::min(step, remaining.norm()) * remaining.normalized();
    bool moved = false;
    for (const bool turn : {false, true}) {
      const std::optional<Eigen::VectorXd> q_new = solve(q, target, turn);
      if (!q_new) continue;
      const Eigen::Vector3d tip_new = eval.framePosition(*q_new, end_effector);
      if ((p_N - tip_new).norm() < remaining.norm() - 0.1 && allowed(q, *q_new)) {
        kept.push_back(*q_new);
        q = *q_new;
        tip = tip_new;
        moved = true;
        break;
      }
    }
    step = moved ? std::min(step * 1.5, steps.max_step_mm) : step * 0.5;
  }
  return kept;
}

}  // namespace narrowgap
