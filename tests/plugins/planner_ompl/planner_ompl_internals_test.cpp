// The ompl planner's internal pieces: the conservative checks, the clearance
// smoothing, the seeding, and its independence from OMPL's global RNG state.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <random>
#include <set>

#include "clearance_smoother.h"
#include "narrowgap/conformance/obstacle_world.h"
#include "ompl_planner.h"
#include "path_check.h"
#include "scenes.h"
#include "seeding.h"
#include "sphere_probe.h"

namespace narrowgap::planner_ompl {
namespace {

using conformance::ObstacleWorld;

// Least clearance over samples every 0.05 mm: the reference.
double bruteMinClearance(ObstacleWorld& world, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) least = std::min(least, world.sphereDistance(a + (b - a) * (double(i) / n), radius));
  return least;
}

double bruteMinClearance(ObstacleWorld& world, const Polyline& path, double radius) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i)
    least = std::min(least, bruteMinClearance(world, path[i - 1], path[i], radius));
  return least;
}

TEST(CheckMargin, KeepsTheTrueSphereFreeBetweenSamples) {
  // The chord of length s of a ball of radius r + margin passes exactly r from its centre.
  for (double r : {0.5, 5.0, 20.0}) {
    for (double s : {0.1, 1.0, 3.0}) {
      const double m = checkMargin(r, s);
      EXPECT_GT(m, 0.0);
      EXPECT_NEAR(std::sqrt((r + m) * (r + m) - 0.25 * s * s), r, 1e-9);
    }
  }
}

TEST(CheckPath, CatchesAnEdgeClippedBetweenSamples) {
  // The box's edge along z at x = y = 0; a 1 mm chord, square to the edge's
  // bisector, passes 0.01 mm too close while both its ends are (barely) free.
  ObstacleWorld world;
  world.addBox({-50, -50, -50}, {0, 0, 50});
  const double r = 5.0;
  const Eigen::Vector3d bisector = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d a = (r - 0.01) * bisector - 0.5 * across;
  const Eigen::Vector3d b = (r - 0.01) * bisector + 0.5 * across;
  ASSERT_TRUE(world.sphereFree(a, r));
  ASSERT_TRUE(world.sphereFree(b, r));
  ASSERT_LT(bruteMinClearance(world, a, b, r), 0.0);
  Aabb bounds;
  bounds.min_mm = Eigen::Vector3d::Constant(-100);
  bounds.max_mm = Eigen::Vector3d::Constant(100);
  SphereProbe probe(world, r, checkMargin(r, 1.0), bounds);
  const Eigen::Vector3d away = 20.0 * bisector;
  EXPECT_FALSE(checkPath(probe, {away - 30.0 * across, a, b, away + 30.0 * across}, 1.0).free);
  EXPECT_FALSE(motionFree(probe, a - 10.0 * across, b + 10.0 * across, 1.0, false));
  // Passing 0.1 mm outside instead is free.
  const Eigen::Vector3d a_out = (r + 0.1) * bisector - 0.5 * across;
  const Eigen::Vector3d b_out = (r + 0.1) * bisector + 0.5 * across;
  EXPECT_TRUE(checkPath(probe, {away - 30.0 * across, a_out, b_out, away + 30.0 * across}, 1.0).free);
  EXPECT_TRUE(motionFree(probe, a_out - 10.0 * across, b_out + 10.0 * across, 1.0, false));
}

TEST(SegmentKeepsClearance, AgreesWithBruteForce) {
  ObstacleWorld world;
  PathRequest r = test::holeScene(world);
  SphereProbe probe(world, r.sphere_radius_mm, checkMargin(r.sphere_radius_mm, 1.0), r.bounds);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-60, 60), yz(-40, 40), required(0.0, 20.0);
  int said_yes = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a(x(rng), yz(rng), yz(rng));
    const Eigen::Vector3d b(x(rng), yz(rng), yz(rng));
    const double want = required(rng);
    const double truth = bruteMinClearance(world, a, b, r.sphere_radius_mm);
    const bool ok = segmentKeepsClearance(probe, a, b, want, 1.0);
    if (ok) {
      ++said_yes;
      EXPECT_GE(truth, std::max(want - probe.marginMm(), 0.0) - 1e-9) << "segment " << i;
    }
    if (truth > want + 0.1 && truth > probe.marginMm() + 0.1) {
      EXPECT_TRUE(ok) << "segment " << i;
    }
  }
  EXPECT_GT(said_yes, 10);  // the sample of segments exercises both answers
}

// A world whose sphere clearance is one value everywhere (NaN included), as
// a backend may answer at coordinates near 1e308 mm.
class ConstantWorld final : public CollisionWorld {
 public:
  explicit ConstantWorld(double clearance_mm) : clearance_mm_(clearance_mm) {}
  CollisionCapabilities capabilities() const override { return {}; }
  std::unique_ptr<CollisionWorld> clone() const override { return std::make_unique<ConstantWorld>(clearance_mm_); }
  void setBodyPoses(std::span<const Eigen::Isometry3d>) override {}
  void bodyDistances(const DistanceQuery&, std::vector<ShapeDistance>&) override {}
  void selfDistances(double, std::vector<ShapeDistance>&) override {}
  bool segmentHits(const Eigen::Vector3d&, const Eigen::Vector3d&) override { return false; }
  double sphereDistance(const Eigen::Vector3d&, double, int*) override { return clearance_mm_; }
  bool sphereFree(const Eigen::Vector3d&, double) override { return clearance_mm_ > 0.0; }

 private:
  double clearance_mm_;
};

// Segments too long to walk at the spacing, or whose clearance is NaN, are
// refused at once: they used to loop for ever (issue 13, a goal at 1e308 mm).
TEST(SegmentChecks, EndOnSegmentsTooLongToWalkAndOnNanClearance) {
  Aabb bounds;
  bounds.min_mm = Eigen::Vector3d::Constant(-std::numeric_limits<double>::max());
  bounds.max_mm = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  const Eigen::Vector3d a(0, 0, 100);
  const Eigen::Vector3d far(1e307, 0, 100);
  const Eigen::Vector3d huge(1e308, 1e308, 1e308);  // its distance from a overflows to inf
  for (double clearance : {2.0, std::numeric_limits<double>::quiet_NaN()}) {
    ConstantWorld world(clearance);
    SphereProbe probe(world, 1.0, checkMargin(1.0, 1.0), bounds);
    for (const Eigen::Vector3d& b : {far, huge}) {
      EXPECT_FALSE(segmentKeepsClearance(probe, a, b, 1.0, 1.0)) << clearance;
      EXPECT_FALSE(motionFree(probe, a, b, 1.0, true)) << clearance;
      EXPECT_FALSE(checkPath(probe, {a, b}, 1.0).free) << clearance;
      EXPECT_LT(segmentMinClearance(probe, a, b, 1.0), 0.0) << clearance;
    }
    EXPECT_LT(probe.distanceQueries(), 100u) << clearance;
  }
  // A walkable segment with NaN clearance is refused too, not walked for ever.
  ConstantWorld nan_world(std::numeric_limits<double>::quiet_NaN());
  SphereProbe probe(nan_world, 1.0, checkMargin(1.0, 1.0), bounds);
  EXPECT_FALSE(segmentKeepsClearance(probe, a, Eigen::Vector3d(50, 0, 100), 1.0, 1.0));
  EXPECT_FALSE(motionFree(probe, a, Eigen::Vector3d(50, 0, 100), 1.0, true));
}

TEST(SmoothForClearance, PushesACornerHuggingPathOut) {
  ObstacleWorld world;
  const PathRequest r = test::corridorScene(world);
  SphereProbe probe(world, r.sphere_radius_mm, checkMargin(r.sphere_radius_mm, 1.0), r.bounds);
  // Round the inner corner (x = -30, y = 30) at about 2 mm clearance.
  const Eigen::Vector3d corner(-24, 24, 0);
  const Polyline path = {r.start_W, corner, r.goal_W};
  ASSERT_TRUE(checkPath(probe, path, 1.0).free);
  const double before = bruteMinClearance(world, path, r.sphere_radius_mm);
  SmoothingSettings settings;
  settings.preferred_clearance_mm = r.preferred_clearance_mm;
  const Deadline deadline(60.0);
  const Polyline smoothed = smoothForClearance(probe, path, settings, deadline);
  const PathReport report = checkPath(probe, smoothed, 1.0);
  ASSERT_TRUE(report.free);
  EXPECT_EQ(smoothed.front(), r.start_W);
  EXPECT_EQ(smoothed.back(), r.goal_W);
  const double after = bruteMinClearance(world, smoothed, r.sphere_radius_mm);
  EXPECT_GT(after, before + 5.0);
  EXPECT_GE(after, 0.9 * r.preferred_clearance_mm);

  const Polyline reduced = reduceKeepingClearance(probe, smoothed, settings, deadline);
  EXPECT_LT(reduced.size(), smoothed.size());
  EXPECT_TRUE(checkPath(probe, reduced, 1.0).free);
  EXPECT_GE(bruteMinClearance(world, reduced, r.sphere_radius_mm), std::min(after, 15.0) - 0.2);
}

TEST(StreamSeed, IsNonZeroAndSeparatesStreamsAndSeeds) {
  std::set<std::uint32_t> seen;
  for (std::uint64_t seed : {0u, 1u, 2u}) {
    for (std::uint64_t stream = 0; stream < 100; ++stream) {
      const std::uint32_t s = streamSeed(seed, stream);
      EXPECT_NE(s, 0u);
      seen.insert(s);
    }
  }
  EXPECT_EQ(seen.size(), 300u);
}

TEST(OmplPlanner, IgnoresOmplsGlobalRngState) {
  for (const char* algorithm : {"RRTConnect", "RRTstar"}) {
    SCOPED_TRACE(algorithm);
    PluginOptions options;
    options.set("algorithm", algorithm);
    options.set("max_iterations", "200");
    OmplPlanner planner(PlannerSetup{}, options);
    ObstacleWorld world;
    PathRequest r = test::holeScene(world);
    r.seed = 9;
    const PathResult first = planner.plan(r, world);
    ASSERT_TRUE(first.solved()) << first.message;
    // Draw instance seeds from OMPL's process-wide generator, as other OMPL users would.
    for (int i = 0; i < 50; ++i) {
      ompl::RNG rng;
      rng.uniform01();
    }
    const PathResult second = planner.plan(r, world);
    ASSERT_TRUE(second.solved()) << second.message;
    EXPECT_EQ(second.waypoints_W, first.waypoints_W);
  }
}

}  // namespace
}  // namespace narrowgap::planner_ompl

// This binary links the conformance library for its fixtures only; the suite
// itself is instantiated in its own test binary.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PlannerConformanceTest);
