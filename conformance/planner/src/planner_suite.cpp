// The test bodies of the planner conformance suite (see planner_suite.h).
#include "narrowgap/conformance/planner_suite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace narrowgap::conformance {
namespace {

constexpr double kRadiusMm = 5.0;  // the paper's 10 mm sphere S
constexpr double kPreferredMm = 15.0;
constexpr double kCheckSpacingMm = 0.5;  // the suite's own dense re-check

struct Scene {
  ObstacleWorld world;
  Aabb bounds;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};

Aabb box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Aabb b;
  b.min_mm = lo;
  b.max_mm = hi;
  return b;
}

// A wall 20 mm thick across the whole bounds, with a 12 mm square hole on the
// x axis (or none); start and goal 200 mm to either side, off the axis.
void buildWall(Scene& s, bool with_hole) {
  s.bounds = box({-250, -120, -120}, {250, 120, 120});
  const double t = 10.0;   // half thickness
  const double h = 6.0;    // half hole
  const double far = 200;  // beyond the bounds: no way around
  if (with_hole) {
    s.world.addBox({-t, h, -far}, {t, far, far}, "wall_top");
    s.world.addBox({-t, -far, -far}, {t, -h, far}, "wall_bottom");
    s.world.addBox({-t, -h, h}, {t, h, far}, "wall_left");
    s.world.addBox({-t, -h, -far}, {t, h, -h}, "wall_right");
  } else {
    s.world.addBox({-t, -far, -far}, {t, far, far}, "wall");
  }
  s.start = {-200, 60, -40};
  s.goal = {200, 50, 45};
}

// An L-shaped duct 60 mm square: one leg along x, one along y, closed ends.
void buildCorridor(Scene& s) {
  s.bounds = box({-210, -40, -40}, {40, 210, 40});
  s.world.addBox({-300, -300, -100}, {300, 300, -30}, "floor");
  s.world.addBox({-300, -300, 30}, {300, 300, 100}, "ceiling");
  s.world.addBox({-300, -100, -100}, {300, -30, 100}, "outer_wall_x");
  s.world.addBox({30, -100, -100}, {100, 300, 100}, "outer_wall_y");
  s.world.addBox({-300, 30, -100}, {-30, 300, 100}, "inner_block");
  s.start = {-180, 0, 0};
  s.goal = {0, 180, 0};
}

// A finite panel 600 mm square and 20 mm thick with a 40 mm square hole in
// its middle, in bounds that leave room to go around it. The straight segment
// from start to goal hits the panel 10 mm below the hole: the shortest route
// bends over the hole's lower edge (about 316 mm); round the panel's edge it
// is about 625 mm.
void buildPanelWithHole(Scene& s) {
  s.bounds = box({-300, -500, -500}, {300, 500, 500});
  const double t = 10.0, h = 20.0, half = 300.0;
  s.world.addBox({-t, -half, h}, {t, half, half}, "panel_top");
  s.world.addBox({-t, -half, -half}, {t, half, -h}, "panel_bottom");
  s.world.addBox({-t, h, -h}, {t, half, h}, "panel_left");
  s.world.addBox({-t, -half, -h}, {t, -h, h}, "panel_right");
  s.start = {-200, 0, -90};
  s.goal = {100, 0, 0};
}

// The shortest route of the panel case: through the point where the sphere
// touches the hole's lower edge at the panel's faces (a lower bound is the
// path over the two edge points; the sphere's centre passes 5 mm above them).
double panelShortestMm(const Scene& s) {
  const Eigen::Vector3d front(-10, 0, -20 + kRadiusMm), back(10, 0, -20 + kRadiusMm);
  return (front - s.start).norm() + (back - front).norm() + (s.goal - back).norm();
}

void buildOpen(Scene& s) {
  s.bounds = box({-200, -200, -200}, {200, 200, 200});
  s.world.addBox({-10, 140, -10}, {10, 160, 10}, "far_box");
  s.start = {-100, 0, 0};
  s.goal = {100, 20, 10};
}

PathRequest request(const Scene& s, double time_limit_s, std::uint64_t seed) {
  PathRequest r;
  r.start_W = s.start;
  r.goal_W = s.goal;
  r.sphere_radius_mm = kRadiusMm;
  r.preferred_clearance_mm = kPreferredMm;
  r.time_limit_s = time_limit_s;
  r.bounds = s.bounds;
  r.seed = seed;
  return r;
}

PathResult planNoThrow(PathPlanner& planner, const PathRequest& r, CollisionWorld& world) {
  try {
    return planner.plan(r, world);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "plan() threw: " << e.what();
  } catch (...) {
    ADD_FAILURE() << "plan() threw a non-std exception";
  }
  return {};
}

std::string describe(const Eigen::Vector3d& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
}

// Least clearance over samples every kCheckSpacingMm; fails the test at the
// first sample where the sphere touches an obstacle.
double expectFreeDensely(ObstacleWorld& world, const std::vector<Eigen::Vector3d>& path) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t s = 1; s < path.size(); ++s) {
    const Eigen::Vector3d& a = path[s - 1];
    const Eigen::Vector3d& b = path[s];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kCheckSpacingMm)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
      least = std::min(least, world.sphereDistance(p, kRadiusMm));
      if (!world.sphereFree(p, kRadiusMm)) {
        ADD_FAILURE() << "segment " << s - 1 << " touches an obstacle at " << describe(p);
        return least;
      }
    }
  }
  return least;
}

// Everything a solved result promises (path_planner.h).
void expectValidSolution(const PathResult& result, Scene& scene) {
  ASSERT_EQ(result.status, PathStatus::kSolved) << pathStatusName(result.status) << ": " << result.message;
  ASSERT_GE(result.waypoints_W.size(), 2u);
  EXPECT_LT((result.waypoints_W.front() - scene.start).norm(), 1e-9)
      << "starts at " << describe(result.waypoints_W.front());
  EXPECT_LT((result.waypoints_W.back() - scene.goal).norm(), 1e-9) << "ends at " << describe(result.waypoints_W.back());
  for (const auto& p : result.waypoints_W) EXPECT_TRUE(scene.bounds.contains(p)) << describe(p) << " leaves the bounds";
  double length = 0.0;
  for (std::size_t i = 1; i < result.waypoints_W.size(); ++i) {
    length += (result.waypoints_W[i] - result.waypoints_W[i - 1]).norm();
  }
  EXPECT_NEAR(result.length_mm, length, 1e-6 * length + 1e-6);
  const double least = expectFreeDensely(scene.world, result.waypoints_W);
  EXPECT_GT(result.min_clearance_mm, 0.0);
  // Sampled more coarsely than here, the reported least clearance may be a little higher, never much.
  EXPECT_LE(result.min_clearance_mm, least + 0.1);
  EXPECT_TRUE(std::isfinite(result.planning_time_s));
  EXPECT_GE(result.planning_time_s, 0.0);
}

}  // namespace

bool plannerConformanceSuiteLinked() { return true; }

std::ostream& operator<<(std::ostream& out, const PlannerBackend& backend) {
  out << backend.name << " {";
  bool first = true;
  for (const auto& [key, value] : backend.options) {
    out << (first ? "" : ", ") << key << ": " << value;
    first = false;
  }
  return out << "}";
}

std::string plannerBackendTestName(const ::testing::TestParamInfo<PlannerBackend>& info) {
  std::string name = info.param.name;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name.empty() ? "backend" + std::to_string(info.index) : name;
}

std::unique_ptr<PathPlanner> PlannerConformanceTest::makePlanner(const ObstacleWorld& world, const Aabb& bounds) const {
  PluginOptions options;
  for (const auto& [key, value] : GetParam().options) options.set(key, value);
  PlannerSetup setup;
  setup.scene = world.scene(bounds);
  auto planner = GetParam().factory(setup, options);
  if (!planner) ADD_FAILURE() << "the factory returned no planner";
  return planner;
}

TEST_P(PlannerConformanceTest, PassesSquareHoleInWall) {
  Scene scene;
  buildWall(scene, true);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  const PathResult result = planNoThrow(*planner, request(scene, GetParam().time_limit_s, 1), scene.world);
  expectValidSolution(result, scene);
  // The hole is the only way: the path must cross the wall's plane inside it.
  bool through_hole = false;
  for (std::size_t i = 1; i < result.waypoints_W.size(); ++i) {
    const Eigen::Vector3d& a = result.waypoints_W[i - 1];
    const Eigen::Vector3d& b = result.waypoints_W[i];
    if ((a.x() <= 0.0) != (b.x() <= 0.0)) {
      const Eigen::Vector3d p = a + (b - a) * (-a.x() / (b.x() - a.x()));
      through_hole = through_hole || (std::abs(p.y()) < 1.0 && std::abs(p.z()) < 1.0);
    }
  }
  EXPECT_TRUE(through_hole);
}

TEST_P(PlannerConformanceTest, ReportsNoPathThroughClosedWallWithinTimeLimit) {
  Scene scene;
  buildWall(scene, false);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  const double limit = GetParam().no_path_time_limit_s;
  const auto t0 = std::chrono::steady_clock::now();
  const PathResult result = planNoThrow(*planner, request(scene, limit, 1), scene.world);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // No path, or (API 1.2) cut by the time limit: never a path, never another failure.
  EXPECT_TRUE(result.status == PathStatus::kNoPath || result.status == PathStatus::kTimeLimit)
      << pathStatusName(result.status);
  EXPECT_FALSE(result.message.empty()) << "no reason given";
  EXPECT_LE(elapsed, limit + GetParam().time_slack_s);
  EXPECT_LE(result.planning_time_s, limit + GetParam().time_slack_s);
}

TEST_P(PlannerConformanceTest, IdenticalSeedsGiveIdenticalPaths) {
  Scene scene;
  buildWall(scene, true);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  if (!planner->capabilities().deterministic) GTEST_SKIP() << "the backend says it is not deterministic";
  const PathRequest r = request(scene, GetParam().time_limit_s, 7);
  const PathResult first = planNoThrow(*planner, r, scene.world);
  ASSERT_TRUE(first.solved()) << first.message;
  const PathResult again = planNoThrow(*planner, r, scene.world);
  auto cloned = planner->clone();
  ASSERT_TRUE(cloned);
  auto world_copy = scene.world.clone();
  const PathResult from_clone = planNoThrow(*cloned, r, *world_copy);
  for (const PathResult* other : {&again, &from_clone}) {
    ASSERT_TRUE(other->solved()) << other->message;
    ASSERT_EQ(other->waypoints_W.size(), first.waypoints_W.size());
    for (std::size_t i = 0; i < first.waypoints_W.size(); ++i) {
      EXPECT_EQ(other->waypoints_W[i], first.waypoints_W[i]) << "waypoint " << i;
    }
    EXPECT_EQ(other->length_mm, first.length_mm);
  }
}

TEST_P(PlannerConformanceTest, DifferentSeedsGiveValidPaths) {
  for (std::uint64_t seed : {2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Scene scene;
    buildWall(scene, true);
    auto planner = makePlanner(scene.world, scene.bounds);
    ASSERT_TRUE(planner);
    expectValidSolution(planNoThrow(*planner, request(scene, GetParam().time_limit_s, seed), scene.world), scene);
  }
}

TEST_P(PlannerConformanceTest, RejectsInvalidStart) {
  Scene scene;
  buildWall(scene, true);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  PathRequest r = request(scene, GetParam().time_limit_s, 1);
  r.start_W = {-12, 50, 0};  // the sphere overlaps the wall's face
  PathResult result = planNoThrow(*planner, r, scene.world);
  EXPECT_EQ(result.status, PathStatus::kInvalidStart) << pathStatusName(result.status);
  EXPECT_FALSE(result.message.empty());
  r.start_W = {-300, 0, 0};  // outside the bounds
  result = planNoThrow(*planner, r, scene.world);
  EXPECT_EQ(result.status, PathStatus::kInvalidStart) << pathStatusName(result.status);
  EXPECT_FALSE(result.message.empty());
}

TEST_P(PlannerConformanceTest, RejectsInvalidGoal) {
  Scene scene;
  buildWall(scene, true);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  PathRequest r = request(scene, GetParam().time_limit_s, 1);
  r.goal_W = {0, 50, 0};  // inside the wall
  PathResult result = planNoThrow(*planner, r, scene.world);
  EXPECT_EQ(result.status, PathStatus::kInvalidGoal) << pathStatusName(result.status);
  EXPECT_FALSE(result.message.empty());
  r.goal_W = {0, 0, 500};  // outside the bounds
  result = planNoThrow(*planner, r, scene.world);
  EXPECT_EQ(result.status, PathStatus::kInvalidGoal) << pathStatusName(result.status);
}

TEST_P(PlannerConformanceTest, KeepsPreferredClearanceInCorridor) {
  Scene scene;
  buildCorridor(scene);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  const PathResult result = planNoThrow(*planner, request(scene, GetParam().time_limit_s, 1), scene.world);
  expectValidSolution(result, scene);
  EXPECT_GE(result.min_clearance_mm, GetParam().corridor_min_clearance_mm);
  EXPECT_GE(expectFreeDensely(scene.world, result.waypoints_W), GetParam().corridor_min_clearance_mm - 0.1);
}

TEST_P(PlannerConformanceTest, GoesThroughTheHoleNotAroundThePanel) {
  // A route round the panel is valid and wrong: the hand cannot follow it.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Scene scene;
    buildPanelWithHole(scene);
    auto planner = makePlanner(scene.world, scene.bounds);
    ASSERT_TRUE(planner);
    const PathResult result = planNoThrow(*planner, request(scene, GetParam().time_limit_s, seed), scene.world);
    expectValidSolution(result, scene);
    EXPECT_LE(result.length_mm, GetParam().detour_ratio * panelShortestMm(scene))
        << "shortest route about " << panelShortestMm(scene) << " mm; " << result.message;
  }
}

TEST_P(PlannerConformanceTest, StaysInsideTheReachBall) {
  Scene scene;
  buildPanelWithHole(scene);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  PathRequest r = request(scene, GetParam().time_limit_s, 1);
  // A ball round the start that holds the goal and the hole, not the way round the panel.
  r.reach_center_W = scene.start + Eigen::Vector3d(60, 0, 60);
  r.reach_radius_mm = (scene.goal - r.reach_center_W).norm() + 20.0;
  const PathResult result = planNoThrow(*planner, r, scene.world);
  expectValidSolution(result, scene);
  for (const auto& p : result.waypoints_W) {
    EXPECT_LE((p - r.reach_center_W).norm(), r.reach_radius_mm + 1e-9) << describe(p) << " leaves the reach ball";
  }
  // A goal beyond the ball is refused, and the message says so.
  r.reach_radius_mm = (scene.goal - r.reach_center_W).norm() - 10.0;
  const PathResult beyond = planNoThrow(*planner, r, scene.world);
  EXPECT_EQ(beyond.status, PathStatus::kInvalidGoal) << pathStatusName(beyond.status);
  EXPECT_FALSE(beyond.message.empty());
}

TEST_P(PlannerConformanceTest, OpenSpaceGivesStraightPath) {
  Scene scene;
  buildOpen(scene);
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  const PathResult result = planNoThrow(*planner, request(scene, GetParam().time_limit_s, 1), scene.world);
  expectValidSolution(result, scene);
  EXPECT_LE(result.length_mm, 1.01 * (scene.goal - scene.start).norm());
  EXPECT_GE(result.min_clearance_mm, kPreferredMm);
}

TEST_P(PlannerConformanceTest, StartEqualToGoalIsSolved) {
  Scene scene;
  buildOpen(scene);
  scene.goal = scene.start;
  auto planner = makePlanner(scene.world, scene.bounds);
  ASSERT_TRUE(planner);
  const PathResult result = planNoThrow(*planner, request(scene, GetParam().time_limit_s, 1), scene.world);
  expectValidSolution(result, scene);
  EXPECT_NEAR(result.length_mm, 0.0, 1e-9);
}

}  // namespace narrowgap::conformance
