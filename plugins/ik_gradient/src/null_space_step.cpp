#include "null_space_step.h"

#include <algorithm>
#include <cmath>

namespace narrowgap::ik_gradient {
namespace {

// Passes of "stop at the limit, drop the joint, solve again" per step; what
// is left after them is clamped.
constexpr int kMaxLimitPasses = 4;

}  // namespace

void NullSpaceStep::resize(int n, int m, int k_capacity) {
  n_ = n;
  m_ = m;
  for (Eigen::VectorXd* v : {&winv_, &dq_, &dq_fixed_, &v_s_}) v->resize(n);
  for (Eigen::VectorXd* v : {&e_eff_, &y_, &nu_p_, &nu_s_}) v->resize(m);
  B_.resize(n, m + 1);
  AW_.resize(k_capacity, n);
  S_.resize(k_capacity, k_capacity);
  X_.resize(k_capacity, m + 1);
  M_.resize(m, m);
}

void NullSpaceStep::solveOnce(const StepProblem& p) {
  const Eigen::MatrixXd& J = *p.J;
  const int k = p.k;
  // B = H^-1 [J^T g], H = W + A^T A, by Woodbury:
  // H^-1 = W^-1 - W^-1 A^T (I + A W^-1 A^T)^-1 A W^-1.
  B_.leftCols(m_).noalias() = winv_.asDiagonal() * J.transpose();
  B_.col(m_) = winv_.cwiseProduct(*p.g);
  if (k > 0) {
    const auto A = p.A->topRows(k);
    auto AW = AW_.topRows(k);
    auto S = S_.topLeftCorner(k, k);
    auto X = X_.topRows(k);
    AW.noalias() = A * winv_.asDiagonal();
    S.setIdentity();
    S.noalias() += AW * A.transpose();
    X.noalias() = A * B_;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt_s(S);
    llt_s.solveInPlace(X);
    B_.noalias() -= AW.transpose() * X;
  }
  const auto HinvJt = B_.leftCols(m_);
  const auto Hinvg = B_.col(m_);
  v_s_ = Hinvg;  // becomes N_H H^-1 g, the secondary step direction
  nu_s_.setZero();
  if (m_ > 0) {
    // The secondary step uses the undamped projector, so that it stays in
    // the null space however strongly the target step is damped.
    M_.noalias() = J * HinvJt;
    const double scale = M_.diagonal().maxCoeff();
    if (scale > 1e-200) {
      M_.diagonal().array() += 1e-10 * scale;  // rows that no active joint moves
    } else {
      M_.setIdentity();  // no active joint moves any target: H^-1 J^T is zero
    }
    llt_m_.compute(M_);
    y_.noalias() = J * Hinvg;
    nu_s_ = y_;
    llt_m_.solveInPlace(nu_s_);
    v_s_.noalias() -= HinvJt * nu_s_;
    M_.diagonal() *= 1.0 + p.damping;
    llt_m_.compute(M_);
    nu_p_ = e_eff_;
    llt_m_.solveInPlace(nu_p_);
  }
  decrement_ = p.g->dot(v_s_);
  dq_ = dq_fixed_;
  if (m_ > 0) dq_.noalias() += HinvJt * nu_p_;
  dq_ -= p.gain * v_s_;
}

void NullSpaceStep::correction(const Eigen::VectorXd& e_trial, Eigen::VectorXd& dq_correction) {
  dq_correction.setZero();
  if (m_ == 0) return;
  nu_p_ = e_trial;
  llt_m_.solveInPlace(nu_p_);
  dq_correction.noalias() = B_.leftCols(m_) * nu_p_;
}

bool NullSpaceStep::compute(const StepProblem& p) {
  winv_ = *p.metric_inv;
  dq_fixed_.setZero();
  e_eff_ = *p.e;
  saturated_ = 0;
  for (int pass = 0;; ++pass) {
    solveOnce(p);
    if (!dq_.allFinite()) return false;
    if (pass == kMaxLimitPasses) break;
    bool stopped = false;
    for (int i = 0; i < n_; ++i) {
      if (winv_[i] == 0.0) continue;
      const double bound = dq_[i] > (*p.room_upper)[i]   ? (*p.room_upper)[i]
                           : dq_[i] < (*p.room_lower)[i] ? (*p.room_lower)[i]
                                                         : dq_[i];
      if (bound == dq_[i]) continue;
      dq_fixed_[i] = bound;
      winv_[i] = 0.0;
      stopped = true;
      ++saturated_;
    }
    if (!stopped) break;
    e_eff_ = *p.e;
    e_eff_.noalias() -= *p.J * dq_fixed_;
  }
  // Limits hold exactly; the step stays inside the per-joint trust region.
  double ratio = 1.0;
  for (int i = 0; i < n_; ++i) {
    dq_[i] = std::clamp(dq_[i], (*p.room_lower)[i], (*p.room_upper)[i]);
    ratio = std::max(ratio, std::abs(dq_[i]) / (*p.max_step)[i]);
  }
  if (ratio > 1.0) dq_ /= ratio;
  return true;
}

}  // namespace narrowgap::ik_gradient
