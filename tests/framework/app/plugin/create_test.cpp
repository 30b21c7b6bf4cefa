// create*(): instances from valid plugins; factory errors mapped to the host's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "narrowgap/error.h"
#include "plugin_test_support.h"

namespace narrowgap {
namespace {

using ::testing::HasSubstr;

class CreateTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.discover({test::fixtureDir()}); }

  CollisionSetup collisionSetup() const {
    return {std::make_shared<SceneGeometry>(), std::make_shared<BodyGeometry>()};
  }

  PluginRegistry registry_;
};

TEST_F(CreateTest, CreatesACollisionWorldWithItsOptions) {
  PluginOptions options;
  options.set("tolerance", "2.5");
  const auto world = registry_.createCollision("dummy", collisionSetup(), options);
  ASSERT_NE(world, nullptr);
  EXPECT_EQ(world->sphereDistance(Eigen::Vector3d::Zero(), 5.0), 2.5);
  EXPECT_NE(world->clone(), nullptr);
}

TEST_F(CreateTest, CreatesIkAndPlanner) {
  const auto ik = registry_.createIk("dummy", IkSetup{}, PluginOptions{});
  ASSERT_NE(ik, nullptr);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  EXPECT_TRUE(ik->solve(IkProblem{}, q).converged());

  const auto planner = registry_.createPlanner("dummy", PlannerSetup{}, PluginOptions{});
  ASSERT_NE(planner, nullptr);
  const auto world = registry_.createCollision("dummy", collisionSetup(), PluginOptions{});
  PathRequest request;
  request.goal_W = Eigen::Vector3d(3.0, 4.0, 0.0);
  const PathResult path = planner->plan(request, *world);
  EXPECT_TRUE(path.solved());
  EXPECT_DOUBLE_EQ(path.length_mm, 5.0);
}

TEST_F(CreateTest, BadOptionBecomesInputErrorAtTheOptionsPlace) {
  PluginOptions options;
  options.set("tolerance", "42", {"studies/gap.yaml", 31});
  try {
    registry_.createCollision("dummy", collisionSetup(), options);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "studies/gap.yaml");
    EXPECT_EQ(e.line(), 31);
    EXPECT_EQ(e.key(), "stack.collision.options.tolerance");
    EXPECT_THAT(e.what(), HasSubstr("studies/gap.yaml:31: stack.collision.options.tolerance: expected a value in"));
    EXPECT_THAT(e.what(), HasSubstr("got 42"));
  }
}

TEST_F(CreateTest, UnknownOptionBecomesInputError) {
  PluginOptions options;
  options.set("colour", "red", {"s.yaml", 3});
  try {
    registry_.createIk("dummy", IkSetup{}, options);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "stack.ik.options.colour");
    EXPECT_THAT(e.what(), HasSubstr("unknown option"));
  }
}

TEST_F(CreateTest, OtherFactoryFailureBecomesPluginErrorNamingThePluginAndItsFile) {
  PluginOptions options;
  options.set("explode", "true");
  try {
    registry_.createCollision("dummy", collisionSetup(), options);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    FAIL() << "a factory failure is not bad input: " << e.what();
  } catch (const PluginError& e) {
    EXPECT_EQ(e.plugin(), "dummy");
    EXPECT_THAT(e.what(), HasSubstr("plugin dummy failed: creating a collision instance"));
    EXPECT_THAT(e.what(), HasSubstr(test::fixtureFile("collision_dummy").string()));
    EXPECT_THAT(e.what(), HasSubstr("exploded on request"));
  }
}

TEST_F(CreateTest, UnknownNameIsInputError) {
  EXPECT_THROW(registry_.createPlanner("ompl-but-misspelt", PlannerSetup{}, PluginOptions{}), InputError);
}

}  // namespace
}  // namespace narrowgap
