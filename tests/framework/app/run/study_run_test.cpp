// End-to-end: the shipped studies planned on the real plugins, and the
// returned motion re-checked here, independently of the planner's own
// bookkeeping: densely for collisions with a fresh collision backend, the
// fingertip against the gap box, every joint against its limits, and the
// soles on the floor with the goal's centre of mass (from the link masses)
// inside their polygon by the margin.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "narrowgap/error.h"
#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/ergonomics.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/run/study_runner.h"
#include "narrowgap/run/study_setup.h"
#include "narrowgap/study/study.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = NARROWGAP_SOURCE_DIR;

// Parameters small enough for CI, large enough to exercise every stage.
const std::vector<std::string> kReduced = {"parameters.theta_step=15", "parameters.n1=4", "parameters.n2=40",
                                           "parameters.threads=2"};

const PluginRegistry& registry() {
  static const PluginRegistry r = PluginRegistry::discoverDefault();
  return r;
}

struct StudyOutput {
  RunOutcome outcome;
  json result;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::string csv;
};

StudyOutput runStudyFile(const fs::path& file, const std::vector<std::string>& overrides, const std::string& tag) {
  const Study study = loadStudy(file, overrides);
  RunSettings settings;
  settings.output_dir = fs::path(NARROWGAP_BINARY_DIR) / "test-out" / tag;
  settings.quiet = true;
  StudyOutput run;
  run.outcome = runStudy(study, registry(), settings);
  std::ifstream result(settings.output_dir / "result.json");
  run.result = json::parse(result);
  std::ifstream csv(settings.output_dir / "trajectory.csv");
  std::stringstream text;
  text << csv.rdbuf();
  run.csv = text.str();
  std::istringstream lines(run.csv);
  std::string line;
  std::getline(lines, line);
  std::istringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) run.header.push_back(cell);
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    run.rows.push_back(values);
  }
  return run;
}

// q from a trajectory row: columns 1..dof are the joints in model order, in
// degrees (mm for prismatic joints).
Eigen::VectorXd configuration(const ManikinModel& model, const StudyOutput& run, std::size_t row) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    EXPECT_EQ(run.header[1 + i], model.links[i].joint_name);
    const double v = run.rows[row][1 + i];
    q[i] = model.links[i].type == JointType::kRevolute ? v * std::numbers::pi / 180.0 : v;
  }
  return q;
}

double signedDistance(const ManikinModel& model, CollisionWorld& world, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateShapes(model, data);
  world.setBodyPoses(data.X_WS);
  return world.minBodyDistance(DistanceQuery{}).distance_mm;
}

// Self-contact counts from this overlap on, as in the planner (soft tissue,
// InsertionOptions::self_contact_mm).
const double kSelfContactMm = InsertionOptions{}.self_contact_mm;

// The least distance between the shapes of a self-collision pair of which
// one is on the planned arm, as the planner counts self-contact
// (pose_evaluator.h): the other limbs are not planned.
double selfDistance(const ManikinModel& model, CollisionWorld& world, const Eigen::VectorXd& q, Side side) {
  const auto arm = [&](int shape) {
    return model.isAncestor(model.hand(side).shoulder_root, model.body.shapes[shape].link);
  };
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateShapes(model, data);
  world.setBodyPoses(data.X_WS);
  std::vector<ShapeDistance> pairs;
  world.selfDistances(std::numeric_limits<double>::infinity(), pairs);
  double least = std::numeric_limits<double>::infinity();
  for (const ShapeDistance& d : pairs) {
    if (arm(d.shape) || arm(d.obstacle)) least = std::min(least, d.distance_mm);
  }
  return least;
}

// The centre of mass from the link masses, without the framework's own
// centerOfMass: each link's mass at its centre placed by forward kinematics.
Eigen::Vector3d centreOfMassFromLinks(const ManikinModel& model, const KinematicsData& data) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    sum += model.links[i].mass_kg * (data.X_WL[i] * model.links[i].com_L);
    mass += model.links[i].mass_kg;
  }
  return sum / mass;
}

// How far p lies inside the convex polygon of both soles' outline corners
// where they stand: the least distance to the lines of the hull's edges,
// the hull found here by gift wrapping (not the framework's monotone chain).
double depthInSoles(const ManikinModel& model, const KinematicsData& data, const Eigen::Vector2d& p) {
  std::vector<Eigen::Vector2d> corners;
  for (Side s : {Side::kRight, Side::kLeft}) {
    for (const Eigen::Vector2d& c : model.foot(s).outline_F) {
      corners.push_back((data.X_WF[model.foot(s).sole] * Eigen::Vector3d(c.x(), c.y(), 0.0)).head<2>());
    }
  }
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  std::size_t start = 0;
  for (std::size_t i = 1; i < corners.size(); ++i) {
    if (corners[i].x() < corners[start].x()) start = i;
  }
  std::vector<Eigen::Vector2d> hull;
  std::size_t at = start;
  do {
    hull.push_back(corners[at]);
    std::size_t next = (at + 1) % corners.size();
    for (std::size_t i = 0; i < corners.size(); ++i) {
      if (cross(corners[next] - corners[at], corners[i] - corners[at]) < 0.0) next = i;
    }
    at = next;
  } while (at != start && hull.size() <= corners.size());
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.norm() == 0.0) continue;
    depth = std::min(depth, cross(e, p - hull[i]) / e.norm());  // left of a counter-clockwise edge is inside
  }
  return depth;
}

// Both soles on the floor (within 1 mm) at every configuration, the
// goal's centre of mass at least the study's margin (less the planner's
// 1 mm allowance) inside the soles' polygon, and the least depth over the
// motion as result.json says. With `whole_motion`, every configuration's
// centre of mass inside the polygon too (the gradient backend repairs a
// trace or drag step its balance penalty left short; the ceres backend does
// not yet: docs/plugins.md, "Balance").
void expectStandingBalanced(const ManikinModel& model, const Study& study, const std::vector<Eigen::VectorXd>& motion,
                            const json& result, bool whole_motion) {
  KinematicsData data(model);
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < motion.size(); ++k) {
    forwardKinematics(model, data, motion[k]);
    updateFrames(model, data);
    for (Side s : {Side::kRight, Side::kLeft}) {
      EXPECT_LE(std::abs(data.X_WF[model.foot(s).sole].translation().z()), 1.0) << "a sole off the floor at " << k;
    }
    const double depth = depthInSoles(model, data, centreOfMassFromLinks(model, data).head<2>());
    least = std::min(least, depth);
    if (whole_motion) {
      EXPECT_GE(depth, 0.0) << "the centre of mass outside the soles' polygon at " << k;
    }
  }
  EXPECT_NEAR(result["balance"]["least_margin_mm"].get<double>(), least, 1e-6);
  const Eigen::Vector3d com = centreOfMassFromLinks(model, data);  // the goal, the last configuration
  const double depth = depthInSoles(model, data, com.head<2>());
  EXPECT_GE(depth, study.manikin.balance_margin_mm - 1.0);
  ASSERT_TRUE(result.contains("balance"));
  EXPECT_TRUE(result["balance"]["balanced"].get<bool>());
  EXPECT_NEAR(result["balance"]["com"][0].get<double>(), com.x(), 1e-6);
  EXPECT_NEAR(result["balance"]["com"][1].get<double>(), com.y(), 1e-6);
  EXPECT_NEAR(result["balance"]["margin_mm"].get<double>(), depth, 1e-6);
}

void expectValidMotion(const fs::path& study_file, const StudyOutput& run) {
  const Study study = loadStudy(study_file);
  const auto model = buildDefaultManikin(study.manikin.stature_mm.value_or(1755.0));
  auto scene = std::make_shared<SceneGeometry>(study.scene);
  auto world = registry().createCollision(
      "fcl", CollisionSetup{scene, std::shared_ptr<const BodyGeometry>(model, &model->body)}, {});
  ASSERT_GE(run.rows.size(), 2u);
  const Side side = run.result["hand"] == "left" ? Side::kLeft : Side::kRight;

  // Joint limits, at every configuration.
  std::vector<Eigen::VectorXd> motion;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    motion.push_back(configuration(*model, run, k));
    for (int i = 0; i < model->dof(); ++i) {
      EXPECT_GE(motion.back()[i], model->links[i].lower - 1e-6) << model->links[i].joint_name << " at " << k;
      EXPECT_LE(motion.back()[i], model->links[i].upper + 1e-6) << model->links[i].joint_name << " at " << k;
    }
  }
  // Free of obstacles and of self-contact at each configuration and at states
  // between them, the joints interpolated in steps of at most 0.05 degree or 0.5 mm.
  for (std::size_t k = 0; k < motion.size(); ++k) {
    ASSERT_GT(signedDistance(*model, *world, motion[k]), 0.0) << "configuration " << k;
    ASSERT_GT(selfDistance(*model, *world, motion[k], side), kSelfContactMm) << "self-contact at configuration " << k;
    if (k == 0) continue;
    const Eigen::VectorXd dq = motion[k] - motion[k - 1];
    double steps = 1.0;
    for (int i = 0; i < model->dof(); ++i) {
      const double res = model->links[i].type == JointType::kRevolute ? 0.05 * std::numbers::pi / 180.0 : 0.5;
      steps = std::max(steps, std::ceil(std::abs(dq[i]) / res));
    }
    for (int s = 1; s < steps; ++s) {
      const Eigen::VectorXd q = motion[k - 1] + (s / steps) * dq;
      ASSERT_GT(signedDistance(*model, *world, q), 0.0) << "between configurations " << k - 1 << " and " << k;
      ASSERT_GT(selfDistance(*model, *world, q, side), kSelfContactMm)
          << "self-contact between configurations " << k - 1 << " and " << k;
    }
  }
  // The final fingertip (recomputed by forward kinematics) inside the gap box.
  KinematicsData data(*model);
  forwardKinematics(*model, data, motion.back());
  updateFrames(*model, data);
  const Eigen::Vector3d tip = data.X_WF[model->hand(side).end_effector].translation();
  ASSERT_TRUE(study.task.gap.has_value());
  const GapRegion& gap = *study.task.gap;
  const Eigen::Vector3d r = gap.rpy_deg * std::numbers::pi / 180.0;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d local = R.transpose() * (tip - gap.center_mm);
  for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(local[a]), 0.5 * gap.size_mm[a]) << "axis " << a;
  expectStandingBalanced(*model, study, motion, run.result, run.result["stack"]["ik"]["name"] == "gradient");
  // RULA and REBA of the goal, as the goal configuration read back gives them.
  const json& ergonomics = run.result["ergonomics"];
  ASSERT_TRUE(ergonomics["available"].get<bool>());
  const ErgonomicAssessment assessed = assessErgonomics(*model, motion.back(), side);
  EXPECT_EQ(ergonomics["rula"]["grand"].get<int>(), assessed.rula.grand);
  EXPECT_EQ(ergonomics["reba"]["score"].get<int>(), assessed.reba.reba);
  EXPECT_GE(assessed.rula.grand, 1);
  EXPECT_LE(assessed.rula.grand, 7);
  // The csv's fingertip columns agree with forward kinematics.
  const auto& last = run.rows.back();
  EXPECT_NEAR((Eigen::Vector3d(last[model->dof() + 1], last[model->dof() + 2], last[model->dof() + 3]) - tip).norm(),
              0.0, 1e-3);
}

// Every shipped study on every stack of collision and IK backends (the planner
// is ompl throughout): each must plan a valid motion at the reduced parameters.
struct StudyOnStack {
  std::string study, collision, ik;
};

void PrintTo(const StudyOnStack& p, std::ostream* os) {
  *os << p.study << " on " << p.collision << "/" << p.ik << "/ompl";
}

std::vector<StudyOnStack> everyStudyOnEveryStack() {
  std::vector<StudyOnStack> out;
  for (const char* study : {"engine_bay_pipes", "compression_fitting", "headlight_bulb"}) {
    for (const char* collision : {"fcl", "ode"}) {
      for (const char* ik : {"ceres", "gradient"}) out.push_back({study, collision, ik});
    }
  }
  return out;
}

class ShippedStudy : public ::testing::TestWithParam<StudyOnStack> {};

TEST_P(ShippedStudy, PlansAValidMotionIntoTheGap) {
  const StudyOnStack& p = GetParam();
  const fs::path file = kSource / "configs" / "studies" / (p.study + ".yaml");
  auto overrides = kReduced;
  overrides.push_back("stack.collision.plugin=" + p.collision);
  overrides.push_back("stack.ik.plugin=" + p.ik);
  const StudyOutput run = runStudyFile(file, overrides, p.study + "-" + p.collision + "-" + p.ik);
  ASSERT_EQ(run.result["status"], "success") << run.result.value("reason", "");
  EXPECT_EQ(run.outcome.status, RunStatus::kSuccess);
  EXPECT_TRUE(run.result["success"].get<bool>());
  EXPECT_TRUE(run.result["inside_gap"].get<bool>());
  EXPECT_GT(run.result["min_signed_distance"].get<double>(), 0.0);
  EXPECT_EQ(run.result["stack"]["collision"]["name"], p.collision);
  EXPECT_EQ(run.result["stack"]["ik"]["name"], p.ik);
  expectValidMotion(file, run);
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedStudy, ::testing::ValuesIn(everyStudyOnEveryStack()),
                         [](const ::testing::TestParamInfo<StudyOnStack>& info) {
                           return info.param.study + "_" + info.param.collision + "_" + info.param.ik;
                         });

TEST(StudyRun, SameSeedSameResultWhateverTheThreadCount) {
  const fs::path file = kSource / "configs" / "studies" / "engine_bay_pipes.yaml";
  auto one = kReduced;
  one.back() = "parameters.threads=1";
  const StudyOutput a = runStudyFile(file, one, "threads1");
  const StudyOutput b = runStudyFile(file, kReduced, "threads2");
  const StudyOutput c = runStudyFile(file, kReduced, "threads2-again");
  EXPECT_EQ(a.csv, b.csv);
  EXPECT_EQ(b.csv, c.csv);
  EXPECT_EQ(a.result["angles"], b.result["angles"]);
  EXPECT_EQ(a.result["best_theta"], b.result["best_theta"]);
}

// hand: auto keeps, of two successful hands, the goal posture with the
// better ergonomic score (RULA, then REBA), not the deeper insertion: the
// engine bay's goal lies on the manikin's right (y = -200 mm), which the left
// hand reaches across the body.
TEST(StudyRun, HandAutoKeepsTheHandWithTheBetterErgonomicScore) {
  std::vector<std::string> overrides = kReduced;
  overrides.push_back("task.hand=auto");
  const StudyOutput run =
      runStudyFile(kSource / "configs" / "studies" / "engine_bay_pipes.yaml", overrides, "engine_bay_auto");
  ASSERT_EQ(run.result["status"], "success");
  EXPECT_EQ(run.result["hand"], "right");
  const json& hands = run.result["hands"];
  ASSERT_TRUE(hands.contains("left") && hands.contains("right"));
  if (hands["left"]["status"] == "success") {
    const auto score = [](const json& h) {
      return std::make_pair(h["ergonomics"]["rula"]["grand"].get<int>(), h["ergonomics"]["reba"]["score"].get<int>());
    };
    EXPECT_LE(score(hands["right"]), score(hands["left"]));
  }
}

TEST(StudyRun, SlotNarrowerThanAFingerHasNoPlan) {
  const StudyOutput run =
      runStudyFile(kSource / "tests" / "data" / "planner" / "narrow_slot.yaml", kReduced, "narrow_slot");
  EXPECT_EQ(run.outcome.status, RunStatus::kNoPlan);
  EXPECT_EQ(run.result["status"], "no_plan");
  EXPECT_FALSE(run.result["success"].get<bool>());
  EXPECT_FALSE(run.result.value("reason", "").empty());
}

TEST(StudyRun, AGoalInTheOpenWithoutAGapIsReached) {
  // tests/data/planner/goal_in_the_open.yaml says why it must succeed.
  const StudyOutput run =
      runStudyFile(kSource / "tests" / "data" / "planner" / "goal_in_the_open.yaml", {}, "goal_in_the_open");
  ASSERT_EQ(run.result["status"], "success") << run.result.value("reason", "");
  EXPECT_EQ(run.outcome.status, RunStatus::kSuccess);
  const auto tip = run.result["end_effector_final"].get<std::vector<double>>();
  ASSERT_EQ(tip.size(), 3u);
  EXPECT_LT(std::hypot(tip[0] - 600.0, tip[1] + 150.0, tip[2] - 900.0), 1.0) << "the fingertip is at the goal";
  EXPECT_LT(run.result["insertion_depth"].get<double>(), 20.0) << "the goal lies nearer p_T than the 20 mm rule";
  EXPECT_FALSE(run.result.contains("inside_gap")) << "no task.gap";
}

TEST(StudyRun, GoalBeyondTheHandsReachHasNoPlanSayingByHowMuch) {
  // 2.5 m in front of the manikin: farther than the arm, the spine and a lean
  // over the locked foot together (about 1.8 m from the shoulder).
  auto overrides = kReduced;
  overrides.push_back("task.goal=[2500, -200, 1000]");
  overrides.push_back("task.gap={center: [2500, -200, 1000], size: [20, 20, 20]}");
  const StudyOutput run =
      runStudyFile(kSource / "configs" / "studies" / "engine_bay_pipes.yaml", overrides, "out_of_reach");
  EXPECT_EQ(run.outcome.status, RunStatus::kNoPlan);
  EXPECT_EQ(run.result["status"], "no_plan");
  const std::string reason = run.result.value("reason", "");
  EXPECT_NE(reason.find("mm beyond the right hand's reach"), std::string::npos) << reason;
  const json& reach = run.result["sphere_path"]["reach_bound"];
  EXPECT_FALSE(reach["goal_inside"].get<bool>());
  const Eigen::Vector3d center(reach["center"][0].get<double>(), reach["center"][1].get<double>(),
                               reach["center"][2].get<double>());
  const double beyond = (Eigen::Vector3d(2500, -200, 1000) - center).norm() - reach["radius"].get<double>();
  ASSERT_GT(beyond, 0.0);
  EXPECT_NE(reason.find(std::to_string(static_cast<int>(std::lround(beyond))) + " mm beyond"), std::string::npos)
      << reason << " (expected " << beyond << " mm)";
  // The reach is the arm, the spine and the lean, and the arm is about 0.43 H plus the clavicle.
  EXPECT_NEAR(reach["radius"].get<double>(),
              reach["arm"].get<double>() + reach["trunk"].get<double>() + reach["lean"].get<double>(), 1e-6);
  EXPECT_GT(reach["arm"].get<double>(), 700.0);
  EXPECT_LT(reach["arm"].get<double>(), 1000.0);
}

TEST(StudyRun, RollRangeBeyondTheWristRotationLimitsIsBadInput) {
  const Study study =
      loadStudy(kSource / "configs" / "studies" / "engine_bay_pipes.yaml", {"parameters.theta_min=-120"});
  try {
    validateStudy(study, registry());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("parameters.theta_min"), std::string::npos) << what;
    EXPECT_NE(what.find("JointRightWristRotation"), std::string::npos) << what;
    EXPECT_NE(what.find("-120"), std::string::npos) << what;
  }
}

TEST(StudyRun, GoalInsideAnObstacleIsBadInputNamingIt) {
  const fs::path file = kSource / "tests" / "data" / "planner" / "goal_in_obstacle.yaml";
  try {
    const Study study = loadStudy(file);
    validateStudy(study, registry());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal_in_obstacle.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("task.goal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacle '"), std::string::npos) << e.what();
  }
}

// The floor (scene.floor, on unless the study says false) is the plane the
// soles stand on: a goal below it is bad input naming task.goal; without the
// floor the same study is valid.
TEST(StudyRun, GoalBelowTheFloorIsBadInput) {
  const fs::path file = kSource / "tests" / "data" / "planner" / "goal_in_obstacle.yaml";
  try {
    validateStudy(loadStudy(file, {"task.goal=[300, -180, -30]"}), registry());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task.goal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("above the floor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got z = -30"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(validateStudy(loadStudy(file, {"task.goal=[300, -180, -30]", "scene.floor=false"}), registry()));
}

TEST(StudyRun, StartInCollisionIsBadInput) {
  const fs::path file = kSource / "tests" / "data" / "planner" / "start_in_collision.yaml";
  const Study study = loadStudy(file);
  EXPECT_THROW(validateStudy(study, registry()), InputError);
}

}  // namespace
}  // namespace narrowgap
