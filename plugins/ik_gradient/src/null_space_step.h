// One damped least-squares step on the hard targets with the secondary
// objective's Gauss-Newton step projected into their (H-weighted) null space,
// and the joint limits enforced by shrinking the active set. The formulas
// are in gradient_ik.h. All buffers are sized by resize() and reused.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace narrowgap::ik_gradient {

struct StepProblem {
  const Eigen::MatrixXd* J = nullptr;  // m x n hard-target rows
  const Eigen::VectorXd* e = nullptr;  // m, desired change of those rows
  const Eigen::VectorXd* g = nullptr;  // n, gradient of the secondary objective
  const Eigen::MatrixXd* A = nullptr;  // the first `k` rows: secondary residual rows (Gauss-Newton)
  int k = 0;
  const Eigen::VectorXd* metric_inv = nullptr;  // n, 1 / diagonal of W
  const Eigen::VectorXd* room_lower = nullptr;  // n, lower limit minus q (<= 0)
  const Eigen::VectorXd* room_upper = nullptr;  // n, upper limit minus q (>= 0)
  const Eigen::VectorXd* max_step = nullptr;    // n, largest |dq_i| allowed
  double damping = 1e-6;                        // mu, relative to diag(J H^-1 J^T)
  double gain = 1.0;                            // k, fraction of the secondary step
};

class NullSpaceStep {
 public:
  // n free joints, m target rows, at most k_capacity secondary rows.
  void resize(int n, int m, int k_capacity);

  // Computes dq(); false on a numerical failure (non-finite values).
  bool compute(const StepProblem& p);

  const Eigen::VectorXd& dq() const { return dq_; }

  // Second-order correction: the target step for the rows' error e_trial at
  // the trial point, reusing this step's factorisation (same Jacobian,
  // active set and damping). Written to `dq_correction` (n).
  void correction(const Eigen::VectorXd& e_trial, Eigen::VectorXd& dq_correction);
  // g^T N_H H^-1 g: twice the decrease of f the full secondary step predicts.
  double decrement() const { return decrement_; }
  // Lagrange multiplier estimates of the target rows (objective per row
  // unit): how much f would drop per unit the rows were allowed to miss.
  const Eigen::VectorXd& multipliers() const { return nu_s_; }
  // Joints stopped at a limit in the last compute().
  int saturated() const { return saturated_; }

 private:
  void solveOnce(const StepProblem& p);

  int n_ = 0, m_ = 0;
  Eigen::VectorXd winv_, dq_, dq_fixed_, e_eff_, y_, nu_p_, nu_s_, v_s_;
  Eigen::MatrixXd B_, AW_, S_, X_, M_;
  Eigen::LLT<Eigen::MatrixXd> llt_m_;
  double decrement_ = 0.0;
  int saturated_ = 0;
};

}  // namespace narrowgap::ik_gradient
