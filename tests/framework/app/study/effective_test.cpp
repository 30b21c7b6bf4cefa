// effectiveStudyYaml: every default filled in, in the contract's keys and
// units, and read back by loadStudy into the same study.
#include <gtest/gtest.h>

#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::kData;
using test::kStudies;

std::filesystem::path sameFile(const std::filesystem::path& p) { return std::filesystem::weakly_canonical(p); }

void expectSameShape(const Obstacle& a, const Obstacle& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.shape.type, b.shape.type) << a.name;
  EXPECT_EQ(a.shape.radius_mm, b.shape.radius_mm) << a.name;
  EXPECT_EQ(a.shape.length_mm, b.shape.length_mm) << a.name;
  EXPECT_EQ(a.shape.size_mm, b.shape.size_mm) << a.name;
  EXPECT_TRUE(a.X_WO.translation().isApprox(b.X_WO.translation(), 1e-12)) << a.name;
  EXPECT_TRUE(a.X_WO.linear().isApprox(b.X_WO.linear(), 1e-9)) << a.name;
  ASSERT_EQ(a.shape.mesh == nullptr, b.shape.mesh == nullptr) << a.name;
  if (a.shape.mesh) {
    ASSERT_EQ(a.shape.mesh->vertices_mm.size(), b.shape.mesh->vertices_mm.size());
    for (std::size_t i = 0; i < a.shape.mesh->vertices_mm.size(); ++i) {
      EXPECT_TRUE(a.shape.mesh->vertices_mm[i].isApprox(b.shape.mesh->vertices_mm[i]));
    }
    EXPECT_EQ(a.shape.mesh->triangles, b.shape.mesh->triangles);
  }
}

void expectSameEntry(const StackEntry& a, const StackEntry& b) {
  EXPECT_EQ(a.plugin, b.plugin);
  ASSERT_EQ(a.options.values().size(), b.options.values().size()) << a.plugin;
  for (const auto& [key, value] : a.options.values()) EXPECT_EQ(value.text, b.options.values().at(key).text) << key;
}

void expectSameStudy(const Study& a, const Study& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.scene.obstacles.size(), b.scene.obstacles.size());
  for (std::size_t i = 0; i < a.scene.obstacles.size(); ++i)
    expectSameShape(a.scene.obstacles[i], b.scene.obstacles[i]);
  for (const auto& [name, source] : a.mesh_sources) {
    EXPECT_EQ(sameFile(source.file), sameFile(b.mesh_sources.at(name).file));
    EXPECT_EQ(source.scale, b.mesh_sources.at(name).scale);
  }

  EXPECT_EQ(a.manikin.model_file.empty(), b.manikin.model_file.empty());
  if (!a.manikin.model_file.empty()) {
    EXPECT_EQ(sameFile(a.manikin.model_file), sameFile(b.manikin.model_file));
  }
  EXPECT_EQ(a.manikin.stature_mm.value_or(1755.0), b.manikin.stature_mm.value_or(1755.0));
  EXPECT_EQ(a.manikin.position_mm, b.manikin.position_mm);
  EXPECT_EQ(a.manikin.yaw_deg, b.manikin.yaw_deg);
  EXPECT_EQ(a.manikin.posture, b.manikin.posture);
  EXPECT_EQ(a.manikin.joints_deg, b.manikin.joints_deg);
  EXPECT_EQ(a.manikin.foot_lock, b.manikin.foot_lock);
  EXPECT_EQ(a.manikin.balance_margin_mm, b.manikin.balance_margin_mm);
  EXPECT_EQ(a.manikin.slide_radius_mm, b.manikin.slide_radius_mm);
  EXPECT_EQ(a.floor, b.floor);

  EXPECT_EQ(a.task.hand, b.task.hand);
  EXPECT_EQ(a.task.goal_mm, b.task.goal_mm);
  EXPECT_EQ(a.task.start_mm, b.task.start_mm);
  ASSERT_EQ(a.task.gap.has_value(), b.task.gap.has_value());
  if (a.task.gap) {
    EXPECT_EQ(a.task.gap->center_mm, b.task.gap->center_mm);
    EXPECT_EQ(a.task.gap->size_mm, b.task.gap->size_mm);
    EXPECT_EQ(a.task.gap->rpy_deg, b.task.gap->rpy_deg);
  }

  expectSameEntry(a.stack.collision, b.stack.collision);
  expectSameEntry(a.stack.ik, b.stack.ik);
  expectSameEntry(a.stack.planner, b.stack.planner);

  const StudyParameters& p = a.parameters;
  const StudyParameters& q = b.parameters;
  EXPECT_EQ(p.theta_min_deg, q.theta_min_deg);
  EXPECT_EQ(p.theta_max_deg, q.theta_max_deg);
  EXPECT_EQ(p.theta_step_deg, q.theta_step_deg);
  EXPECT_EQ(p.n1, q.n1);
  EXPECT_EQ(p.n2, q.n2);
  EXPECT_EQ(p.sigma_mm, q.sigma_mm);
  EXPECT_EQ(p.sphere_diameter_mm, q.sphere_diameter_mm);
  EXPECT_EQ(p.preferred_clearance_mm, q.preferred_clearance_mm);
  EXPECT_EQ(p.waypoint_spacing_mm, q.waypoint_spacing_mm);
  EXPECT_EQ(p.insertion_steps, q.insertion_steps);
  EXPECT_EQ(p.eta, q.eta);
  EXPECT_EQ(p.d_star_mm, q.d_star_mm);
  EXPECT_EQ(p.seed, q.seed);
  EXPECT_EQ(p.threads, q.threads);
  EXPECT_EQ(p.top_n, q.top_n);
  EXPECT_EQ(a.output_dir, b.output_dir);
  EXPECT_EQ(a.display.triangles, b.display.triangles);
  EXPECT_EQ(a.display.full_resolution_radius_mm, b.display.full_resolution_radius_mm);
}

// Writes the effective study in a folder elsewhere (as next to results) and reads it back.
Study roundTrip(const Study& study, std::string* text) {
  *text = effectiveStudyYaml(study);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "narrowgap_effective" / study.name;
  std::filesystem::create_directories(dir);
  const auto file = dir / "study.effective.yaml";
  std::ofstream(file) << *text;
  return loadStudy(file);
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, ReadsBackTheSameStudy) {
  const Study original = loadStudy(kStudies / GetParam());
  std::string first;
  const Study back = roundTrip(original, &first);
  expectSameStudy(original, back);
  std::string second;
  roundTrip(back, &second);
  EXPECT_EQ(first, second) << "the effective study is a fixed point";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, RoundTrip,
                         ::testing::Values("full.yaml", "minimal.yaml", "include.yaml", "manikin_file.yaml"),
                         [](const auto& info) { return info.param.substr(0, info.param.find('.')); });

TEST(EffectiveStudy, RoundTripWithOverridesAndOddStrings) {
  const Study original =
      loadStudy(kStudies / "full.yaml", {"description=\"yes: a colon, # and a hash\"", "study=\"123\"",
                                         "stack.planner.options.label=\"~\"", "manikin.yaw=-0.1"});
  std::string text;
  const Study back = roundTrip(original, &text);
  expectSameStudy(original, back);
  EXPECT_EQ(back.description, "yes: a colon, # and a hash");
  EXPECT_EQ(back.name, "123");
}

TEST(EffectiveStudy, FillsEveryDefaultInContractUnits) {
  const std::string text = effectiveStudyYaml(loadStudy(kStudies / "minimal.yaml"));
  for (const char* expected : {"model: default",
                               "stature: 1755",
                               "position: [0, 0]",
                               "yaw: 0",
                               "posture: standing",
                               "foot_lock: right",
                               "hand: right",
                               "plugin: fcl",
                               "plugin: ceres",
                               "plugin: ompl",
                               "theta_min: -90",
                               "theta_max: 90",
                               "theta_step: 5",
                               "n1: 10",
                               "n2: 100",
                               "sigma: 10",
                               "sphere_diameter: 10",
                               "preferred_clearance: 15",
                               "waypoint_spacing: 10",
                               "insertion_steps: 20",
                               "repulsive: {eta: 1, d_star: 20}",
                               "seed: 1",
                               "threads: 0",
                               "top_n: 3",
                               "name: \"obstacle_0\"",
                               "size: [100, 100, 100]",
                               "rpy: [0, 0, 0]"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " not in:\n" << text;
  }
  // The output section holds the drawing's defaults, but no folder unless one was given.
  EXPECT_NE(text.find("scene_triangles: 150000"), std::string::npos) << text;
  EXPECT_NE(text.find("full_resolution_radius: 150"), std::string::npos) << text;
  EXPECT_EQ(text.find("dir:"), std::string::npos) << "no output folder unless one was given";
  EXPECT_EQ(text.find("start:"), std::string::npos) << "the start defaults to the initial fingertip, computed later";
}

TEST(EffectiveStudy, DegreesBackFromTheRotation) {
  const std::string text = effectiveStudyYaml(loadStudy(kStudies / "full.yaml"));
  EXPECT_NE(text.find("rpy: [0, 90, 0]"), std::string::npos) << text;
  EXPECT_NE(text.find("rpy: [10, 20, 30]"), std::string::npos) << text;
  EXPECT_NE(text.find((kData / "meshes/cube_ascii.stl").string()), std::string::npos) << "mesh paths made absolute";
}

}  // namespace
}  // namespace narrowgap
