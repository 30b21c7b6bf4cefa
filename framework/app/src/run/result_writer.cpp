#include "narrowgap/run/result_writer.h"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "narrowgap/insertion/pose_evaluator.h"
#include "narrowgap/manikin/balance.h"
#include "narrowgap/manikin/ergonomics.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/report/display_scene.h"
#include "narrowgap/report/gltf_writer.h"
#include "narrowgap/report/html_report.h"
#include "narrowgap/report/viewer_data.h"
#include "narrowgap/run/output_folder.h"

namespace narrowgap {
namespace {

using nlohmann::json;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

const char* sideName(Side side) { return side == Side::kRight ? "right" : "left"; }

// A joint value in the contract's units: degrees, or mm for prismatic joints.
double jointValue(const Link& link, double q) { return link.type == JointType::kRevolute ? q * kRadToDeg : q; }

json configurationJson(const ManikinModel& model, const Eigen::VectorXd& q) {
  json out = json::object();
  for (int i = 0; i < model.dof(); ++i) out[model.links[i].joint_name] = jointValue(model.links[i], q[i]);
  return out;
}

json geometryJson(const ManikinModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateShapes(model, data);
  json out = json::array();
  for (std::size_t s = 0; s < model.body.shapes.size(); ++s) {
    const BodyShape& shape = model.body.shapes[s];
    const Eigen::Isometry3d& X = data.X_WS[s];
    json g = {{"link", shape.link_name}, {"shape", shapeTypeName(shape.shape.type)}};
    switch (shape.shape.type) {
      case ShapeType::kCapsule:
      case ShapeType::kCylinder: {
        const Eigen::Vector3d half(0.0, 0.0, 0.5 * shape.shape.length_mm);
        g["p0"] = vec(X * (-half));
        g["p1"] = vec(X * half);
        g["radius"] = shape.shape.radius_mm;
        break;
      }
      case ShapeType::kSphere:
        g["center"] = vec(X.translation());
        g["radius"] = shape.shape.radius_mm;
        break;
      case ShapeType::kBox: {
        g["center"] = vec(X.translation());
        g["size"] = vec(shape.shape.size_mm);
        json r = json::array();
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r.push_back(X.linear()(i, j));
        g["rotation"] = r;
        break;
      }
      case ShapeType::kMesh:
        break;
    }
    out.push_back(g);
  }
  return out;
}

json parametersJson(const StudyParameters& p) {
  return {{"theta_min", p.theta_min_deg},
          {"theta_max", p.theta_max_deg},
          {"theta_step", p.theta_step_deg},
          {"n1", p.n1},
          {"n2", p.n2},
          {"sigma", p.sigma_mm},
          {"sphere_diameter", p.sphere_diameter_mm},
          {"preferred_clearance", p.preferred_clearance_mm},
          {"waypoint_spacing", p.waypoint_spacing_mm},
          {"insertion_steps", p.insertion_steps},
          {"repulsive", {{"eta", p.eta}, {"d_star", p.d_star_mm}}},
          {"seed", p.seed},
          {"threads", p.threads},
          {"top_n", p.top_n}};
}

json anglesJson(const HandPlan& plan) {
  json out = json::array();
  for (const AngleReport& a : plan.angles) {
    json row = {{"theta", a.theta_deg},
                {"visible", a.visible},
                {"valid_samples", a.valid_samples},
                {"attempts", a.attempts},
                {"neg_dist_sum", a.neg_dist_sum ? json(*a.neg_dist_sum) : json(nullptr)},
                {"p_T_index", a.p_T_index >= 0 ? json(a.p_T_index) : json(nullptr)},
                {"line_valid", a.line_valid},
                {"hand_rejected", a.hand_rejected},
                {"ik_failures", a.ik_failures}};
    if (!a.note.empty()) row["note"] = a.note;
    if (!a.blocking_obstacle.empty()) {
      row["blocked"] = {
          {"obstacle", a.blocking_obstacle}, {"hand_part", a.blocking_shape}, {"depth", a.blocked_depth_mm}};
    }
    out.push_back(row);
  }
  return out;
}

// The goal configuration's balance over both soles and how the motion kept
// it; the soles' heights.
json balanceJson(const ManikinModel& model, const Motion& m) {
  KinematicsData data(model);
  forwardKinematics(model, data, m.configurations.back());
  updateFrames(model, data);
  json soles = json::object();
  for (Side s : {Side::kRight, Side::kLeft}) soles[sideName(s)] = vec(data.X_WF[model.foot(s).sole].translation());
  json out = {{"soles", soles}, {"sole_lift_mm", m.sole_lift_mm}, {"on_floor", m.on_floor()}};
  if (std::isnan(m.goal_balance_mm)) {  // no sole outlines
    out["checked"] = false;
    out["reason"] = "the manikin's feet have no sole outlines (feet.right.outline, feet.left.outline)";
    return out;
  }
  const BalanceState state = balanceState(model, data, {Side::kRight, Side::kLeft});
  json polygon = json::array();
  for (const Eigen::Vector2d& p : state.support_polygon) polygon.push_back({p.x(), p.y()});
  out["checked"] = true;
  out["com"] = {state.com_W.x(), state.com_W.y()};
  out["support_polygon"] = polygon;
  out["margin_mm"] = m.goal_balance_mm;
  out["required_margin_mm"] = m.balance_margin_mm;
  out["least_margin_mm"] = m.least_balance_mm;
  out["least_margin_configuration"] = m.least_balance_index;  // index into trajectory.csv
  out["balanced"] = m.balanced();
  return out;
}

// RULA and REBA of a configuration (narrowgap/manikin/ergonomics.h) for the
// working side: every sub-score, the grand scores and action levels, and the
// angles they were read from; `available: false` with a reason for a manikin
// that lacks a segment they need.
json ergonomicsJson(const ManikinModel& model, const Eigen::VectorXd& q, Side side) {
  const ErgonomicAssessment a = assessErgonomics(model, q, side);
  if (!a.ok) return {{"available", false}, {"reason", a.reason}};
  const RulaScores& r = a.rula;
  const RebaScores& b = a.reba;
  const PostureAngles& p = a.angles;
  return {{"available", true},
          {"side", sideName(side)},
          {"rula",
           {{"upper_arm", r.upper_arm},
            {"lower_arm", r.lower_arm},
            {"wrist", r.wrist},
            {"wrist_twist", r.wrist_twist},
            {"posture_a", r.posture_a},
            {"wrist_arm", r.wrist_arm},
            {"neck", r.neck},
            {"trunk", r.trunk},
            {"legs", r.legs},
            {"posture_b", r.posture_b},
            {"neck_trunk_leg", r.neck_trunk_leg},
            {"grand", r.grand},
            {"action_level", r.action_level},
            {"action", std::string(r.action)}}},
          {"reba",
           {{"trunk", b.trunk},
            {"neck", b.neck},
            {"legs", b.legs},
            {"posture_a", b.posture_a},
            {"load_force", b.load_force},
            {"score_a", b.score_a},
            {"upper_arm", b.upper_arm},
            {"lower_arm", b.lower_arm},
            {"wrist", b.wrist},
            {"posture_b", b.posture_b},
            {"coupling", b.coupling},
            {"score_b", b.score_b},
            {"table_c", b.table_c},
            {"activity", b.activity},
            {"score", b.reba},
            {"action_level", b.action_level},
            {"risk", std::string(b.risk)},
            {"action", std::string(b.action)}}},
          {"angles",
           {{"trunk_flexion", p.trunk_flexion_deg},
            {"trunk_side_bend", p.trunk_side_bend_deg},
            {"trunk_twist", p.trunk_twist_deg},
            {"neck_flexion", p.neck_flexion_deg},
            {"neck_side_bend", p.neck_side_bend_deg},
            {"neck_twist", p.neck_twist_deg},
            {"upper_arm_flexion", p.upper_arm_flexion_deg},
            {"upper_arm_abduction", p.upper_arm_abduction_deg},
            {"upper_arm_rotation", p.upper_arm_rotation_deg},
            {"shoulder_elevation", p.shoulder_elevation_deg},
            {"elbow_flexion", p.elbow_flexion_deg},
            {"forearm_lateral", p.forearm_lateral_deg},
            {"wrist_across_midline_mm", p.wrist_across_midline_mm},
            {"wrist_flexion", p.wrist_flexion_deg},
            {"wrist_deviation", p.wrist_deviation_deg},
            {"wrist_rotation_range_fraction", p.wrist_rotation_range_fraction},
            {"right_knee_flexion", p.right_knee_flexion_deg},
            {"left_knee_flexion", p.left_knee_flexion_deg}}}};
}

// The fields of one hand's best motion; null where nothing was planned.
json handSummary(const Study& study, const ManikinModel& model, const HandPlan& plan, PoseEvaluator* eval) {
  json out = {
      {"hand", sideName(plan.side)}, {"status", plan.success() ? "success" : "no_plan"}, {"success", plan.success()}};
  if (!plan.reason.empty()) out["reason"] = plan.reason;
  if (plan.alternatives.empty()) {
    for (const char* key : {"best_theta", "insertion_depth", "min_signed_distance", "goal_clearance"})
      out[key] = nullptr;
    return out;
  }
  const Motion& m = plan.alternatives.front();
  const int tip = model.hand(plan.side).end_effector;
  out["best_theta"] = m.theta_deg;
  out["end_effector_start"] = vec(eval->framePosition(m.configurations.front(), tip));
  out["end_effector_final"] = vec(eval->framePosition(m.configurations.back(), tip));
  if (study.task.gap) out["inside_gap"] = m.inside_gap;
  out["insertion_depth"] = m.insertion_depth_mm;
  out["min_signed_distance"] = m.min_signed_distance_mm;
  out["goal_clearance"] = m.goal_clearance_mm;
  out["neg_dist_sum"] = m.neg_dist_sum;
  out["collision_free"] = m.collision_free;
  out["self_collision_free"] = m.self_collision_free;
  out["min_self_distance"] = m.min_self_distance_mm;
  if (!m.first_contact_obstacle.empty()) {
    out["first_contact"] = {{"obstacle", m.first_contact_obstacle},
                            {"hand_part", m.first_contact_shape},
                            {"depth", m.first_contact_depth_mm}};
  }
  out["p_T"] = vec(m.p_T);
  out["p_TS"] = vec(m.p_TS);
  out["p_NS"] = vec(m.p_NS);
  out["balance"] = balanceJson(model, m);
  out["floor"] = !std::isnan(m.floor_lowest_mm) ? json{{"checked", true},
                                                       {"lowest_mm", m.floor_lowest_mm},
                                                       {"lowest_link", m.floor_shape},
                                                       {"lowest_configuration", m.floor_index},
                                                       {"above", m.above_floor()}}
                                                : json{{"checked", false}, {"reason", "scene.floor is false"}};
  out["ergonomics"] = ergonomicsJson(model, m.configurations.back(), plan.side);
  return out;
}

std::string trajectoryCsv(const ManikinModel& model, Side side, const std::vector<Eigen::VectorXd>& motion,
                          PoseEvaluator& eval) {
  std::ostringstream csv;
  csv << std::setprecision(10) << "index";
  for (const Link& link : model.links) csv << ',' << link.joint_name;
  csv << ",fingertip_x,fingertip_y,fingertip_z,signed_distance\n";
  const int tip = model.hand(side).end_effector;
  for (std::size_t k = 0; k < motion.size(); ++k) {
    csv << k;
    for (int i = 0; i < model.dof(); ++i) csv << ',' << jointValue(model.links[i], motion[k][i]);
    const Eigen::Vector3d p = eval.framePosition(motion[k], tip);
    csv << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << eval.signedDistance(motion[k]).distance_mm << '\n';
  }
  return csv.str();
}

// The motions the report shows: every alternative of the chosen plan, best
// first; with none, the initial configuration standing still.
std::vector<ViewerMotion> viewerMotions(const PreparedStudy& prepared, const RunRecord& record, Side side) {
  std::vector<ViewerMotion> out;
  if (record.chosen >= 0) {
    const HandPlan& plan = record.hands[record.chosen];
    for (std::size_t i = 0; i < plan.alternatives.size(); ++i) {
      const Motion& m = plan.alternatives[i];
      std::ostringstream label;
      label << "\u03b8 = " << m.theta_deg << "\u00b0" << (i == 0 ? " (reported)" : "");
      out.push_back({label.str(), m.configurations});
    }
  }
  if (out.empty()) {
    const auto q_I = record.q_I.find(side);
    out.push_back(
        {"initial configuration (no motion planned)", {q_I != record.q_I.end() ? q_I->second : prepared.q_standing}});
  }
  return out;
}

// The scene as the report and the glTF draw it: within the study's budget
// of triangles, at full resolution around the gap.
DisplayScene studyDisplayScene(const Study& study, const SceneGeometry& scene) {
  DisplayBudget budget;
  budget.triangles = static_cast<std::size_t>(study.display.triangles);
  budget.keep_center_W = study.task.gap ? study.task.gap->center_mm : study.task.goal_mm;
  budget.keep_radius_mm = study.display.full_resolution_radius_mm;
  return displayScene(scene, budget);
}

json displayJson(const Study& study, const DisplayScene& display) {
  return {{"scene_triangles", display.scene_triangles},
          {"drawn_triangles", display.drawn_triangles},
          {"cell", display.cell_mm},
          {"full_resolution_radius", study.display.full_resolution_radius_mm}};
}

// report.html and result.glb, from the same motions.
void addViews(OutputFiles& files, const Study& study, const PreparedStudy& prepared, const RunRecord& record,
              const json& result, Side side, CollisionWorld& world, const SceneGeometry& drawn_scene) {
  ViewerContent view;
  view.model = prepared.model.get();
  view.scene = &drawn_scene;
  view.world = &world;
  view.side = side;
  view.motions = viewerMotions(prepared, record, side);
  const auto waypoints = record.waypoints.find(side);
  if (waypoints != record.waypoints.end()) view.path_W = waypoints->second;
  view.gap = study.task.gap;
  std::string viewer;
  appendViewerJson(viewer, view);
  files.emplace_back("report.html", reportHtmlFromViewerText(result, viewer));

  GltfContent gltf;
  gltf.scene = view.scene;
  gltf.model = view.model;
  gltf.motion = view.motions.front().configurations;
  gltf.path_W = view.path_W;
  gltf.gap = view.gap;
  files.emplace_back("result.glb", glbFile(gltf));
}

// The best few motions of the chosen hand, each by its goal configuration.
json alternativesJson(const ManikinModel& model, const HandPlan& chosen) {
  json alternatives = json::array();
  for (const Motion& m : chosen.alternatives) {
    const ErgonomicAssessment e = assessErgonomics(model, m.configurations.back(), chosen.side);
    alternatives.push_back(
        {{"theta", m.theta_deg},
         {"success", m.success()},
         {"insertion_depth", m.insertion_depth_mm},
         {"goal_clearance", m.goal_clearance_mm},
         {"min_signed_distance", m.min_signed_distance_mm},
         {"collision_free", m.collision_free},
         {"self_collision_free", m.self_collision_free},
         {"neg_dist_sum", m.neg_dist_sum},
         {"balance_margin", !std::isnan(m.goal_balance_mm) ? json(m.goal_balance_mm) : json(nullptr)},
         {"rula", e.ok ? json(e.rula.grand) : json(nullptr)},
         {"reba", e.ok ? json(e.reba.reba) : json(nullptr)},
         {"goal_configuration", configurationJson(model, m.configurations.back())}});
  }
  return alternatives;
}

// The chosen hand's plan at the top level of result.json: its summary (but
// the run's own status, reason and hand), angles, alternatives, goal and counts.
void addChosenPlan(json& out, const Study& study, const ManikinModel& model, const HandPlan& chosen,
                   PoseEvaluator& eval) {
  json summary = handSummary(study, model, chosen, &eval);
  for (auto it = summary.begin(); it != summary.end(); ++it) {
    if (it.key() != "status" && it.key() != "success" && it.key() != "reason" && it.key() != "hand")
      out[it.key()] = *it;
  }
  out["angles"] = anglesJson(chosen);
  out["alternatives"] = alternativesJson(model, chosen);
  if (!chosen.alternatives.empty()) {
    const Eigen::VectorXd& q_goal = chosen.alternatives.front().configurations.back();
    out["goal_configuration"] = configurationJson(model, q_goal);
    out["goal_geometry"] = geometryJson(model, q_goal);
  }
  out["counts"] = {{"ik_solves", chosen.counters.ik_solves},
                   {"ik_failures", chosen.counters.ik_failures},
                   {"hand_sweeps", chosen.counters.hand_sweeps},
                   {"distance_queries", chosen.counters.distance_queries},
                   {"segment_tests", chosen.counters.segment_tests}};
}

// The hand's sphere path, and the reach bound it was planned within.
void addSpherePath(json& out, const Study& study, const ManikinModel& model, const RunRecord& record, Side side,
                   PoseEvaluator& eval) {
  const auto path = record.sphere_paths.find(side);
  if (path != record.sphere_paths.end()) {
    json waypoints = json::array();
    for (const auto& p : record.waypoints.at(side)) waypoints.push_back(vec(p));
    out["sphere_path"] = {{"status", pathStatusName(path->second.status)},
                          {"message", path->second.message},
                          {"length", path->second.length_mm},
                          {"min_clearance", path->second.min_clearance_mm},
                          {"p_I", waypoints.empty() ? json(nullptr) : waypoints.front()},
                          {"p_G", vec(study.task.goal_mm)},
                          {"waypoints", waypoints}};
  }
  const auto reach = record.reach.find(side);
  if (reach != record.reach.end()) {
    json& sphere_path = out["sphere_path"];
    const auto q_I = record.q_I.find(side);
    if (q_I != record.q_I.end()) {
      const Eigen::Vector3d p_I = eval.framePosition(q_I->second, model.hand(side).end_effector);
      sphere_path["direct_distance"] = (study.task.goal_mm - p_I).norm();
    }
    const ReachBall& r = reach->second;
    sphere_path["reach_bound"] = {{"center", vec(r.center_W)}, {"radius", r.radius_mm},
                                  {"arm", r.arm_mm},           {"trunk", r.trunk_mm},
                                  {"lean", r.lean_mm},         {"goal_inside", r.contains(study.task.goal_mm)}};
  }
}

}  // namespace

json resultJson(const Study& study, const PreparedStudy& prepared, const RunRecord& record) {
  const ManikinModel& model = *prepared.model;
  auto world = prepared.backends.collision->clone();
  PoseEvaluator eval(prepared.model, *world);

  json out = {{"study", study.name}, {"status", record.status}, {"success", record.status == "success"}};
  if (!record.reason.empty()) out["reason"] = record.reason;
  const StackInfo& s = prepared.stack;
  out["stack"] = {{"collision", {{"name", s.collision}, {"version", s.collision_version}}},
                  {"ik", {{"name", s.ik}, {"version", s.ik_version}}},
                  {"planner", {{"name", s.planner}, {"version", s.planner_version}}}};
  out["parameters"] = parametersJson(study.parameters);

  const HandPlan* chosen = record.chosen >= 0 ? &record.hands[record.chosen] : nullptr;
  const Side side = chosen ? chosen->side : prepared.hands.front();
  out["hand"] = sideName(side);
  if (chosen) {
    addChosenPlan(out, study, model, *chosen, eval);
  } else {
    for (const char* key : {"best_theta", "insertion_depth", "min_signed_distance", "goal_clearance"})
      out[key] = nullptr;
    out["angles"] = json::array();
    out["alternatives"] = json::array();
  }
  if (!out.contains("goal_configuration")) {
    out["goal_configuration"] = nullptr;
    out["goal_geometry"] = json::array();
  }
  if (record.hands.size() > 1) {
    json hands = json::object();
    for (const HandPlan& h : record.hands) hands[sideName(h.side)] = handSummary(study, model, h, &eval);
    out["hands"] = hands;
  }
  addSpherePath(out, study, model, record, side, eval);
  json timing = json::object();
  for (const auto& [stage, seconds] : record.timing_s) timing[stage] = seconds;
  out["timing"] = timing;
  return out;
}

void writeResultFolder(const std::filesystem::path& dir, const Study& study, const PreparedStudy& prepared,
                       const RunRecord& record, bool force) {
  OutputFiles files;  // in the order of outputFileNames(OutputKind::kRun)
  const DisplayScene display = studyDisplayScene(study, *prepared.scene);
  json result = resultJson(study, prepared, record);
  result["report_scene"] = displayJson(study, display);
  files.emplace_back("result.json", result.dump(2) + "\n");
  std::vector<Eigen::VectorXd> motion;
  Side side = prepared.hands.front();
  if (record.chosen >= 0 && !record.hands[record.chosen].alternatives.empty()) {
    side = record.hands[record.chosen].side;
    motion = record.hands[record.chosen].alternatives.front().configurations;
  }
  auto world = prepared.backends.collision->clone();
  PoseEvaluator eval(prepared.model, *world);
  files.emplace_back("trajectory.csv", trajectoryCsv(*prepared.model, side, motion, eval));
  files.emplace_back("study.effective.yaml", effectiveStudyYaml(study));
  addViews(files, study, prepared, record, result, side, *world, display.scene);
  writeOutputFiles(dir, OutputKind::kRun, files, force);
}

}  // namespace narrowgap
