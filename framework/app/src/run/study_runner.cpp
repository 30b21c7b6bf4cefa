#include "narrowgap/run/study_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <sstream>

#include "narrowgap/error.h"
#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/insertion/path_resampling.h"
#include "narrowgap/insertion/reach.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/manikin/ergonomics.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/run/progress.h"
#include "narrowgap/run/result_writer.h"
#include "narrowgap/run/study_setup.h"

namespace narrowgap {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

const char* sideName(Side side) { return side == Side::kRight ? "right" : "left"; }

Stance stanceOf(const Study& study) {
  const ManikinSpec& m = study.manikin;
  return {m.foot_lock, m.balance_margin_mm, m.slide_radius_mm, study.floor};
}

// The sphere path's wall-clock guard. The planners stop on budgets of
// iterations; this only ends a runaway search. It was 30 s, and ode at 89,000
// triangles on a loaded machine met it (in the clearance smoothing, after 31 s,
// where the same run took 1.4 s idle): no verdict where the budgets would have
// given one.
constexpr double kSpherePathGuardS = 300.0;

std::string mmText(double value) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << value;
  return s.str();
}

// "p_G lies 120 mm beyond the right hand's reach: ..."
std::string outOfReach(Side side, const ReachBall& reach, const Eigen::Vector3d& goal) {
  std::string why = std::string("the goal p_G lies ") + mmText(reach.beyondMm(goal)) + " mm beyond the " +
                    sideName(side) + " hand's reach: it is " + mmText((goal - reach.center_W).norm()) +
                    " mm from the " + sideName(side) +
                    " shoulder girdle (sternoclavicular joint), the arm stretched reaches " + mmText(reach.arm_mm) +
                    " mm, bending the spine adds " + mmText(reach.trunk_mm) + " mm";
  if (reach.lean_mm > 0.0) why += " and leaning over the locked foot " + mmText(reach.lean_mm) + " mm";
  return why + " (" + mmText(reach.radius_mm) + " mm in all); move the manikin closer or the goal";
}

// The hand's initial configuration q_I: the study's posture, with the
// fingertip dragged to task.start when one is given (the paper's "the user
// drags the target frame until p_I is in the open region").
std::optional<Eigen::VectorXd> initialConfiguration(const Study& study, const PreparedStudy& prepared, Side side,
                                                    std::string* why) {
  Eigen::VectorXd q = prepared.q_standing;
  if (!study.task.start_mm) return q;
  IkProblem problem = handIkProblem(*prepared.model, side, stanceOf(study), q);
  problem.targets[0].p_W = *study.task.start_mm;
  problem.world = prepared.backends.collision.get();
  for (int s = 0; s < static_cast<int>(prepared.model->body.shapes.size()); ++s) problem.avoid_shapes.push_back(s);
  problem.repulsive = {study.parameters.eta, study.parameters.d_star_mm};
  problem.max_iterations = 200;
  const IkResult result = prepared.backends.ik->solve(problem, q);
  if (!result.converged()) {
    *why = std::string("the ") + sideName(side) + " fingertip cannot reach task.start (IK " +
           ikStatusName(result.status) + ", " + std::to_string(result.position_error_mm) + " mm off)";
    return std::nullopt;
  }
  return q;
}

Eigen::Vector3d fingertip(const ManikinModel& model, Side side, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  return data.X_WF[model.hand(side).end_effector].translation();
}

// The comfort term of the IK at q: the sum of (w_i (q_i - neutral_i))^2 / 2
// over the joints (ManikinModel's comfort weights).
double comfortCost(const ManikinModel& model, const Eigen::VectorXd& q) {
  double cost = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const double d = model.links[i].comfort_weight * (q[i] - model.links[i].neutral);
    cost += 0.5 * d * d;
  }
  return cost;
}

// The better of two hands' plans: success first; of two successes, the
// goal posture with the lower RULA grand score, then REBA score, then the
// more comfortable (a hand reaching across the body for a goal on the other
// side scores worse); of two failures, the deeper insertion.
bool betterPlan(const ManikinModel& model, const HandPlan& a, const HandPlan& b) {
  if (a.success() != b.success()) return a.success();
  if (a.alternatives.empty() != b.alternatives.empty()) return !a.alternatives.empty();
  if (a.alternatives.empty()) return false;
  const Motion& ma = a.alternatives.front();
  const Motion& mb = b.alternatives.front();
  if (a.success()) {
    const ErgonomicAssessment ea = assessErgonomics(model, ma.configurations.back(), a.side);
    const ErgonomicAssessment eb = assessErgonomics(model, mb.configurations.back(), b.side);
    if (ea.ok && eb.ok) {
      if (ea.rula.grand != eb.rula.grand) return ea.rula.grand < eb.rula.grand;
      if (ea.reba.reba != eb.reba.reba) return ea.reba.reba < eb.reba.reba;
    }
    return comfortCost(model, ma.configurations.back()) < comfortCost(model, mb.configurations.back());
  }
  return ma.insertion_depth_mm > mb.insertion_depth_mm;
}

void printSummary(std::ostream& log, const Study& study, const PreparedStudy& prepared, const RunRecord& record,
                  const std::filesystem::path& dir, double write_s) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  s << "study     " << study.name << "\n";
  s << "status    " << record.status << (record.reason.empty() ? "" : " (" + record.reason + ")") << "\n";
  s << "stack     " << prepared.stack.collision << "/" << prepared.stack.ik << "/" << prepared.stack.planner << "\n";
  if (record.chosen >= 0 && !record.hands[record.chosen].alternatives.empty()) {
    const HandPlan& plan = record.hands[record.chosen];
    const Motion& m = plan.alternatives.front();
    s << "hand      " << sideName(plan.side) << ", theta " << m.theta_deg << " deg\n";
    const char* arrived = study.task.gap ? ", inside the gap" : ", deep enough (no task.gap)";
    s << "depth     " << m.insertion_depth_mm << " mm past p_T" << (m.inside_gap ? arrived : "") << "\n";
    s << "clearance " << m.goal_clearance_mm << " mm at the goal, " << m.min_signed_distance_mm
      << " mm least over the motion\n";
    s << "motion    " << m.configurations.size() << " configurations, " << plan.counters.ik_solves << " IK solves, "
      << plan.counters.distance_queries << " distance queries\n";
  }
  s << std::setprecision(3) << "time     ";
  for (const auto& [stage, seconds] : record.timing_s) s << " " << stage << " " << seconds << " s;";
  s << "\nresult    " << dir.string() << " (written in " << write_s << " s)\n";
  log << s.str() << std::flush;
}

}  // namespace

void validateStudy(const Study& study, const PluginRegistry& registry) { prepareStudy(study, registry); }

namespace {

// The sphere path's request for `side`: from the fingertip at q_I to p_G,
// inside the workspace and the hand's reach.
PathRequest spherePathRequest(const Study& study, const PreparedStudy& prepared, Side side, const Eigen::VectorXd& q_I,
                              const ReachBall& reach) {
  PathRequest request;
  request.start_W = fingertip(*prepared.model, side, q_I);
  request.goal_W = study.task.goal_mm;
  request.sphere_radius_mm = 0.5 * study.parameters.sphere_diameter_mm;
  request.preferred_clearance_mm = study.parameters.preferred_clearance_mm;
  request.bounds = prepared.scene->workspace;
  if (study.floor) {
    // The sphere's centre stays at least its radius above the floor (or as
    // low as its ends, which may lie nearer).
    const double lowest = std::min({request.sphere_radius_mm, request.start_W.z(), request.goal_W.z()});
    request.bounds.min_mm.z() = std::max(request.bounds.min_mm.z(), lowest);
  }
  request.seed = study.parameters.seed;
  request.reach_center_W = reach.center_W;
  request.reach_radius_mm = reach.radius_mm;
  // The planners stop on budgets of iterations; this only guards against a runaway one.
  request.time_limit_s = kSpherePathGuardS;
  return request;
}

// planInsertion for one hand on its resampled sphere path, with the angle
// bar and the stop of an interrupt.
HandPlan planHand(const Study& study, PreparedStudy& prepared, const RunSettings& settings, Side side,
                  const Eigen::VectorXd& q_I, const std::vector<Eigen::Vector3d>& waypoints) {
  InsertionInputs inputs;
  inputs.parameters = study.parameters;
  inputs.gap = study.task.gap;
  inputs.stance = stanceOf(study);
  inputs.yaw_deg = study.manikin.yaw_deg;
  inputs.model = prepared.model;
  inputs.scene = prepared.scene;
  inputs.backends = &prepared.backends;
  inputs.stop_requested = [] { return interruptRequested(); };
  inputs.side = side;
  inputs.q_I = q_I;
  inputs.waypoints = waypoints;
  std::ostream* progress = settings.quiet ? nullptr : settings.progress;
  ProgressBar bar(progress, settings.progress_terminal,
                  settings.progress_label + sideName(side) + " hand, wrist angles");
  if (progress) inputs.progress = [&bar](int done, int all) { bar.update(done, all); };
  try {
    return planInsertion(inputs);
  } catch (const InsertionStopped& stopped) {
    throwIfInterrupted(stopped.stage());
    throw;
  }
}

void addStageTimes(StageTimes& sum, const StageTimes& t) {
  sum.trace_s += t.trace_s;
  sum.sampling_s += t.sampling_s;
  sum.insertion_s += t.insertion_s;
  sum.improvement_s += t.improvement_s;
  sum.search_wall_s += t.search_wall_s;
}

// One hand's way through: q_I, its reach, the sphere path, the insertion.
// Appends the plan to the record, or why there is none to `reasons`.
void runHand(const Study& study, PreparedStudy& prepared, const RunSettings& settings, Side side, RunRecord& record,
             std::vector<std::string>& reasons, double& path_time, StageTimes& stage_sum) {
  std::string why;
  const auto q_I = initialConfiguration(study, prepared, side, &why);
  if (!q_I) {
    reasons.push_back(why);
    return;
  }
  record.q_I[side] = *q_I;
  // The hand's reach bounds the sphere path; a goal outside it needs no search.
  const ReachBall reach = handReach(*prepared.model, side, *q_I, stanceOf(study));
  record.reach[side] = reach;
  if (!reach.contains(study.task.goal_mm)) {
    reasons.push_back(outOfReach(side, reach, study.task.goal_mm));
    return;
  }
  const PathRequest request = spherePathRequest(study, prepared, side, *q_I, reach);
  const auto path_start = Clock::now();
  PathResult path = prepared.backends.planner->plan(request, *prepared.backends.collision);
  throwIfInterrupted("the sphere path's planning");
  path_time += secondsSince(path_start);
  const bool solved = path.solved();
  record.sphere_paths[side] = path;
  if (path.status == PathStatus::kTimeLimit) {
    reasons.push_back(std::string(sideName(side)) +
                      " hand: the sphere path from its fingertip to p_G was cut by the planner's time limit, which "
                      "says nothing about the gap (" +
                      path.message + ")");
    record.waypoints[side] = {};
    return;
  }
  if (!solved) {
    reasons.push_back(std::string("no path for the sphere S from the ") + sideName(side) + " fingertip to p_G: " +
                      pathStatusName(path.status) + (path.message.empty() ? "" : " (" + path.message + ")"));
    record.waypoints[side] = {};
    return;
  }
  record.waypoints[side] = resampleByArcLength(path.waypoints_W, study.parameters.waypoint_spacing_mm);
  HandPlan plan = planHand(study, prepared, settings, side, *q_I, record.waypoints[side]);
  addStageTimes(stage_sum, plan.times);
  if (!plan.success()) reasons.push_back(std::string(sideName(side)) + " hand: " + plan.reason);
  record.hands.push_back(std::move(plan));
}

}  // namespace

RunOutcome runStudy(const Study& study, const PluginRegistry& registry, const RunSettings& settings) {
  const auto start = Clock::now();
  PreparedStudy prepared = prepareStudy(study, registry);
  throwIfInterrupted("the setup");
  RunRecord record;
  record.timing_s["setup"] = secondsSince(start);
  std::ostream* log = settings.quiet ? nullptr : settings.log;

  std::vector<std::string> reasons;
  double path_time = 0.0;
  StageTimes stage_sum;
  for (Side side : prepared.hands) runHand(study, prepared, settings, side, record, reasons, path_time, stage_sum);
  for (std::size_t h = 0; h < record.hands.size(); ++h) {
    if (record.chosen < 0 || betterPlan(*prepared.model, record.hands[h], record.hands[record.chosen]))
      record.chosen = static_cast<int>(h);
  }
  const bool success = record.chosen >= 0 && record.hands[record.chosen].success();
  // A hand whose search the clock cut has no verdict; without a plan of another hand, neither has the run.
  bool cut = false;
  for (const auto& [side, path] : record.sphere_paths) cut = cut || path.status == PathStatus::kTimeLimit;
  record.status = success ? "success" : cut ? "error" : "no_plan";
  if (!success) {
    for (const auto& r : reasons) record.reason += (record.reason.empty() ? "" : "; ") + r;
  }
  record.timing_s["sphere_path"] = path_time;
  record.timing_s["trace"] = stage_sum.trace_s;
  record.timing_s["sampling"] = stage_sum.sampling_s;
  record.timing_s["insertion"] = stage_sum.insertion_s;
  record.timing_s["improvement"] = stage_sum.improvement_s;
  record.timing_s["angle_search_wall"] = stage_sum.search_wall_s;
  record.timing_s["total"] = secondsSince(start);

  throwIfInterrupted("the last stage");
  const Clock::time_point write_start = Clock::now();
  writeResultFolder(settings.output_dir, study, prepared, record, settings.force);
  if (log) printSummary(*log, study, prepared, record, settings.output_dir, secondsSince(write_start));
  const RunStatus status = success ? RunStatus::kSuccess : cut ? RunStatus::kTimeLimit : RunStatus::kNoPlan;
  return RunOutcome{status, record.reason, settings.output_dir};
}

}  // namespace narrowgap
