// The `gradient` IK backend: Eq. 2 of the paper solved by damped least
// squares with the secondary objectives in the null space of the hard targets.
//
// Each iteration linearises the stacked hard targets (J dq = e, frame_task.h)
// over the free joints and takes the step
//
//   dq = H^-1 J^T (J H^-1 J^T + mu D)^-1 e  -  k N_H H^-1 g,
//   N_H = I - H^-1 J^T (J H^-1 J^T + mu D)^-1 J,
//
// where f is the secondary objective (comfort: sum of (w_i (q_i - neutral_i))^2 / 2;
// balance: COM outside the support circle; Eq. 3 for every avoided body shape
// and self-collision pair within d*), g its gradient, H = W + A^T A its
// Gauss-Newton Hessian (W diagonal from the comfort weights, A the rows of the
// balance and obstacle residuals, inverted with the Woodbury identity since A
// has few rows), D = diag(J H^-1 J^T) and mu the Levenberg-Marquardt damping,
// adapted by accepting or rejecting each step. With only the comfort term
// (and k = 1) the step is the exact constrained Newton step. Joint limits:
// a joint the step would push past a limit is stopped there and removed from
// the active set, and the step is recomputed. Joints not listed in
// IkProblem::free_joints are never written.
//
// Globalisation (damped_solve.h): until the targets are first met a step must
// reduce their error; from then on the exact-penalty merit f + rho |e|_1,
// with a second-order correction when a secondary step only broke the
// targets by its curvature. Stopping: every target met and the secondary
// step would lower f by less than null_space_tolerance (converged); the
// iteration limit; or no progress (stalled). `iterations` counts the
// configurations evaluated after the warm start.
//
// The workspace is sized on the first solve of a problem shape and reused, so
// a warm-started solve along a trace allocates nothing inside its loop.
#pragma once

#include <memory>

#include "narrowgap/ik_solver.h"
#include "options.h"

namespace narrowgap::ik_gradient {

class GradientIk final : public IkSolver {
 public:
  GradientIk(const IkSetup& setup, const PluginOptions& options);
  GradientIk(std::shared_ptr<const ManikinModel> model, const Options& options);
  ~GradientIk() override;

  IkCapabilities capabilities() const override;
  std::unique_ptr<IkSolver> clone() const override;
  IkResult solve(const IkProblem& problem, Eigen::VectorXd& q) override;

  const Options& options() const { return options_; }

 private:
  struct Workspace;

  std::shared_ptr<const ManikinModel> model_;
  Options options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace narrowgap::ik_gradient
