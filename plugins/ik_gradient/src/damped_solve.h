// The iteration of the gradient IK (the method is described in
// gradient_ik.h): damped target steps with the secondary objective in their
// null space, accepted on the target error until the targets are first met
// and on the exact-penalty merit f + rho |e|_1 from then on, with a
// second-order correction when a secondary step only broke the targets by
// its curvature. One instance per solver: it owns every buffer.
#pragma once

#include <Eigen/Core>
#include <span>

#include "evaluation.h"
#include "narrowgap/ik_solver.h"
#include "null_space_step.h"
#include "options.h"

namespace narrowgap::ik_gradient {

class DampedSolve {
 public:
  explicit DampedSolve(const ManikinModel& model);

  // Solves `problem` (checked) over `free_joints` (distinct, in range) from
  // the warm start q; writes only q[free_joints].
  IkResult run(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
               ProblemEvaluator::BalanceMode balance_mode, Eigen::VectorXd& q);
  // After run(): how far the returned configuration's centre of mass is
  // short of the balance margin, mm (0 when deep enough or not asked).
  double balanceExcessMm() const { return cur_->balance_excess_mm; }
  // Moves the last problem's world (if it uses one) to the configuration q.
  void placeWorld(const Eigen::VectorXd& q);

 private:
  enum class Next { kContinue, kStop };

  void start(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
             ProblemEvaluator::BalanceMode balance_mode, Eigen::VectorXd& q);
  // One step from the current iterate: compute, try, accept or reject.
  Next iterate(Eigen::VectorXd& q);
  // Evaluates q_trial_ into *trial_ (one iteration).
  void evaluateTrial();
  bool acceptable() const;
  // Makes the trial the current iterate; kStop when the solve is done.
  Next accept(Eigen::VectorXd& q, bool from_correction);
  Next reject();
  // The trial corrected for the targets with the step's factorisation.
  bool tryCorrection(Eigen::VectorXd& q, Next& next);
  void raisePenalty(const Eigen::VectorXd& dq);
  double merit(const Evaluation& ev) const { return ev.f + rho_ * ev.e_l1; }
  void finish(const IkProblem& problem, Eigen::VectorXd& q, IkResult& result);

  Evaluation evals_[2];
  Evaluation* cur_ = &evals_[0];
  Evaluation* trial_ = &evals_[1];
  ProblemEvaluator evaluator_;
  NullSpaceStep step_;
  StepProblem step_problem_;
  Options options_;
  std::span<const int> free_;
  Eigen::VectorXd q_start_, q_trial_, q_met_, e_lin_, a_dq_, dq_correction_;
  Eigen::VectorXd room_lower_, room_upper_;

  // Per solve.
  int max_iterations_ = 0, iterations_ = 0, rejections_ = 0, slow_ = 0;
  double mu_ = 0.0, gain_ = 0.0, rho_ = 0.0, predicted_ = 0.0;
  bool had_met_ = false, world_at_trial_ = false;
  IkStatus status_ = IkStatus::kFailed;
  const char* message_ = nullptr;
};

}  // namespace narrowgap::ik_gradient
