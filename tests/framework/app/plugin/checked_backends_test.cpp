// The checking wrappers around every instance the registry creates: a plugin
// that throws or returns a non-finite or out-of-contract result fails as
// PluginError "plugin NAME failed: ...", and a good one passes unchanged.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "plugin_test_support.h"

namespace narrowgap {
namespace {

using ::testing::HasSubstr;

class CheckedBackendsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_.discover({test::faultyDir(), test::fixtureDir()});
    scene_->obstacles.resize(2);
    body_->shapes.resize(3);
  }

  static PluginOptions fault(const std::string& what) {
    PluginOptions options;
    options.set("fault", what);
    return options;
  }
  std::unique_ptr<CollisionWorld> world(const std::string& what) const {
    return registry_.createCollision("faulty", CollisionSetup{scene_, body_}, fault(what));
  }

  // The message of the PluginError that `f` throws, or why there was none.
  template <typename F>
  static std::string failure(F&& f, const std::string& plugin = "faulty") {
    try {
      f();
    } catch (const PluginError& e) {
      EXPECT_EQ(e.plugin(), plugin);
      return e.what();
    } catch (const std::exception& e) {
      return std::string("<not a PluginError: ") + e.what() + ">";
    }
    return "<no exception>";
  }

  PluginRegistry registry_;
  std::shared_ptr<SceneGeometry> scene_ = std::make_shared<SceneGeometry>();
  std::shared_ptr<BodyGeometry> body_ = std::make_shared<BodyGeometry>();
};

TEST_F(CheckedBackendsTest, AWellBehavedPluginPassesUnchanged) {
  const auto w = world("none");
  EXPECT_EQ(w->sphereDistance(Eigen::Vector3d::Zero(), 5.0), std::numeric_limits<double>::infinity());
  std::vector<ShapeDistance> out;
  w->bodyDistances(DistanceQuery{}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].distance_mm, 10.0);
  EXPECT_EQ(w->minBodyDistance(DistanceQuery{}).distance_mm, 10.0);
  EXPECT_NE(w->clone(), nullptr);

  const auto ik = registry_.createIk("faulty", IkSetup{}, fault("none"));
  Eigen::VectorXd q = Eigen::VectorXd::Ones(4);
  EXPECT_TRUE(ik->solve(IkProblem{}, q).converged());
  EXPECT_EQ(q, Eigen::VectorXd::Ones(4));

  const auto planner = registry_.createPlanner("faulty", PlannerSetup{}, fault("none"));
  PathRequest request;
  request.goal_W = Eigen::Vector3d(0, 3, 4);
  EXPECT_DOUBLE_EQ(planner->plan(request, *w).length_mm, 5.0);
}

TEST_F(CheckedBackendsTest, CollisionExceptionsNameThePluginAndTheCall) {
  EXPECT_EQ(failure([&] { world("throw")->sphereDistance(Eigen::Vector3d::Zero(), 1.0); }),
            "plugin faulty failed: sphereDistance threw: sphere query exploded");
  EXPECT_EQ(failure([&] { world("throw_int")->sphereDistance(Eigen::Vector3d::Zero(), 1.0); }),
            "plugin faulty failed: sphereDistance threw an exception that is not a std::exception");
  EXPECT_EQ(failure([&] { world("throw_clone")->clone(); }), "plugin faulty failed: clone threw: no clone today");
  EXPECT_EQ(failure([&] { world("null_clone")->clone(); }), "plugin faulty failed: clone returned no instance");
}

TEST_F(CheckedBackendsTest, NonFiniteDistancesFail) {
  EXPECT_EQ(failure([&] { world("nan")->sphereDistance(Eigen::Vector3d::Zero(), 1.0); }),
            "plugin faulty failed: sphereDistance returned NaN");
  EXPECT_EQ(failure([&] { world("minus_inf")->sphereDistance(Eigen::Vector3d::Zero(), 1.0); }),
            "plugin faulty failed: sphereDistance returned -infinity");
  std::vector<ShapeDistance> out;
  EXPECT_EQ(failure([&] { world("nan_body")->bodyDistances(DistanceQuery{}, out); }),
            "plugin faulty failed: bodyDistances returned a distance of NaN");
  // (The default minBodyDistance() skips a NaN entry: its `<` never picks it.)
  EXPECT_EQ(failure([&] { world("nan_self")->selfDistances(10.0, out); }),
            "plugin faulty failed: selfDistances returned a distance of NaN");
  EXPECT_THAT(failure([&] { world("nan_witness")->bodyDistances(DistanceQuery{}, out); }),
              HasSubstr("plugin faulty failed: bodyDistances returned a non-finite witness point or normal"));
}

TEST_F(CheckedBackendsTest, IndicesOutOfRangeFail) {
  std::vector<ShapeDistance> out;
  EXPECT_EQ(failure([&] { world("bad_shape")->bodyDistances(DistanceQuery{}, out); }),
            "plugin faulty failed: bodyDistances returned body shape 99, out of range [0, 3)");
  EXPECT_EQ(failure([&] { world("bad_obstacle")->bodyDistances(DistanceQuery{}, out); }),
            "plugin faulty failed: bodyDistances returned obstacle -1, out of range [0, 2)");
}

TEST_F(CheckedBackendsTest, ClonesAreCheckedToo) {
  const auto w = world("nan");
  const auto copy = w->clone();
  EXPECT_EQ(failure([&] { copy->sphereDistance(Eigen::Vector3d::Zero(), 1.0); }),
            "plugin faulty failed: sphereDistance returned NaN");
  const auto ik = registry_.createIk("faulty", IkSetup{}, fault("nan_q"))->clone();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  EXPECT_THAT(failure([&] { ik->solve(IkProblem{}, q); }), HasSubstr("solve returned non-finite joint values"));
}

TEST_F(CheckedBackendsTest, IkFaultsFail) {
  const auto solve = [&](const std::string& what) {
    const auto ik = registry_.createIk("faulty", IkSetup{}, fault(what));
    Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
    return failure([&] { ik->solve(IkProblem{}, q); });
  };
  EXPECT_EQ(solve("throw"), "plugin faulty failed: solve threw: Jacobian has the wrong shape");
  EXPECT_EQ(solve("nan_q"), "plugin faulty failed: solve returned non-finite joint values (status converged)");
  EXPECT_EQ(solve("resize_q"), "plugin faulty failed: solve changed the size of q from 3 to 4");
  EXPECT_EQ(solve("nan_error"), "plugin faulty failed: solve returned a NaN error with status converged");
  EXPECT_EQ(solve("bad_status"), "plugin faulty failed: solve returned unknown status 17");
}

TEST_F(CheckedBackendsTest, ANonFiniteWarmStartIsTheHostsFaultNotThePlugins) {
  const auto ik = registry_.createIk("faulty", IkSetup{}, fault("none"));
  Eigen::VectorXd q = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_NO_THROW(ik->solve(IkProblem{}, q));
}

TEST_F(CheckedBackendsTest, PlannerFaultsFail) {
  const auto w = world("none");
  const auto plan = [&](const std::string& what) {
    const auto planner = registry_.createPlanner("faulty", PlannerSetup{}, fault(what));
    PathRequest request;
    request.goal_W = Eigen::Vector3d(10, 0, 0);
    return failure([&] { planner->plan(request, *w); });
  };
  EXPECT_EQ(plan("throw"), "plugin faulty failed: plan threw: tree overflow");
  EXPECT_EQ(plan("nan_waypoint"), "plugin faulty failed: plan returned a non-finite waypoint (number 1)");
  EXPECT_THAT(plan("one_waypoint"), HasSubstr("plugin faulty failed: plan returned a solved path of 1 waypoint(s)"));
  EXPECT_EQ(plan("inf_length"), "plugin faulty failed: plan returned a path length of +infinity");
  EXPECT_EQ(plan("nan_clearance"), "plugin faulty failed: plan returned a NaN clearance");
  EXPECT_EQ(plan("bad_status"), "plugin faulty failed: plan returned unknown status -3");
}

TEST_F(CheckedBackendsTest, AFailingWorldInsideAnotherPluginIsNamedNotTheCaller) {
  // The planner and the IK solver call the collision world "faulty"; the
  // error must name the collision plugin that failed, not be wrapped again.
  const auto w = world("nan");
  const auto faulty_planner = registry_.createPlanner("faulty", PlannerSetup{}, fault("none"));
  EXPECT_EQ(failure([&] { faulty_planner->plan(PathRequest{}, *w); }),
            "plugin faulty failed: sphereDistance returned NaN");
  const auto ik = registry_.createIk("faulty", IkSetup{}, fault("queries_world"));
  IkProblem problem;
  problem.world = w.get();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  EXPECT_EQ(failure([&] { ik->solve(problem, q); }), "plugin faulty failed: sphereDistance returned NaN");
}

}  // namespace
}  // namespace narrowgap
