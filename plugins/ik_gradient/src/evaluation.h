// What the gradient solver needs at one configuration of one problem: the
// hard rows (the frame targets; balance too, in BalanceMode::kHard) and
// their Jacobian, the secondary objective (comfort, Eq. 3 for obstacles and
// self-collision, balance as a penalty in BalanceMode::kPenalty) with its
// gradient and Gauss-Newton rows, and whether each hard row is met.
//
// Balance is first a stiff penalty; where that leaves the centre of mass
// short of the margin, the solver goes on from there with balance as a hard
// row (GradientIk::solve). As a penalty in the null space of the targets it
// lost to the repulsion and the comfort term on some trace steps (25 mm
// inside the margin on one step, 1 mm outside the support polygon on the
// next: compression_fitting); as a hard row from the start the pose turns
// of the vertical slots stalled. The hard row is an inequality: while the
// centre of mass is deep enough it is a row of zeros asking for nothing;
// within kBalanceActiveMm of the margin it holds the depth; past it, it asks
// for the excess back.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "center_of_mass.h"
#include "narrowgap/collision_world.h"
#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/balance.h"
#include "narrowgap/manikin/kinematics.h"
#include "options.h"

namespace narrowgap::ik_gradient {

struct Evaluation {
  explicit Evaluation(const ManikinModel& model) : kin(model) {}

  KinematicsData kin;
  Eigen::VectorXd e;  // hard rows: desired change (frame_task.h; balance: minus the excess)
  Eigen::MatrixXd J;  // m x n: their Jacobian over the free joints
  Eigen::VectorXd g;  // n: gradient of the secondary objective f
  Eigen::MatrixXd A;  // Gauss-Newton rows of the balance penalty and the distance residuals (first k used)
  Eigen::VectorXd r;  // those residuals
  int k = 0;
  double f = 0.0;                  // secondary objective
  double phi = 0.0;                // |e|^2
  double e_l1 = 0.0;               // sum of |e_i|, for the merit function f + rho |e|_1
  bool all_met = false;            // every target (and balance, as a hard row)
  double balance_excess_mm = 0.0;  // how far the centre of mass is short of the margin (0: deep enough)
  bool finite = true;
  std::vector<double> position_error_mm, orientation_error_rad;  // per target
  std::vector<char> met;                                         // per target
};

// The problem-dependent part of a solve: sizes, metric, limits, and the
// evaluation itself. Buffers are kept between problems of the same shape.
// A configuration the penalty leaves more than this short of the balance
// margin is solved again with the hard row, which brings it back to within
// this of the margin (the host asks for its margin plus a cushion of as
// much: backends.cpp), mm. Not less: a hard row holding the centre of mass
// at the very margin it was asked for changed which configurations the
// trace and the drag went through, and so where a drag stopped (one seed of
// panel_vertical_slot_35 no plan).
constexpr double kBalanceSlackMm = 5.0;

class ProblemEvaluator {
 public:
  explicit ProblemEvaluator(const ManikinModel& model);

  enum class BalanceMode { kPenalty, kHard };

  // Sizes everything for `problem` (already checked) moving the joints
  // `free_joints` (distinct), and the evaluations. Both spans outlive the solve.
  void configure(const IkProblem& problem, std::span<const int> free_joints, const Options& options,
                 BalanceMode balance_mode, std::span<Evaluation> evals);
  // Fills `ev` at configuration q; moves problem.world's body to q when the
  // problem avoids obstacles or self-collision.
  void evaluate(const Eigen::VectorXd& q, Evaluation& ev);

  int freeJoints() const { return static_cast<int>(free_.size()); }
  int rows() const { return m_; }
  int secondaryCapacity() const { return k_capacity_; }
  bool usesWorld() const { return avoid_obstacles_ || avoid_self_; }
  // Per free joint: 1 / W_ii, limits, trust region (rad or mm).
  const Eigen::VectorXd& metricInverse() const { return metric_inv_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& maxStep() const { return max_step_; }

 private:
  void evaluateTargets(Evaluation& ev);
  void evaluateComfort(const Eigen::VectorXd& q, Evaluation& ev) const;
  void evaluateBalance(Evaluation& ev);
  void evaluateDistances(Evaluation& ev);
  // One Gauss-Newton row: dr_dd * normal^T (J_point - J_point_b if two-sided).
  void addDistanceRow(Evaluation& ev, double r, double dr_dd, const Eigen::Vector3d& normal_W, bool two_sided);

  const ManikinModel& model_;
  const IkProblem* problem_ = nullptr;
  Options options_;
  std::span<const int> free_;
  int m_ = 0, k_capacity_ = 0;
  int balance_row_ = -1;  // balance's hard row, or -1 (no balance, or a penalty)
  double orientation_scale_mm_ = 57.29577951308232;
  bool balance_ = false, avoid_obstacles_ = false, avoid_self_ = false;
  std::vector<int> row_offset_;  // first row of each target
  Eigen::VectorXd comfort_w2_, neutral_, metric_inv_, lower_, upper_, max_step_;
  Eigen::MatrixXd J_frame_, J_point_, J_point_b_, J_com_;
  SupportScratch support_scratch_;
  Eigen::RowVectorXd hull_rate_;
  CenterOfMass com_;
  DistanceQuery query_;
  std::vector<ShapeDistance> body_distances_, self_distances_;
};

}  // namespace narrowgap::ik_gradient
