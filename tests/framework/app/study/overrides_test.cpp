// --set KEY=VALUE: values spliced into the study before validation, checked
// like values written in the file, their messages naming "--set KEY".
#include <gtest/gtest.h>

#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::expectError;
using test::kData;
using test::kStudies;
using test::loadError;

const std::filesystem::path kMinimal = kStudies / "minimal.yaml";
const std::filesystem::path kFull = kStudies / "full.yaml";

TEST(Overrides, ScalarParameters) {
  const Study s =
      loadStudy(kFull, {"parameters.threads=3", "parameters.theta_step=10", "parameters.repulsive.d_star=5"});
  EXPECT_EQ(s.parameters.threads, 3);
  EXPECT_EQ(s.parameters.theta_step_deg, 10.0);
  EXPECT_EQ(s.parameters.d_star_mm, 5.0);
  EXPECT_EQ(s.parameters.eta, 0.5) << "the rest of the map is kept";
  EXPECT_EQ(s.where("parameters.threads").str(), "--set parameters.threads");
}

TEST(Overrides, CreatesMissingMaps) {
  const Study s =
      loadStudy(kMinimal, {"stack.collision.plugin=ode", "parameters.threads=1", "manikin.joints.JointRightElbow=45"});
  EXPECT_EQ(s.stack.collision.plugin, "ode");
  EXPECT_EQ(s.stack.collision.where.str(), "--set stack.collision.plugin");
  EXPECT_EQ(s.stack.ik.plugin, "ceres");
  EXPECT_EQ(s.parameters.threads, 1);
  EXPECT_EQ(s.manikin.joints_deg.at("JointRightElbow"), 45.0);
  EXPECT_EQ(s.where("manikin.joints.JointRightElbow").str(), "--set manikin.joints.JointRightElbow");
}

TEST(Overrides, PluginOnAMapEntryKeepsItsOptions) {
  const Study s = loadStudy(kFull, {"stack.collision.plugin=fcl"});
  EXPECT_EQ(s.stack.collision.plugin, "fcl");
  EXPECT_EQ(s.stack.collision.options.values().at("margin").text, "0.5");
}

TEST(Overrides, OptionsOfABareStackEntry) {
  // full.yaml writes `ik: gradient`; an option set on it turns it into {plugin: gradient, options: {...}}.
  const Study s = loadStudy(kFull, {"stack.ik.options.max_iterations=50"});
  EXPECT_EQ(s.stack.ik.plugin, "gradient");
  EXPECT_EQ(s.stack.ik.options.get<int>("max_iterations", 0), 50);
  EXPECT_EQ(s.stack.ik.options.values().at("max_iterations").where.str(), "--set stack.ik.options.max_iterations");
}

TEST(Overrides, PlannerOptionAndWholeValues) {
  const Study s = loadStudy(kMinimal, {"stack.planner.options.time_limit=1", "task.goal=[1,2,3]",
                                       "task.gap={center: [0, 0, 0], size: [1, 2, 3]}", "description=hello world"});
  EXPECT_EQ(s.stack.planner.options.values().at("time_limit").text, "1");
  EXPECT_TRUE(s.task.goal_mm.isApprox(Eigen::Vector3d(1, 2, 3)));
  ASSERT_TRUE(s.task.gap.has_value());
  EXPECT_TRUE(s.task.gap->size_mm.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(s.description, "hello world");
}

TEST(Overrides, LaterOverridesWin) {
  EXPECT_EQ(loadStudy(kMinimal, {"parameters.seed=5", "parameters.seed=9"}).parameters.seed, 9u);
}

TEST(Overrides, ObstacleByIndexInlineAndIncluded) {
  EXPECT_EQ(loadStudy(kFull, {"scene.obstacles.0.radius=25"}).scene.obstacles[0].shape.radius_mm, 25.0);
  const Study included = loadStudy(kStudies / "include.yaml", {"scene.obstacles.1.radius=12"});
  EXPECT_EQ(included.scene.obstacles[1].shape.radius_mm, 12.0);
  EXPECT_EQ(included.scene.obstacles[0].shape.radius_mm, 20.0);
}

TEST(Overrides, AppendsAnObstacle) {
  const Study s = loadStudy(kMinimal, {"scene.obstacles.1={name: extra, shape: sphere, radius: 3}"});
  ASSERT_EQ(s.scene.obstacles.size(), 2u);
  EXPECT_EQ(s.scene.obstacles[1].name, "extra");
}

TEST(Overrides, SceneFileRelativeToTheStudyFile) {
  const Study s = loadStudy(kStudies / "include.yaml", {"scene.file=../scenes/small_box.yaml"});
  EXPECT_EQ(s.scene_file, kData / "scenes/small_box.yaml");
  ASSERT_EQ(s.scene.obstacles.size(), 1u);
  EXPECT_EQ(s.scene.obstacles[0].name, "small_box");
  // And a whole scene include replacing an inline scene, with an obstacle override applied after it.
  const Study t =
      loadStudy(kMinimal, {"scene.obstacles.0.size=[20, 20, 20]", "scene={file: ../scenes/small_box.yaml}"});
  EXPECT_TRUE(t.scene.obstacles[0].shape.size_mm.isApprox(Eigen::Vector3d(20, 20, 20)));
  EXPECT_EQ(t.scene.obstacles[0].name, "small_box");
}

TEST(Overrides, MeshPathRelativeToTheStudyFile) {
  const Study s = loadStudy(kMinimal, {"scene.obstacles.0={shape: mesh, file: ../meshes/cube.ply}"});
  EXPECT_EQ(s.mesh_sources.at("obstacle_0").file, kData / "meshes/cube.ply");
}

TEST(OverrideErrors, UnknownKeyWithSuggestion) {
  expectError(loadError(kMinimal, {"parameters.thetastep=3"}), "--set parameters.thetastep", 0, "parameters.thetastep",
              "unknown key; did you mean theta_step?");
  expectError(loadError(kMinimal, {"paramters.seed=3"}), "--set paramters.seed", 0, "paramters",
              "unknown key; did you mean parameters?");
  expectError(loadError(kMinimal, {"stack.colision.plugin=ode"}), "--set stack.colision.plugin", 0, "stack.colision",
              "did you mean collision?");
}

TEST(OverrideErrors, TypeAndRange) {
  expectError(loadError(kMinimal, {"parameters.threads=-1"}), "--set parameters.threads", 0, "parameters.threads",
              "expected an integer in [0, 1024], got -1");
  expectError(loadError(kMinimal, {"parameters.theta_step=abc"}), "--set parameters.theta_step", 0,
              "parameters.theta_step", "expected a number, got abc");
  expectError(loadError(kMinimal, {"task.goal=[1,2]"}), "--set task.goal", 0, "task.goal",
              "expected a point [x, y, z], got a list of 2");
  expectError(loadError(kMinimal, {"task.hand=both"}), "--set task.hand", 0, "task.hand",
              "expected one of right, left, auto");
  expectError(loadError(kMinimal, {"stack.planner.options.time_limit=[1]"}), "--set stack.planner.options.time_limit",
              0, "stack.planner.options.time_limit", "expected a scalar");
  // A value inside a map given by --set names that --set.
  expectError(loadError(kMinimal, {"parameters={theta_min: 50, theta_max: 40}"}), "--set parameters", 0,
              "parameters.theta_max", "expected theta_max >= theta_min (50), got 40");
}

TEST(OverrideErrors, MalformedArguments) {
  expectError(loadError(kMinimal, {"parameters.threads"}), "--set", 0, "",
              "expected KEY=VALUE, got \"parameters.threads\"");
  expectError(loadError(kMinimal, {"parameters..threads=1"}), "--set parameters..threads", 0, "parameters..threads",
              "got an empty part");
  expectError(loadError(kMinimal, {"=1"}), "--set", 0, "", "expected KEY=VALUE, got \"=1\"");
  expectError(loadError(kMinimal, {"task.goal=[1, 2"}), "--set task.goal", 0, "task.goal", "expected valid YAML");
}

TEST(OverrideErrors, PathsThroughScalarsAndLists) {
  expectError(loadError(kMinimal, {"study.x=1"}), "--set study.x", 0, "study",
              "expected a map or list to set x in, got minimal");
  expectError(loadError(kMinimal, {"task.goal.x=1"}), "--set task.goal.x", 0, "task.goal.x",
              "expected a list index in [0, 3], got x");
  expectError(loadError(kMinimal, {"scene.obstacles.5.radius=1"}), "--set scene.obstacles.5.radius", 0,
              "scene.obstacles.5", "expected a list index in [0, 1], got 5");
}

TEST(OverrideErrors, FileErrorsKeepTheirLines) {
  // An override elsewhere does not change where a file's own error is reported.
  const auto file =
      test::writeStudy("override_keeps_lines", "study: t\nscene:\n  obstacles: []\ntask:\n  goal: [1, 2]\n");
  expectError(loadError(file, {"parameters.threads=2"}), file.string(), 5, "task.goal", "expected a point [x, y, z]");
}

}  // namespace
}  // namespace narrowgap
