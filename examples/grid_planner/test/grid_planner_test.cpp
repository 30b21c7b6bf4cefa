// The grid planner's own behaviour: option validation, the clearance bounds
// along segments, and the lattice search's limits. Scenes from the planner
// conformance suite's ObstacleWorld (exact distances).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "grid_planner.h"
#include "narrowgap/conformance/obstacle_world.h"
#include "options.h"
#include "segment_clearance.h"

namespace {

using narrowgap::OptionsError;
using narrowgap::PathRequest;
using narrowgap::PathStatus;
using narrowgap::PluginOptions;
using narrowgap::conformance::ObstacleWorld;
using narrowgap::planner_grid::GridPlanner;

constexpr double kRadius = 5.0;

std::string optionErrorKey(const PluginOptions& options) {
  try {
    narrowgap::planner_grid::parseOptions(options);
  } catch (const OptionsError& e) {
    return e.key();
  }
  return "(accepted)";
}

TEST(GridOptions, DefaultsAndValues) {
  PluginOptions options;
  options.set("step", "0.25");
  options.set("refine_nodes", "0");
  options.set("shortcut", "false");
  const auto o = narrowgap::planner_grid::parseOptions(options);
  EXPECT_EQ(o.step_mm, 0.25);
  EXPECT_FALSE(o.shortcut);
  EXPECT_EQ(o.refine_nodes, 0);
  EXPECT_EQ(o.max_step_mm, 16.0);
  EXPECT_EQ(o.clearance_weight, 10.0);
}

TEST(GridOptions, RejectsBadValuesNamingTheKey) {
  PluginOptions unknown;
  unknown.set("algorithm", "RRTstar");
  EXPECT_EQ(optionErrorKey(unknown), "algorithm");
  PluginOptions out_of_range;
  out_of_range.set("refine_heuristic_weight", "0.5");
  EXPECT_EQ(optionErrorKey(out_of_range), "refine_heuristic_weight");
  PluginOptions not_a_number;
  not_a_number.set("step", "fine");
  EXPECT_EQ(optionErrorKey(not_a_number), "step");
  PluginOptions inverted;
  inverted.set("step", "4");
  inverted.set("max_step", "2");
  EXPECT_EQ(optionErrorKey(inverted), "max_step");
}

// A 40 mm cube at the origin.
void addCube(ObstacleWorld& world) { world.addBox({-20, -20, -20}, {20, 20, 20}, "cube"); }

double denseLeast(ObstacleWorld& world, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  double least = std::numeric_limits<double>::infinity();
  const int n = 20000;
  for (int i = 0; i <= n; ++i) least = std::min(least, world.sphereDistance(a + (b - a) * (double(i) / n), kRadius));
  return least;
}

TEST(SegmentClearance, LeastClearanceIsATightLowerBound) {
  ObstacleWorld world;
  addCube(world);
  const narrowgap::planner_grid::ClearanceFn c = [&world](const Eigen::Vector3d& p) {
    return world.sphereDistance(p, kRadius);
  };
  for (const double height : {27.0, 30.0, 45.0}) {
    SCOPED_TRACE("height " + std::to_string(height));
    const Eigen::Vector3d a(-100, 10, height);
    const Eigen::Vector3d b(100, -30, height);
    const double truth = denseLeast(world, a, b);
    const double bound = narrowgap::planner_grid::leastClearance(c, a, c(a), b, c(b), 0.05);
    EXPECT_LE(bound, truth + 1e-9);
    EXPECT_GE(bound, truth - 0.05 - 1e-9);
  }
}

TEST(SegmentClearance, ProvesOrRefutesAThreshold) {
  ObstacleWorld world;
  addCube(world);
  const narrowgap::planner_grid::ClearanceFn c = [&world](const Eigen::Vector3d& p) {
    return world.sphereDistance(p, kRadius);
  };
  const Eigen::Vector3d a(-100, 0, 30);
  const Eigen::Vector3d b(100, 0, 30);  // passes 10 mm above the cube: clearance 5
  EXPECT_TRUE(narrowgap::planner_grid::clearanceAtLeast(c, a, c(a), b, c(b), 4.9));
  EXPECT_FALSE(narrowgap::planner_grid::clearanceAtLeast(c, a, c(a), b, c(b), 5.1));
  const Eigen::Vector3d through(100, 0, 0);
  EXPECT_FALSE(narrowgap::planner_grid::clearanceAtLeast(c, a, c(a), through, c(through), 1e-9));
}

// A closed wall between start and goal: the search must stop at its limits.
struct ClosedWall {
  ObstacleWorld world;
  PathRequest request;
  ClosedWall() {
    world.addBox({-10, -200, -200}, {10, 200, 200}, "wall");
    request.start_W = {-100, 0, 0};
    request.goal_W = {100, 0, 0};
    request.sphere_radius_mm = kRadius;
    request.bounds.min_mm = Eigen::Vector3d(-150, -60, -60);
    request.bounds.max_mm = Eigen::Vector3d(150, 60, 60);
    request.time_limit_s = 30.0;
  }
};

TEST(GridPlanner, StopsAtTheNodeBudget) {
  ClosedWall scene;
  PluginOptions options;
  options.set("max_nodes", "5000");
  GridPlanner planner({}, options);
  const auto result = planner.plan(scene.request, scene.world);
  EXPECT_EQ(result.status, PathStatus::kNoPath);
  EXPECT_NE(result.message.find("node budget"), std::string::npos) << result.message;
}

TEST(GridPlanner, StopsAtItsOwnTimeLimit) {
  ClosedWall scene;
  PluginOptions options;
  options.set("time_limit", "0.2");
  options.set("step", "0.2");
  options.set("max_nodes", "100000000");
  GridPlanner planner({}, options);
  const auto result = planner.plan(scene.request, scene.world);
  // Cut by the clock, not a verdict: its own status, and the option to raise.
  EXPECT_EQ(result.status, PathStatus::kTimeLimit) << pathStatusName(result.status);
  EXPECT_NE(result.message.find("time limit"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("stack.planner.options.time_limit"), std::string::npos) << result.message;
  EXPECT_LT(result.planning_time_s, 0.2 + 0.3);
}

TEST(GridPlanner, ThreadsASlotNarrowerThanTwoLatticeSteps) {
  // A 12 mm slot in the wall, off the lattice's axes: the 10 mm sphere has 1 mm to spare.
  ObstacleWorld world;
  world.addBox({-10, -200, 6.3}, {10, 200, 200}, "above");
  world.addBox({-10, -200, -200}, {10, 200, -5.7}, "below");
  PathRequest request;
  request.start_W = {-100, 20, 30};
  request.goal_W = {100, -20, -30};
  request.sphere_radius_mm = kRadius;
  request.bounds.min_mm = Eigen::Vector3d(-150, -60, -60);
  request.bounds.max_mm = Eigen::Vector3d(150, 60, 60);
  GridPlanner planner({}, PluginOptions{});
  const auto result = planner.plan(request, world);
  ASSERT_EQ(result.status, PathStatus::kSolved) << result.message;
  EXPECT_GT(result.min_clearance_mm, 0.0);
  EXPECT_LE(result.min_clearance_mm, 1.0 + 1e-9);
  for (std::size_t i = 1; i < result.waypoints_W.size(); ++i) {
    EXPECT_GT(denseLeast(world, result.waypoints_W[i - 1], result.waypoints_W[i]), 0.0) << "segment " << i - 1;
  }
}

}  // namespace
