#include "gradient_ik.h"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "damped_solve.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap::ik_gradient {
namespace {

bool isRotation(const Eigen::Matrix3d& R) {
  return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         R.determinant() > 0.0;
}

// Why the solver cannot start on `problem`, or nullptr. Fills `free` with
// the free joints, each once, in the order first given.
const char* checkProblem(const ManikinModel& model, const IkProblem& problem, const Eigen::VectorXd& q,
                         std::vector<char>& joint_mark, std::vector<int>& free) {
  if (q.size() != model.dof()) return "q does not have one entry per joint";
  if (!q.allFinite()) return "q is not finite";
  for (const FrameTarget& t : problem.targets) {
    if (t.frame < 0 || t.frame >= static_cast<int>(model.frames.size())) return "target frame out of range";
    if (!t.p_W.allFinite()) return "target position is not finite";
    if (t.orientation != FrameTarget::Orientation::kNone && !isRotation(t.R_W)) {
      return "target orientation is not a rotation";
    }
    if (t.position == FrameTarget::Position::kSlide && !(t.slide_radius_mm >= 0.0)) {
      return "slide radius negative or not a number";
    }
  }
  for (const SupportSole& sole : problem.support) {
    if (sole.frame < 0 || sole.frame >= static_cast<int>(model.frames.size())) return "support sole frame out of range";
    for (const Eigen::Vector2d& c : sole.outline_F) {
      if (!c.allFinite()) return "support sole outline is not finite";
    }
  }
  if (!std::isfinite(problem.balance_margin_mm)) return "balance margin is not finite";
  std::fill(joint_mark.begin(), joint_mark.end(), 0);
  free.clear();
  for (int j : problem.free_joints) {
    if (j < 0 || j >= model.dof()) return "free joint out of range";
    if (!joint_mark[j]++) free.push_back(j);
  }
  for (int s : problem.avoid_shapes) {
    if (s < 0 || s >= static_cast<int>(model.body.shapes.size())) return "avoided body shape out of range";
  }
  if (!(problem.position_tolerance_mm >= 0.0) || !(problem.orientation_tolerance_rad >= 0.0)) {
    return "tolerance negative or not a number";
  }
  return nullptr;
}

}  // namespace

struct GradientIk::Workspace {
  explicit Workspace(const ManikinModel& model)
      : solve(model), joint_mark(model.links.size(), 0), q_hard(static_cast<Eigen::Index>(model.dof())) {
    free.reserve(model.links.size());
  }

  DampedSolve solve;
  std::vector<char> joint_mark;
  Eigen::VectorXd q_hard;  // the second solve's iterate (balance as a hard row)
  std::vector<int> free;   // IkProblem::free_joints without repeats
};

GradientIk::GradientIk(const IkSetup& setup, const PluginOptions& options)
    : GradientIk(setup.model, parseOptions(options)) {}

GradientIk::GradientIk(std::shared_ptr<const ManikinModel> model, const Options& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw std::invalid_argument("gradient IK: no manikin model");
  options_.validate();
  ws_ = std::make_unique<Workspace>(*model_);
}

GradientIk::~GradientIk() = default;

IkCapabilities GradientIk::capabilities() const {
  IkCapabilities caps;
  caps.orientation_targets = true;
  caps.vertical_axis_free = true;
  caps.balance = true;
  caps.obstacle_avoidance = true;
  caps.self_collision_avoidance = true;
  return caps;
}

std::unique_ptr<IkSolver> GradientIk::clone() const { return std::make_unique<GradientIk>(model_, options_); }

IkResult GradientIk::solve(const IkProblem& problem, Eigen::VectorXd& q) {
  if (const char* why = checkProblem(*model_, problem, q, ws_->joint_mark, ws_->free)) {
    IkResult result;
    result.status = IkStatus::kFailed;
    result.message = why;
    result.targets_met.assign(problem.targets.size(), false);
    return result;
  }
  using Mode = ProblemEvaluator::BalanceMode;
  IkResult result = ws_->solve.run(problem, ws_->free, options_, Mode::kPenalty, q);
  if (!problem.balance || result.status != IkStatus::kConverged ||
      !(ws_->solve.balanceExcessMm() > kBalanceSlackMm + problem.position_tolerance_mm)) {
    return result;
  }
  // The targets hold but the penalty left the centre of mass more than the
  // slack short of the margin: on from there with balance as a hard row. Kept when it holds
  // the targets and balance both; else the first answer stands (the host
  // checks balance itself and says so).
  ws_->q_hard = q;
  IkResult hard = ws_->solve.run(problem, ws_->free, options_, Mode::kHard, ws_->q_hard);
  if (hard.status == IkStatus::kConverged) {
    hard.iterations += result.iterations;
    q = ws_->q_hard;
    return hard;
  }
  ws_->solve.placeWorld(q);
  result.iterations += hard.iterations;
  return result;
}

}  // namespace narrowgap::ik_gradient
