#include "damped_solve.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace narrowgap::ik_gradient {
namespace {

// Consecutive rejected steps after which the solve ends.
constexpr int kMaxRejections = 10;
// Accepted steps in a row that improve by less than kSlowProgress (relative)
// before the solve counts as stalled.
constexpr int kStallWindow = 5;
constexpr double kSlowProgress = 1e-3;
constexpr double kMaxDamping = 1e12;
// An accepted step that leaves more than this fraction of the squared target
// error halves the secondary gain: the secondary step fights the targets.
constexpr double kSlowConvergence = 0.25;
// Once the targets are met, a rejected secondary step is retried (halved) at
// most this many times, and only when it promised more than kRetryFactor
// times null_space_tolerance.
constexpr int kMaxRejectionsWhenMet = 3;
constexpr double kRetryFactor = 100.0;

}  // namespace

DampedSolve::DampedSolve(const ManikinModel& model) : evals_{Evaluation(model), Evaluation(model)}, evaluator_(model) {}

IkResult DampedSolve::run(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
                          ProblemEvaluator::BalanceMode balance_mode, Eigen::VectorXd& q) {
  start(problem, free_joints, options, balance_mode, q);
  if (!cur_->finite) message_ = "objective not finite at the warm start";
  while (cur_->finite && iterate(q) == Next::kContinue) {
  }
  IkResult result;
  finish(problem, q, result);
  return result;
}

void DampedSolve::placeWorld(const Eigen::VectorXd& q) {
  if (!evaluator_.usesWorld()) return;
  evaluator_.evaluate(q, *trial_);
  world_at_trial_ = false;
}

void DampedSolve::start(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
                        ProblemEvaluator::BalanceMode balance_mode, Eigen::VectorXd& q) {
  options_ = options;
  free_ = free_joints;
  evaluator_.configure(problem, free_, options_, balance_mode, evals_);
  const int n = evaluator_.freeJoints();
  step_.resize(n, evaluator_.rows(), evaluator_.secondaryCapacity());
  for (Eigen::VectorXd* v : {&room_lower_, &room_upper_, &dq_correction_}) v->resize(n);
  e_lin_.resize(evaluator_.rows());
  a_dq_.resize(evaluator_.secondaryCapacity());
  step_problem_.metric_inv = &evaluator_.metricInverse();
  step_problem_.room_lower = &room_lower_;
  step_problem_.room_upper = &room_upper_;
  step_problem_.max_step = &evaluator_.maxStep();

  // Free joints start inside their limits; no other entry of q is written.
  q_start_ = q;
  for (int i = 0; i < n; ++i) q[free_[i]] = std::clamp(q[free_[i]], evaluator_.lower()[i], evaluator_.upper()[i]);
  q_trial_ = q;
  cur_ = &evals_[0];
  trial_ = &evals_[1];
  evaluator_.evaluate(q, *cur_);

  max_iterations_ = std::max(0, std::min(problem.max_iterations, options_.max_iterations));
  iterations_ = rejections_ = slow_ = 0;
  mu_ = options_.damping;
  gain_ = options_.null_space_gain;
  rho_ = 0.0;
  had_met_ = world_at_trial_ = false;
  status_ = IkStatus::kFailed;
  message_ = nullptr;
}

DampedSolve::Next DampedSolve::iterate(Eigen::VectorXd& q) {
  const int n = evaluator_.freeJoints();
  if (cur_->all_met) {
    q_met_ = q;
    had_met_ = true;
  }
  room_lower_ = evaluator_.lower();
  room_upper_ = evaluator_.upper();
  for (int i = 0; i < n; ++i) {
    room_lower_[i] -= q[free_[i]];
    room_upper_[i] -= q[free_[i]];
  }
  step_problem_.J = &cur_->J;
  step_problem_.e = &cur_->e;
  step_problem_.g = &cur_->g;
  step_problem_.A = &cur_->A;
  step_problem_.k = cur_->k;
  step_problem_.damping = mu_;
  step_problem_.gain = gain_;
  if (!step_.compute(step_problem_)) {
    message_ = "non-finite step";
    return Next::kStop;
  }
  // Stop once the targets hold and the secondary objective has settled;
  // never end on a secondary step that was not checked.
  predicted_ = 0.5 * step_.decrement();
  const bool settled = gain_ == 0.0 || predicted_ <= options_.null_space_tolerance;
  if (cur_->all_met && (settled || iterations_ + 1 >= max_iterations_)) {
    status_ = IkStatus::kConverged;
    return Next::kStop;
  }
  if (iterations_ >= max_iterations_) {
    status_ = IkStatus::kMaxIterations;
    return Next::kStop;
  }
  const Eigen::VectorXd& dq = step_.dq();
  if (n == 0 || dq.cwiseAbs().maxCoeff() < 1e-15) {
    status_ = cur_->all_met ? IkStatus::kConverged : IkStatus::kStalled;
    if (!cur_->all_met) message_ = "no step left (joint limits or singularity)";
    return Next::kStop;
  }
  raisePenalty(dq);
  for (int i = 0; i < n; ++i) q_trial_[free_[i]] = q[free_[i]] + dq[i];
  evaluateTrial();
  if (acceptable()) return accept(q, false);
  Next next = Next::kContinue;
  if (tryCorrection(q, next)) return next;
  for (int i = 0; i < n; ++i) q_trial_[free_[i]] = q[free_[i]];
  return reject();
}

void DampedSolve::evaluateTrial() {
  evaluator_.evaluate(q_trial_, *trial_);
  world_at_trial_ = true;
  ++iterations_;
}

// Until the targets are first met a step must reduce their error (the
// secondary step rides along). From then on it must lower the exact-penalty
// merit: the secondary objective trades against the targets only as far as
// their multipliers allow, and the iterates cannot cycle between the two.
bool DampedSolve::acceptable() const {
  if (!trial_->finite) return false;
  return had_met_ ? merit(*trial_) < merit(*cur_) : trial_->all_met || trial_->phi < cur_->phi;
}

DampedSolve::Next DampedSolve::accept(Eigen::VectorXd& q, bool from_correction) {
  const double progress = had_met_ ? (merit(*cur_) - merit(*trial_)) / std::max(std::abs(merit(*cur_)), 1e-300)
                                   : 1.0 - trial_->phi / cur_->phi;
  slow_ = !trial_->all_met && progress < kSlowProgress ? slow_ + 1 : 0;
  const double previous_phi = cur_->phi;
  // Met before and after, and the objective barely moved: settled.
  const bool settled = cur_->all_met && trial_->all_met && cur_->f - trial_->f <= options_.null_space_tolerance;
  std::swap(cur_, trial_);
  world_at_trial_ = false;
  for (int i = 0; i < evaluator_.freeJoints(); ++i) q[free_[i]] = q_trial_[free_[i]];
  rejections_ = 0;
  if (!from_correction) mu_ = std::max(0.1 * mu_, options_.damping);
  if (cur_->all_met || from_correction) {
    gain_ = options_.null_space_gain;
  } else if (cur_->phi > kSlowConvergence * previous_phi) {
    gain_ *= 0.5;
  }
  if (settled) {
    status_ = IkStatus::kConverged;
    return Next::kStop;
  }
  if (slow_ >= kStallWindow) {
    status_ = IkStatus::kStalled;
    message_ = "no progress toward the targets";
    return Next::kStop;
  }
  return Next::kContinue;
}

// Maratos effect: the secondary step was fine but its second-order error broke
// the targets. Correct the trial with the same factorisation and try again.
bool DampedSolve::tryCorrection(Eigen::VectorXd& q, Next& next) {
  if (!had_met_ || !trial_->finite || trial_->all_met || iterations_ >= max_iterations_) return false;
  step_.correction(trial_->e, dq_correction_);
  for (int i = 0; i < evaluator_.freeJoints(); ++i) {
    q_trial_[free_[i]] =
        std::clamp(q_trial_[free_[i]] + dq_correction_[i], evaluator_.lower()[i], evaluator_.upper()[i]);
  }
  evaluateTrial();
  if (!(trial_->finite && merit(*trial_) < merit(*cur_))) return false;
  next = accept(q, true);
  return true;
}

DampedSolve::Next DampedSolve::reject() {
  ++rejections_;
  if (cur_->all_met &&
      (rejections_ >= kMaxRejectionsWhenMet || predicted_ <= kRetryFactor * options_.null_space_tolerance)) {
    // The targets hold and the secondary step does not pay: done. A smaller
    // step costs another evaluation for little gain.
    status_ = IkStatus::kConverged;
    return Next::kStop;
  }
  if (rejections_ >= kMaxRejections) {
    status_ = IkStatus::kStalled;
    message_ = "no step lowers the merit";
    return Next::kStop;
  }
  if (!cur_->all_met) mu_ = std::min(10.0 * mu_, kMaxDamping);
  gain_ *= 0.5;
  return Next::kContinue;
}

// The smallest penalty that makes the step a descent direction of the merit
// (with margin), and at least twice the multipliers:
// rho >= 2 (g^T dq + dq^T H dq / 2) / (predicted drop of |e|_1).
void DampedSolve::raisePenalty(const Eigen::VectorXd& dq) {
  const Eigen::VectorXd& multipliers = step_.multipliers();
  if (multipliers.size() > 0) rho_ = std::max(rho_, 2.0 * multipliers.cwiseAbs().maxCoeff());
  const Evaluation& ev = *cur_;
  if (ev.e.size() == 0) return;
  e_lin_ = ev.e;
  e_lin_.noalias() -= ev.J * dq;
  const double e_drop = ev.e_l1 - e_lin_.lpNorm<1>();
  if (!(e_drop > 0.0)) return;
  double curvature = dq.cwiseAbs2().cwiseQuotient(evaluator_.metricInverse()).sum();
  if (ev.k > 0) {
    a_dq_.head(ev.k).noalias() = ev.A.topRows(ev.k) * dq;
    curvature += a_dq_.head(ev.k).squaredNorm();
  }
  const double f_model = ev.g.dot(dq) + 0.5 * curvature;
  if (f_model > 0.0) rho_ = std::max(rho_, 2.0 * f_model / e_drop);
}

void DampedSolve::finish(const IkProblem& problem, Eigen::VectorXd& q, IkResult& result) {
  result.iterations = iterations_;
  result.targets_met.assign(problem.targets.size(), false);
  if (status_ == IkStatus::kFailed) {
    q = q_start_;
    if (evaluator_.usesWorld()) evaluator_.evaluate(q, *trial_);  // the world back at the warm start
    result.message = message_ ? message_ : "numerical failure";
    return;
  }
  // A configuration met earlier beats one that is not (the secondary steps
  // may have traded the targets away by the iteration limit).
  if (status_ != IkStatus::kConverged && had_met_ && !cur_->all_met) {
    q = q_met_;
    evaluator_.evaluate(q, *trial_);
    std::swap(cur_, trial_);
    world_at_trial_ = false;
    status_ = IkStatus::kConverged;
    message_ = nullptr;
  }
  // Leave the world at the returned configuration.
  if (world_at_trial_ && evaluator_.usesWorld()) problem.world->setBodyPoses(cur_->kin.X_WS);
  result.status = status_;
  result.objective = cur_->f;
  for (std::size_t t = 0; t < problem.targets.size(); ++t) {
    result.targets_met[t] = cur_->met[t] != 0;
    result.position_error_mm = std::max(result.position_error_mm, cur_->position_error_mm[t]);
    if (problem.targets[t].orientation != FrameTarget::Orientation::kNone) {
      result.orientation_error_rad = std::max(result.orientation_error_rad, cur_->orientation_error_rad[t]);
    }
  }
  if (message_) result.message = message_;
}

}  // namespace narrowgap::ik_gradient
