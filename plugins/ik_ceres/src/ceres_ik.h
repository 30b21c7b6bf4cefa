// The `ceres` IK backend: Eq. 2 of the paper as a bounded nonlinear least
// squares problem over IkProblem::free_joints, solved by Ceres' Levenberg-
// Marquardt with the joint limits as parameter bounds (residuals in ik_cost.h).
//
// Targets are heavily weighted residuals rather than constraints, so the
// comfort, balance and repulsion terms could bias them. Solving is therefore
// lexicographic in two stages: the full objective first; if a target is still
// missed by more than its tolerance, a second stage from that result with the
// soft terms scaled by Options::final_stage_scale, which keeps the
// posture chosen by the first stage but lets the targets win.
//
// Ceres clips a Levenberg-Marquardt step at the bounds, which stalls when a
// joint at a bound is pushed outward; the final stage is then repeated with
// such joints pinned (an active-set step).
//
// The first stage takes long (Gauss-Newton) steps from a warm start, damped
// ones from a far start, where long steps end among the bounds.
//
// Each stage stops as soon as the targets are met and the soft terms have
// (nearly) stopped improving (Options::soft_relative_tolerance), the
// second as soon as the targets are met: with heavy target weights, moving
// far along the targets' curved solution set takes many short steps, and
// along a trace the next solve continues from there anyway.
//
// Reuse: the ceres::Problem (one parameter block, one cost function) is kept
// while consecutive problems have the same layout (free joints, target frames
// and kinds, balance, avoided shapes, self-collision), as along a trace; only
// the warm start and the targets' values change then.
//
// Threading: as IkSolver; clone() gives a fresh workspace sharing the model.
#pragma once

#include <ceres/context.h>
#include <ceres/iteration_callback.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <memory>

#include "ik_cost.h"
#include "narrowgap/ik_solver.h"
#include "options.h"
#include "target_errors.h"

namespace narrowgap::ik_ceres {

class CeresIk final : public IkSolver {
 public:
  // Throws OptionsError for bad options, std::invalid_argument without a model.
  CeresIk(const IkSetup& setup, const PluginOptions& options);
  CeresIk(std::shared_ptr<const ManikinModel> model, const Options& options);

  IkCapabilities capabilities() const override;
  std::unique_ptr<IkSolver> clone() const override;
  IkResult solve(const IkProblem& problem, Eigen::VectorXd& q) override;

  const Options& options() const { return options_; }

 private:
  // Ends a stage early, after an accepted step, once the targets are met.
  class StageStop final : public ceres::IterationCallback {
   public:
    explicit StageStop(CeresIk& owner) : owner_(owner) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override;
    const IkProblem* problem = nullptr;
    double relative_tolerance = 0.0;  // of the cost decrease of the last step

   private:
    CeresIk& owner_;
  };

  // The bookkeeping of one solve's stages.
  struct Run {
    int budget = 0;  // iterations left
    int iterations = 0;
    int stages = 0;
    bool failed = false;
    ceres::TerminationType last = ceres::CONVERGENCE;
    double objective = 0.0;
    std::string message;
  };

  void rebuild(IkLayout layout);
  // Runs one stage of at most `cap` iterations and measures the targets;
  // false on a numerical failure.
  bool runStageAndMeasure(const IkProblem& problem, const IkWeights& weights, int cap, double radius,
                          double relative_tolerance, Run& run);
  // The final stage, then up to twice more with blocking bounds pinned, in at
  // most `cap` iterations together.
  void runFinalStages(const IkProblem& problem, const IkWeights& weights, int cap, Run& run);
  // The stages of one solve from the warm start at x_, within the budget.
  void runStages(const IkProblem& problem, Run& run);
  // The solve's answer from its stages: q (kept at the warm start after a
  // numerical failure), the status and the errors at the answer.
  IkResult makeResult(const IkProblem& problem, const Run& run, Eigen::VectorXd& q);
  // Measures the targets at x_ into errors_; true when all are met.
  bool measure(const IkProblem& problem);
  // Holds the joints at a bound that the cost pushes outward (a SubsetManifold);
  // false when there is none. unpin() releases them.
  bool pinBlockingBounds();
  void unpin();
  // One Levenberg-Marquardt run from x_ with `weights`, at most `iterations`,
  // from trust region `radius`.
  ceres::Solver::Summary runStage(const IkProblem& problem, const IkWeights& weights, int iterations, double radius);

  std::shared_ptr<const ManikinModel> model_;
  Options options_;
  ceres::Solver::Options solver_options_;
  std::unique_ptr<ceres::Context> context_;
  std::unique_ptr<IkCost> cost_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double> x_;   // free joint values, the Ceres parameter block
  Eigen::VectorXd q_warm_;  // the warm start: every non-free joint comes from here
  KinematicsData data_;     // for measuring the result
  TargetErrors errors_;     // of the last measure()
  StageStop stop_{*this};
  std::unique_ptr<ceres::SubsetManifold> pinned_manifold_;
  std::vector<double> residuals_, jacobian_;  // scratch of pinBlockingBounds()
};

}  // namespace narrowgap::ik_ceres
