// Valid studies: every key read into its field, the defaults, scene includes,
// path rules, and the locations kept for later messages.
#include <gtest/gtest.h>

#include "narrowgap/scene/mesh_io.h"
#include "narrowgap/scene/rpy.h"
#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::kData;
using test::kStudies;
using test::lineOf;

std::string at(const std::filesystem::path& file, const std::string& marker) {
  return file.string() + ":" + std::to_string(lineOf(file, marker));
}

TEST(LoadStudy, ReadsEveryKey) {
  const auto file = kStudies / "full.yaml";
  const Study s = loadStudy(file);
  EXPECT_EQ(s.name, "full_study");
  EXPECT_EQ(s.description, "every key written");
  EXPECT_EQ(s.file, file);
  EXPECT_TRUE(s.scene_file.empty());
  EXPECT_FALSE(s.floor);

  ASSERT_EQ(s.scene.obstacles.size(), 6u);
  const Obstacle& lower = s.scene.obstacles[0];
  EXPECT_EQ(lower.name, "lower_pipe");
  EXPECT_EQ(lower.shape.type, ShapeType::kCylinder);
  EXPECT_EQ(lower.shape.radius_mm, 20.0);
  EXPECT_EQ(lower.shape.length_mm, 600.0);
  EXPECT_TRUE(lower.X_WO.translation().isApprox(Eigen::Vector3d(600, 0, 950)));
  EXPECT_TRUE((lower.X_WO.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  const Obstacle& upper = s.scene.obstacles[1];
  EXPECT_EQ(upper.shape.type, ShapeType::kCapsule);
  EXPECT_EQ(upper.shape.radius_mm, 15.0);
  EXPECT_EQ(upper.shape.length_mm, 500.0);
  EXPECT_TRUE(upper.X_WO.linear().isApprox(rotationFromRpyDeg(Eigen::Vector3d(0, 90, 10))));
  const Obstacle& bracket = s.scene.obstacles[2];
  EXPECT_EQ(bracket.shape.type, ShapeType::kBox);
  EXPECT_TRUE(bracket.shape.size_mm.isApprox(Eigen::Vector3d(40, 200, 10)));
  EXPECT_TRUE(bracket.X_WO.linear().isIdentity());
  EXPECT_EQ(s.scene.obstacles[3].shape.type, ShapeType::kSphere);
  EXPECT_EQ(s.scene.obstacles[3].shape.radius_mm, 25.0);

  const Obstacle& bay = s.scene.obstacles[4];
  ASSERT_EQ(bay.shape.type, ShapeType::kMesh);
  ASSERT_TRUE(bay.shape.mesh);
  EXPECT_EQ(bay.shape.mesh->triangles.size(), 12u);
  // scale 2 on the 20 mm cube
  const Aabb local = shapeBounds(bay.shape, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(local.max_mm.isApprox(Eigen::Vector3d::Constant(20)));
  EXPECT_TRUE(bay.X_WO.linear().isApprox(rotationFromRpyDeg(Eigen::Vector3d(10, 20, 30))));
  EXPECT_EQ(s.mesh_sources.at("bay").file, kData / "meshes/cube_ascii.stl");
  EXPECT_EQ(s.mesh_sources.at("bay").scale, 2.0);
  EXPECT_EQ(s.scene.obstacles[5].shape.mesh, bay.shape.mesh) << "one file at one scale is loaded once";

  EXPECT_EQ(s.manikin.model, "default");
  EXPECT_TRUE(s.manikin.model_file.empty());
  EXPECT_EQ(s.manikin.stature_mm, 1650.0);
  EXPECT_TRUE(s.manikin.position_mm.isApprox(Eigen::Vector2d(100, -50)));
  EXPECT_EQ(s.manikin.yaw_deg, 15.0);
  EXPECT_EQ(s.manikin.posture, "standing");
  EXPECT_EQ(s.manikin.joints_deg,
            (std::map<std::string, double>{{"JointRightElbow", 30}, {"JointLeftShoulderFlexion", -10}}));
  EXPECT_EQ(s.manikin.foot_lock, "both");
  EXPECT_EQ(s.manikin.balance_margin_mm, 35.0);
  EXPECT_EQ(s.manikin.slide_radius_mm, 120.0);

  EXPECT_EQ(s.task.hand, "left");
  EXPECT_TRUE(s.task.goal_mm.isApprox(Eigen::Vector3d(640, 0, 976)));
  ASSERT_TRUE(s.task.start_mm.has_value());
  EXPECT_TRUE(s.task.start_mm->isApprox(Eigen::Vector3d(420, -150, 1000)));
  ASSERT_TRUE(s.task.gap.has_value());
  EXPECT_TRUE(s.task.gap->center_mm.isApprox(Eigen::Vector3d(640, 0, 976)));
  EXPECT_TRUE(s.task.gap->size_mm.isApprox(Eigen::Vector3d(60, 200, 18)));
  EXPECT_TRUE(s.task.gap->rpy_deg.isApprox(Eigen::Vector3d(0, 0, 5)));

  EXPECT_EQ(s.stack.collision.plugin, "ode");
  EXPECT_EQ(s.stack.collision.options.get<double>("margin", 0.0), 0.5);
  EXPECT_EQ(s.stack.ik.plugin, "gradient");
  EXPECT_TRUE(s.stack.ik.options.values().empty());
  EXPECT_EQ(s.stack.planner.plugin, "ompl");
  EXPECT_EQ(s.stack.planner.options.get<std::string>("algorithm", ""), "RRTConnect");
  EXPECT_EQ(s.stack.planner.options.get<double>("time_limit", 0.0), 1.5);
  EXPECT_TRUE(s.stack.planner.options.get<bool>("simplify", false));

  const StudyParameters& p = s.parameters;
  EXPECT_EQ(p.theta_min_deg, -60.0);
  EXPECT_EQ(p.theta_max_deg, 45.0);
  EXPECT_EQ(p.theta_step_deg, 7.5);
  EXPECT_EQ(p.n1, 5);
  EXPECT_EQ(p.n2, 50);
  EXPECT_EQ(p.sigma_mm, 4.0);
  EXPECT_EQ(p.sphere_diameter_mm, 8.0);
  EXPECT_EQ(p.preferred_clearance_mm, 12.0);
  EXPECT_EQ(p.waypoint_spacing_mm, 6.0);
  EXPECT_EQ(p.insertion_steps, 15);
  EXPECT_EQ(p.eta, 0.5);
  EXPECT_EQ(p.d_star_mm, 25.0);
  EXPECT_EQ(p.seed, 42u);
  EXPECT_EQ(p.threads, 1);
  EXPECT_EQ(p.top_n, 2);

  EXPECT_EQ(s.display.triangles, 50000);
  EXPECT_EQ(s.display.full_resolution_radius_mm, 80.0);
  ASSERT_TRUE(s.output_dir.has_value());
  EXPECT_EQ(*s.output_dir, std::filesystem::path("out/full_study"))
      << "relative to the current folder, kept as written";
}

TEST(LoadStudy, Defaults) {
  const Study s = loadStudy(kStudies / "minimal.yaml");
  ASSERT_EQ(s.scene.obstacles.size(), 1u);
  EXPECT_EQ(s.scene.obstacles[0].name, "obstacle_0");
  EXPECT_TRUE(s.description.empty());

  const ManikinSpec m;
  EXPECT_EQ(s.manikin.model, "default");
  EXPECT_FALSE(s.manikin.stature_mm.has_value());
  EXPECT_EQ(s.manikin.position_mm, m.position_mm);
  EXPECT_EQ(s.manikin.yaw_deg, 0.0);
  EXPECT_EQ(s.manikin.posture, "standing");
  EXPECT_TRUE(s.manikin.joints_deg.empty());
  EXPECT_EQ(s.manikin.foot_lock, "right");
  EXPECT_EQ(s.manikin.balance_margin_mm, 20.0);
  EXPECT_EQ(s.manikin.slide_radius_mm, 0.0);
  EXPECT_TRUE(s.floor);

  EXPECT_EQ(s.task.hand, "right");
  EXPECT_FALSE(s.task.start_mm.has_value());
  EXPECT_FALSE(s.task.gap.has_value());

  EXPECT_EQ(s.stack.collision.plugin, "fcl");
  EXPECT_EQ(s.stack.ik.plugin, "ceres");
  EXPECT_EQ(s.stack.planner.plugin, "ompl");
  EXPECT_EQ(s.stack.collision.where.str(), (kStudies / "minimal.yaml").string()) << "not written: the file alone";

  // The contract's defaults (STUDY_FORMAT.md), written out rather than taken from StudyParameters.
  const StudyParameters& p = s.parameters;
  EXPECT_EQ(p.theta_min_deg, -90.0);
  EXPECT_EQ(p.theta_max_deg, 90.0);
  EXPECT_EQ(p.theta_step_deg, 5.0);
  EXPECT_EQ(p.n1, 10);
  EXPECT_EQ(p.n2, 100);
  EXPECT_EQ(p.sigma_mm, 10.0);
  EXPECT_EQ(p.sphere_diameter_mm, 10.0);
  EXPECT_EQ(p.preferred_clearance_mm, 15.0);
  EXPECT_EQ(p.waypoint_spacing_mm, 10.0);
  EXPECT_EQ(p.insertion_steps, 20);
  EXPECT_EQ(p.eta, 1.0);
  EXPECT_EQ(p.d_star_mm, 20.0);
  EXPECT_EQ(p.seed, 1u);
  EXPECT_EQ(p.threads, 0);
  EXPECT_EQ(p.top_n, 3);
  EXPECT_FALSE(s.output_dir.has_value());
}

TEST(LoadStudy, EmptyObstacleListAndNullSections) {
  const auto file = test::writeStudy("null_sections",
                                     "study: t\nscene:\n  obstacles: []\nmanikin:\nstack:\nparameters:\n"
                                     "task:\n  goal: [1, 2, 3]\n");
  const Study s = loadStudy(file);
  EXPECT_TRUE(s.scene.obstacles.empty());
  EXPECT_EQ(s.parameters.n1, 10);
}

TEST(LoadStudy, SceneIncludeRelativeToTheStudyFile) {
  const auto file = kStudies / "include.yaml";
  const auto scene = kData / "scenes/pipes.yaml";
  const Study s = loadStudy(file);
  EXPECT_EQ(s.scene_file, scene);
  ASSERT_EQ(s.scene.obstacles.size(), 3u);
  EXPECT_EQ(s.scene.obstacles[1].name, "upper_pipe");
  EXPECT_TRUE(s.scene.obstacles[1].X_WO.translation().isApprox(Eigen::Vector3d(600, 0, 1002)));
  // The mesh path is relative to the scene file that names it.
  EXPECT_EQ(s.mesh_sources.at("bracket").file, kData / "meshes/cube_two_objects.obj");
  EXPECT_EQ(s.scene.obstacles[2].shape.mesh->triangles.size(), 12u);

  EXPECT_EQ(s.where("scene").str(), at(file, "scene:"));
  EXPECT_EQ(s.where("scene.file").str(), at(file, "scene:"));
  EXPECT_EQ(s.where("scene.obstacles.1").str(), at(scene, "name: upper_pipe"));
  EXPECT_EQ(s.where("scene.obstacles.1.pose.position").str(), at(scene, "position: [600, 0, 1002]"));
  EXPECT_EQ(s.where("scene.obstacles.7").str(), scene.string()) << "not written: the scene file alone";
  EXPECT_EQ(s.where("task.goal").str(), at(file, "goal:"));
  EXPECT_TRUE(s.floor) << "the scene file says nothing of the floor";
  EXPECT_FALSE(loadStudy(file, {"scene.floor=false"}).floor) << "--set over an included scene";
}

// scene.floor beside scene.file: the study's word, over what the scene file says.
TEST(LoadStudy, FloorBesideASceneFile) {
  test::writeStudy("floor_scene",
                   "floor: true\nobstacles:\n  - {name: block, shape: box, size: [10, 10, 10], "
                   "pose: {position: [500, 0, 900]}}\n");
  const auto study = test::writeStudy("floor_study",
                                      "study: s\nscene:\n  file: floor_scene.yaml\n  floor: false\ntask:\n"
                                      "  goal: [400, 0, 900]\n");
  const Study s = loadStudy(study);
  EXPECT_FALSE(s.floor);
  EXPECT_EQ(s.where("scene.floor").str(), at(study, "floor: false"));
  EXPECT_TRUE(loadStudy(test::writeStudy("floor_study_silent",
                                         "study: s\nscene:\n  file: floor_scene.yaml\ntask:\n"
                                         "  goal: [400, 0, 900]\n"))
                  .floor)
      << "the scene file's word";
}

TEST(LoadStudy, LocationsOfKeys) {
  const auto file = kStudies / "full.yaml";
  const Study s = loadStudy(file);
  EXPECT_EQ(s.where("task.goal").str(), at(file, "goal: [640"));
  EXPECT_EQ(s.where("scene.obstacles.2").str(), at(file, "name: bracket"));
  EXPECT_EQ(s.where("scene.obstacles.2.pose.position").str(), at(file, "pose: {position: [700"));
  EXPECT_EQ(s.where("stack.collision").str(), at(file, "collision: {plugin: ode"));
  EXPECT_EQ(s.where("manikin.joints.JointRightElbow").str(), at(file, "joints: {JointRightElbow"));
  EXPECT_EQ(s.where("task.no_such_key").str(), file.string());
  EXPECT_EQ(s.stack.collision.where.str(), at(file, "collision: {plugin: ode"));
  EXPECT_EQ(s.stack.ik.where.str(), at(file, "ik: gradient"));
  EXPECT_EQ(s.stack.planner.where.str(), at(file, "planner:"));
  EXPECT_EQ(s.stack.planner.options.values().at("time_limit").where.str(), at(file, "options: {algorithm: RRTConnect"));
  EXPECT_EQ(s.stack.collision.options.values().at("margin").text, "0.5");
}

TEST(LoadStudy, ManikinFileRelativeToTheStudyFile) {
  const Study s = loadStudy(kStudies / "manikin_file.yaml");
  EXPECT_EQ(s.manikin.model, "../manikins/stub_manikin.yaml");
  EXPECT_EQ(s.manikin.model_file, kData / "manikins/stub_manikin.yaml");
  EXPECT_FALSE(s.manikin.stature_mm.has_value());
}

TEST(LoadStudy, AbsoluteMeshPath) {
  const auto mesh = kData / "meshes/cube.ply";
  const auto file =
      test::writeStudy("absolute_mesh", "study: t\nscene:\n  obstacles:\n    - {shape: mesh, file: \"" + mesh.string() +
                                            "\", scale: 0.5}\ntask:\n  goal: [1, 2, 3]\n");
  const Study s = loadStudy(file);
  EXPECT_EQ(s.mesh_sources.at("obstacle_0").file, mesh);
  EXPECT_TRUE(shapeBounds(s.scene.obstacles[0].shape, Eigen::Isometry3d::Identity())
                  .max_mm.isApprox(Eigen::Vector3d::Constant(5)));
}

}  // namespace
}  // namespace narrowgap
