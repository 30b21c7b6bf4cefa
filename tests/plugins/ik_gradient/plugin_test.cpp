// The built plugin library as the host sees it: its descriptor, its factory,
// and bad options turned into bad input.
#include <gtest/gtest.h>

#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/error.h"
#include "narrowgap/plugin/registry.h"
#include "test_manikin.h"

namespace narrowgap::ik_gradient {
namespace {

class GradientIkPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_.load(NARROWGAP_IK_GRADIENT_PLUGIN);
    ASSERT_TRUE(registry_.refused().empty()) << registry_.refused().front().reason;
    setup_.model = testing::buildTestManikin();
  }
  PluginRegistry registry_;
  IkSetup setup_;
};

TEST_F(GradientIkPlugin, DescriptorNamesTheBackend) {
  const LoadedPlugin* plugin = registry_.find(PluginKind::kIk, "gradient");
  ASSERT_NE(plugin, nullptr);
  EXPECT_EQ(plugin->descriptor->api_major, static_cast<std::uint32_t>(NARROWGAP_API_VERSION_MAJOR));
  EXPECT_EQ(plugin->descriptor->api_minor, static_cast<std::uint32_t>(NARROWGAP_API_VERSION_MINOR));
  EXPECT_EQ(plugin->summary, "Damped least squares with null-space objectives (Eigen)");
  EXPECT_FALSE(plugin->version.empty());
  EXPECT_NE(plugin->descriptor->create_ik, nullptr);
}

TEST_F(GradientIkPlugin, CreatesASolverThatSolves) {
  PluginOptions options;
  options.set("max_iterations", "40");
  options.set("null_space_gain", "0.8");
  const auto solver = registry_.createIk("gradient", setup_, options);
  ASSERT_TRUE(solver);
  const IkCapabilities caps = solver->capabilities();
  EXPECT_TRUE(caps.orientation_targets && caps.vertical_axis_free && caps.balance && caps.obstacle_avoidance &&
              caps.self_collision_avoidance);
  const ManikinModel& model = *setup_.model;
  const Eigen::VectorXd home = testing::testStandingConfiguration(model);
  IkProblem p = conformance::reachProblem(model, conformance::kinematicsAt(model, home), Side::kRight,
                                          FrameTarget::Orientation::kNone, testing::rightArmFreeJoints(model));
  p.targets[0].p_W += Eigen::Vector3d(200.0, 0.0, 150.0);
  Eigen::VectorXd q = home;
  EXPECT_TRUE(solver->solve(p, q).converged());
  const auto copy = solver->clone();
  Eigen::VectorXd q2 = home;
  EXPECT_TRUE(copy->solve(p, q2).converged());
}

TEST_F(GradientIkPlugin, BadOptionsAreBadInput) {
  PluginOptions unknown;
  unknown.set("iterations", "10", {"study.yaml", 7});
  EXPECT_THROW(registry_.createIk("gradient", setup_, unknown), InputError);
  PluginOptions range;
  range.set("damping", "-1", {"study.yaml", 8});
  EXPECT_THROW(registry_.createIk("gradient", setup_, range), InputError);
}

}  // namespace
}  // namespace narrowgap::ik_gradient
