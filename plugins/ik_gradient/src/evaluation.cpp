#include "evaluation.h"

#include <algorithm>
#include <cmath>

#include "frame_task.h"
#include "repulsive_residual.h"

namespace narrowgap::ik_gradient {
namespace {

// Prismatic joints weigh like revolute ones per this length in the metric floor.
constexpr double kPrismaticLengthScaleMm = 100.0;
constexpr double kDegreesPerRadian = 57.29577951308232;
// The balance row is active from this far inside the margin on, mm.
constexpr double kBalanceActiveMm = 2.0;

}  // namespace

ProblemEvaluator::ProblemEvaluator(const ManikinModel& model) : model_(model), com_(model) {}

void ProblemEvaluator::configure(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
                                 BalanceMode balance_mode, std::span<Evaluation> evals) {
  problem_ = &problem;
  options_ = options;
  free_ = free_joints;
  const int n = freeJoints();
  const std::size_t targets = problem.targets.size();

  row_offset_.resize(targets);
  m_ = 0;
  for (std::size_t t = 0; t < targets; ++t) {
    row_offset_[t] = m_;
    m_ += frameTaskRows(problem.targets[t]);
  }
  balance_ = problem.balance && options.balance_weight > 0.0;
  balance_row_ = balance_ && balance_mode == BalanceMode::kHard ? m_++ : -1;
  // Orientation rows weigh against mm rows as their tolerances do.
  orientation_scale_mm_ = problem.orientation_tolerance_rad > 0.0
                              ? std::clamp(problem.position_tolerance_mm / problem.orientation_tolerance_rad, 1.0, 1e4)
                              : kDegreesPerRadian;

  const bool repulsion = problem.world && problem.repulsive.eta > 0.0 && problem.repulsive.d_star_mm > 0.0;
  avoid_obstacles_ = repulsion && !problem.avoid_shapes.empty();
  avoid_self_ = repulsion && problem.self_collision_avoidance;
  k_capacity_ = (avoid_obstacles_ ? static_cast<int>(problem.avoid_shapes.size()) : 0) +
                (avoid_self_ ? static_cast<int>(model_.body.self_pairs.size()) : 0) +
                (balance_ && balance_row_ < 0 ? 1 : 0);
  query_.shapes = problem.avoid_shapes;
  query_.all = false;
  query_.max_distance_mm = problem.repulsive.d_star_mm;
  body_distances_.reserve(problem.avoid_shapes.size());
  self_distances_.reserve(model_.body.self_pairs.size());

  for (Evaluation& ev : evals) {
    ev.e.resize(m_);
    ev.J.resize(m_, n);
    ev.g.resize(n);
    ev.A.resize(k_capacity_, n);
    ev.r.resize(k_capacity_);
    ev.position_error_mm.resize(targets);
    ev.orientation_error_rad.resize(targets);
    ev.met.resize(targets);
  }
  for (Eigen::VectorXd* v : {&comfort_w2_, &neutral_, &metric_inv_, &lower_, &upper_, &max_step_}) v->resize(n);
  J_frame_.resize(6, model_.dof());
  J_point_.resize(3, model_.dof());
  J_point_b_.resize(3, model_.dof());
  J_com_.resize(3, n);

  // Metric W: comfort weights squared, plus a floor so that joints without a
  // comfort weight still have a finite cost per step.
  double mean_w2 = 0.0;
  int weighted = 0;
  for (int i = 0; i < n; ++i) {
    const Link& link = model_.links[free_[i]];
    const bool prismatic = link.type == JointType::kPrismatic;
    comfort_w2_[i] = link.comfort_weight * link.comfort_weight;
    neutral_[i] = link.neutral;
    lower_[i] = link.lower;
    upper_[i] = link.upper;
    max_step_[i] = prismatic ? options.max_step_mm : options.max_step_rad;
    if (!prismatic && comfort_w2_[i] > 0.0) {
      mean_w2 += comfort_w2_[i];
      ++weighted;
    }
  }
  const double floor_revolute = options.regularization * (weighted > 0 ? mean_w2 / weighted : 1.0);
  const double floor_prismatic = floor_revolute / (kPrismaticLengthScaleMm * kPrismaticLengthScaleMm);
  for (int i = 0; i < n; ++i) {
    const bool prismatic = model_.links[free_[i]].type == JointType::kPrismatic;
    metric_inv_[i] = 1.0 / (comfort_w2_[i] + (prismatic ? floor_prismatic : floor_revolute));
  }
}

void ProblemEvaluator::evaluate(const Eigen::VectorXd& q, Evaluation& ev) {
  forwardKinematics(model_, ev.kin, q);
  updateFrames(model_, ev.kin);
  evaluateTargets(ev);
  evaluateComfort(q, ev);
  ev.k = 0;
  ev.balance_excess_mm = 0.0;
  if (balance_) evaluateBalance(ev);
  ev.phi = ev.e.squaredNorm();
  ev.e_l1 = ev.e.lpNorm<1>();
  if (usesWorld()) evaluateDistances(ev);
  if (ev.k > 0) {
    ev.g.noalias() += ev.A.topRows(ev.k).transpose() * ev.r.head(ev.k);
    ev.f += 0.5 * ev.r.head(ev.k).squaredNorm();
  }
  ev.finite = std::isfinite(ev.phi) && std::isfinite(ev.f) && ev.g.allFinite() && ev.J.allFinite() &&
              ev.A.topRows(ev.k).allFinite();
}

void ProblemEvaluator::evaluateTargets(Evaluation& ev) {
  ev.all_met = true;
  for (std::size_t t = 0; t < problem_->targets.size(); ++t) {
    const FrameTarget& target = problem_->targets[t];
    const int rows = frameTaskRows(target);
    const FrameTaskError err =
        frameTaskResidual(target, ev.kin.X_WF[target.frame], orientation_scale_mm_, ev.e.segment(row_offset_[t], rows));
    frameJacobian(model_, ev.kin, target.frame, J_frame_);
    frameTaskJacobian(target, J_frame_, free_, orientation_scale_mm_, err.position_rate,
                      ev.J.middleRows(row_offset_[t], rows));
    const bool met = err.position_mm <= problem_->position_tolerance_mm &&
                     (target.orientation == FrameTarget::Orientation::kNone ||
                      err.orientation_rad <= problem_->orientation_tolerance_rad);
    ev.position_error_mm[t] = err.position_mm;
    ev.orientation_error_rad[t] = err.orientation_rad;
    ev.met[t] = met;
    ev.all_met = ev.all_met && met;
  }
}

void ProblemEvaluator::evaluateComfort(const Eigen::VectorXd& q, Evaluation& ev) const {
  ev.f = 0.0;
  for (int i = 0; i < freeJoints(); ++i) {
    const double dev = q[free_[i]] - neutral_[i];
    ev.g[i] = comfort_w2_[i] * dev;
    ev.f += 0.5 * comfort_w2_[i] * dev * dev;
  }
}

void ProblemEvaluator::evaluateBalance(Evaluation& ev) {
  const Eigen::Vector3d com_W = com_.update(model_, ev.kin);
  // The excess to remove and the rate at which moving the centre of mass
  // (horizontally) grows it, and for a support polygon its rate through the
  // soles' own motion.
  const bool polygon = !problem_->support.empty();
  double excess = 0.0;
  Eigen::Vector2d rate = Eigen::Vector2d::Zero();
  if (polygon) {
    Eigen::Vector2d depth_rate;
    excess = problem_->balance_margin_mm - soleSupportDepth(model_, ev.kin, problem_->support, com_W.head<2>(),
                                                            &depth_rate, &hull_rate_, support_scratch_);
    rate = -depth_rate;
  } else {
    const Eigen::Vector2d offset = com_W.head<2>() - problem_->support_center_W;
    const double dist = offset.norm();
    excess = dist - problem_->support_radius_mm;
    if (dist > 0.0) rate = offset / dist;
  }
  ev.balance_excess_mm = std::max(0.0, excess);
  if (balance_row_ < 0) {  // the penalty: 0.5 (w excess)^2 past the margin
    if (!(excess > 0.0) || ev.k >= k_capacity_) return;
    com_.jacobian(model_, ev.kin, free_, J_com_);
    ev.A.row(ev.k).noalias() = (options_.balance_weight * rate.transpose()) * J_com_.topRows<2>();
    if (polygon) ev.A.row(ev.k).noalias() -= options_.balance_weight * hull_rate_(free_);
    ev.r[ev.k] = options_.balance_weight * excess;
    ++ev.k;
    return;
  }
  // The hard row repairs to within kBalanceSlackMm of the margin.
  excess -= kBalanceSlackMm;
  auto row = ev.J.row(balance_row_);
  ev.all_met = ev.all_met && excess <= problem_->position_tolerance_mm;
  if (!(excess > -kBalanceActiveMm)) {  // deep enough: the row asks for nothing
    ev.e[balance_row_] = 0.0;
    row.setZero();
    return;
  }
  // Near the margin the row holds the depth (asks for no change), so that
  // the secondary step cannot push the centre of mass out; past it, it asks
  // for the excess back.
  com_.jacobian(model_, ev.kin, free_, J_com_);
  row.noalias() = rate.transpose() * J_com_.topRows<2>();
  if (polygon) row -= hull_rate_(free_);
  ev.e[balance_row_] = -std::max(0.0, excess);
}

void ProblemEvaluator::evaluateDistances(Evaluation& ev) {
  const IkProblem& p = *problem_;
  const int shapes = static_cast<int>(model_.body.shapes.size());
  const auto valid = [&](int s) { return s >= 0 && s < shapes; };
  updateShapes(model_, ev.kin);
  p.world->setBodyPoses(ev.kin.X_WS);
  if (avoid_obstacles_) {
    p.world->bodyDistances(query_, body_distances_);
    for (const ShapeDistance& sd : body_distances_) {
      const auto rr =
          repulsiveResidual(sd.distance_mm, p.repulsive.eta, p.repulsive.d_star_mm, options_.min_distance_mm);
      if (rr.dr_dd == 0.0 || !valid(sd.shape)) continue;
      pointJacobian(model_, ev.kin, model_.body.shapes[sd.shape].link, sd.p_W_shape, J_point_);
      addDistanceRow(ev, rr.r, rr.dr_dd, sd.normal_W, false);
    }
  }
  if (avoid_self_) {
    p.world->selfDistances(p.repulsive.d_star_mm, self_distances_);
    for (const ShapeDistance& sd : self_distances_) {
      const auto rr =
          repulsiveResidual(sd.distance_mm, p.repulsive.eta, p.repulsive.d_star_mm, options_.min_distance_mm);
      if (rr.dr_dd == 0.0 || !valid(sd.shape) || !valid(sd.obstacle)) continue;
      pointJacobian(model_, ev.kin, model_.body.shapes[sd.shape].link, sd.p_W_shape, J_point_);
      pointJacobian(model_, ev.kin, model_.body.shapes[sd.obstacle].link, sd.p_W_obstacle, J_point_b_);
      addDistanceRow(ev, rr.r, rr.dr_dd, sd.normal_W, true);
    }
  }
}

void ProblemEvaluator::addDistanceRow(Evaluation& ev, double r, double dr_dd, const Eigen::Vector3d& normal_W,
                                      bool two_sided) {
  if (ev.k >= k_capacity_) return;
  for (int i = 0; i < freeJoints(); ++i) {
    double rate = normal_W.dot(J_point_.col(free_[i]));
    if (two_sided) rate -= normal_W.dot(J_point_b_.col(free_[i]));
    ev.A(ev.k, i) = dr_dd * rate;
  }
  ev.r[ev.k] = r;
  ++ev.k;
}

}  // namespace narrowgap::ik_gradient
