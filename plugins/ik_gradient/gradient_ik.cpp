#include "gradient_ik.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "evaluation.h"
#include "narrowgap/manikin/model.h"
#include "null_space_step.h"

namespace narrowgap {
namespace {

using gradient::Evaluation;

// Consecutive rejected steps after which the solve ends.
constexpr int kMaxRejections = 10;
// Accepted steps in a row that cut the target error by less than
// kSlowProgress (relative) before the solve counts as stalled.
constexpr int kStallWindow = 5;
constexpr double kSlowProgress = 1e-3;
constexpr double kMaxDamping = 1e12;
// An accepted step that leaves more than this fraction of the squared target
// error halves the secondary gain.
constexpr double kSlowConvergence = 0.25;
// Once the targets are met, a rejected secondary step is retried (halved) at
// most this many times, and only when it promised more than kRetryFactor
// times null_space_tolerance.
constexpr int kMaxRejectionsWhenMet = 3;
constexpr double kRetryFactor = 100.0;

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
  }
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
      : evals{Evaluation(model), Evaluation(model)}, evaluator(model), joint_mark(model.links.size(), 0) {
    free.reserve(model.links.size());
  }

  Evaluation evals[2];
  gradient::ProblemEvaluator evaluator;
  gradient::NullSpaceStep step;
  Eigen::VectorXd q_start, q_trial, q_met, room_lower, room_upper, e_lin, a_dq, dq_correction;
  std::vector<char> joint_mark;
  std::vector<int> free;  // IkProblem::free_joints without repeats
};

namespace {

// The smallest penalty rho that makes the step a descent direction of the
// merit f + rho |e|_1 (with margin), and at least twice the multipliers:
// rho >= 2 (g^T dq + dq^T H dq / 2) / (predicted drop of |e|_1).
double penaltyForDescent(const Evaluation& ev, const Eigen::VectorXd& dq, const Eigen::VectorXd& metric_inv,
                         Eigen::VectorXd& e_lin, Eigen::VectorXd& a_dq, const Eigen::VectorXd& multipliers) {
  double rho = multipliers.size() > 0 ? 2.0 * multipliers.cwiseAbs().maxCoeff() : 0.0;
  if (ev.e.size() == 0) return rho;
  e_lin = ev.e;
  e_lin.noalias() -= ev.J * dq;
  const double e_drop = ev.e_l1 - e_lin.lpNorm<1>();
  if (!(e_drop > 0.0)) return rho;
  double curvature = dq.cwiseAbs2().cwiseQuotient(metric_inv).sum();
  if (ev.k > 0) {
    a_dq.head(ev.k).noalias() = ev.A.topRows(ev.k) * dq;
    curvature += a_dq.head(ev.k).squaredNorm();
  }
  const double f_model = ev.g.dot(dq) + 0.5 * curvature;
  return f_model > 0.0 ? std::max(rho, 2.0 * f_model / e_drop) : rho;
}

}  // namespace

GradientIk::GradientIk(const IkSetup& setup, const PluginOptions& options)
    : GradientIk(setup.model, GradientIkOptions::fromPluginOptions(options)) {}

GradientIk::GradientIk(std::shared_ptr<const ManikinModel> model, const GradientIkOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw std::invalid_argument("gradient IK: no manikin model");
  std::string why;
  if (!options_.isValid(&why)) throw std::invalid_argument("gradient IK: " + why);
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
  Workspace& ws = *ws_;
  IkResult result;
  result.targets_met.assign(problem.targets.size(), false);
  if (const char* why = checkProblem(*model_, problem, q, ws.joint_mark, ws.free)) {
    result.status = IkStatus::kFailed;
    result.message = why;
    return result;
  }
  gradient::ProblemEvaluator& evaluator = ws.evaluator;
  const std::span<const int> free(ws.free);
  evaluator.configure(problem, free, options_, ws.evals);
  const int n = evaluator.freeJoints();
  ws.step.resize(n, evaluator.rows(), evaluator.secondaryCapacity());
  ws.room_lower.resize(n);
  ws.room_upper.resize(n);
  ws.e_lin.resize(evaluator.rows());
  ws.dq_correction.resize(n);
  ws.a_dq.resize(evaluator.secondaryCapacity());

  // Free joints start inside their limits; no other entry of q is written.
  ws.q_start = q;
  for (int i = 0; i < n; ++i) q[free[i]] = std::clamp(q[free[i]], evaluator.lower()[i], evaluator.upper()[i]);
  ws.q_trial = q;

  Evaluation* cur = &ws.evals[0];
  Evaluation* trial = &ws.evals[1];
  evaluator.evaluate(q, *cur);
  bool world_at_trial = false;

  gradient::StepProblem sp;
  sp.metric_inv = &evaluator.metricInverse();
  sp.room_lower = &ws.room_lower;
  sp.room_upper = &ws.room_upper;
  sp.max_step = &evaluator.maxStep();

  const int max_iterations = std::max(0, std::min(problem.max_iterations, options_.max_iterations));
  double mu = options_.damping;
  double gain = options_.null_space_gain;
  double rho = 0.0;  // penalty of the merit f + rho |e|_1, raised to stay exact
  const auto merit = [&rho](const Evaluation& ev) { return ev.f + rho * ev.e_l1; };
  int iterations = 0, rejections = 0, slow = 0;
  bool had_met = false;
  IkStatus status = IkStatus::kFailed;
  const char* message = cur->finite ? nullptr : "objective not finite at the warm start";
  while (cur->finite) {
    if (cur->all_met) {
      ws.q_met = q;
      had_met = true;
    }
    ws.room_lower = evaluator.lower();
    ws.room_upper = evaluator.upper();
    for (int i = 0; i < n; ++i) {
      ws.room_lower[i] -= q[free[i]];
      ws.room_upper[i] -= q[free[i]];
    }
    sp.J = &cur->J;
    sp.e = &cur->e;
    sp.g = &cur->g;
    sp.A = &cur->A;
    sp.k = cur->k;
    sp.damping = mu;
    sp.gain = gain;
    if (!ws.step.compute(sp)) {
      message = "non-finite step";
      break;
    }
    // Stop once the targets hold and the secondary objective has settled;
    // never end on a secondary step that was not checked.
    const double predicted = 0.5 * ws.step.decrement();
    if (cur->all_met && (gain == 0.0 || predicted <= options_.null_space_tolerance || iterations + 1 >= max_iterations)) {
      status = IkStatus::kConverged;
      break;
    }
    if (iterations >= max_iterations) {
      status = IkStatus::kMaxIterations;
      break;
    }
    const Eigen::VectorXd& dq = ws.step.dq();
    if (n == 0 || dq.cwiseAbs().maxCoeff() < 1e-15) {
      status = cur->all_met ? IkStatus::kConverged : IkStatus::kStalled;
      message = cur->all_met ? nullptr : "no step left (joint limits or singularity)";
      break;
    }
    rho = std::max(rho, penaltyForDescent(*cur, dq, evaluator.metricInverse(), ws.e_lin, ws.a_dq,
                                          ws.step.multipliers()));
    for (int i = 0; i < n; ++i) ws.q_trial[free[i]] = q[free[i]] + dq[i];
    evaluator.evaluate(ws.q_trial, *trial);
    world_at_trial = true;
    ++iterations;
    if (std::getenv("NG_GRAD_DEBUG")) {
      std::fprintf(stderr, "it %d cur met %d phi %.3g f %.6g | trial met %d phi %.3g f %.6g | dec %.3g mu %.2g gain %.3g |dq| %.3g sat %d k %d rho %.3g\n",
                   iterations, cur->all_met, cur->phi, cur->f, trial->all_met, trial->phi, trial->f,
                   ws.step.decrement(), mu, gain, dq.cwiseAbs().maxCoeff(), ws.step.saturated(), cur->k, rho);
    }
    // Until the targets are first met a step must reduce their error (the
    // secondary step rides along). From then on it must lower the exact-
    // penalty merit f + rho |e|_1: the secondary objective trades against
    // the targets only as far as their multipliers allow, and the iterates
    // cannot cycle between the two.
    const bool accept = trial->finite && (had_met ? merit(*trial) < merit(*cur)
                                                  : trial->all_met || trial->phi < cur->phi);
    if (accept) {
      const double progress = had_met ? (merit(*cur) - merit(*trial)) / std::max(std::abs(merit(*cur)), 1e-300)
                                      : 1.0 - trial->phi / cur->phi;
      slow = !trial->all_met && progress < kSlowProgress ? slow + 1 : 0;
      const double previous_phi = cur->phi;
      // Met before and after, and the objective barely moved: settled.
      const bool settled = cur->all_met && trial->all_met && cur->f - trial->f <= options_.null_space_tolerance;
      std::swap(cur, trial);
      world_at_trial = false;
      for (int i = 0; i < n; ++i) q[free[i]] = ws.q_trial[free[i]];
      mu = std::max(0.1 * mu, options_.damping);
      // Short of the targets and converging slowly: the secondary step is
      // fighting them (its second-order error), so it yields.
      if (cur->all_met) {
        gain = options_.null_space_gain;
      } else if (cur->phi > kSlowConvergence * previous_phi) {
        gain *= 0.5;
      }
      rejections = 0;
      if (settled) {
        status = IkStatus::kConverged;
        break;
      }
      if (slow >= kStallWindow) {
        status = IkStatus::kStalled;
        message = "no progress toward the targets";
        break;
      }
      continue;
    }
    // Maratos effect: the secondary step is fine but its second-order error
    // breaks the targets. Correct it with the same factorisation and retry.
    if (had_met && trial->finite && !trial->all_met && iterations < max_iterations) {
      ws.step.correction(trial->e, ws.dq_correction);
      for (int i = 0; i < n; ++i) {
        ws.q_trial[free[i]] = std::clamp(ws.q_trial[free[i]] + ws.dq_correction[i], evaluator.lower()[i],
                                         evaluator.upper()[i]);
      }
      evaluator.evaluate(ws.q_trial, *trial);
      ++iterations;
      if (trial->finite && merit(*trial) < merit(*cur)) {
        const bool settled = cur->all_met && trial->all_met && cur->f - trial->f <= options_.null_space_tolerance;
        std::swap(cur, trial);
        world_at_trial = false;
        for (int i = 0; i < n; ++i) q[free[i]] = ws.q_trial[free[i]];
        gain = options_.null_space_gain;
        rejections = 0;
        if (settled) {
          status = IkStatus::kConverged;
          break;
        }
        continue;
      }
    }
    for (int i = 0; i < n; ++i) ws.q_trial[free[i]] = q[free[i]];
    ++rejections;
    if (cur->all_met && (rejections >= kMaxRejectionsWhenMet || predicted <= kRetryFactor * options_.null_space_tolerance)) {
      // The targets hold and the secondary step does not pay: done. A
      // smaller step costs another evaluation for little gain.
      status = IkStatus::kConverged;
      break;
    }
    if (rejections >= kMaxRejections) {
      status = IkStatus::kStalled;
      message = "no step lowers the merit";
      break;
    }
    if (!cur->all_met) mu = std::min(10.0 * mu, kMaxDamping);
    gain *= 0.5;
  }
  // A configuration met earlier beats one that is not (the secondary steps
  // may have traded the targets away at the iteration limit).
  if (status != IkStatus::kConverged && status != IkStatus::kFailed && had_met && !cur->all_met) {
    q = ws.q_met;
    evaluator.evaluate(q, *trial);
    std::swap(cur, trial);
    world_at_trial = false;
    status = IkStatus::kConverged;
    message = nullptr;
  }

  result.iterations = iterations;
  if (status == IkStatus::kFailed) {
    q = ws.q_start;
    if (evaluator.usesWorld()) {
      evaluator.evaluate(q, *trial);  // leave the world at the returned configuration
    }
    result.message = message ? message : "numerical failure";
    return result;
  }
  if (world_at_trial && evaluator.usesWorld()) problem.world->setBodyPoses(cur->kin.X_WS);

  result.status = status;
  result.objective = cur->f;
  for (std::size_t t = 0; t < problem.targets.size(); ++t) {
    result.targets_met[t] = cur->met[t] != 0;
    result.position_error_mm = std::max(result.position_error_mm, cur->position_error_mm[t]);
    if (problem.targets[t].orientation != FrameTarget::Orientation::kNone) {
      result.orientation_error_rad = std::max(result.orientation_error_rad, cur->orientation_error_rad[t]);
    }
  }
  if (message) result.message = message;
  return result;
}

}  // namespace narrowgap
