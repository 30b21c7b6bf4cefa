// The fcl backend's mesh queries (plugins/collision_fcl/src/mesh_obstacle.h),
// compiled into the test, against brute force over every triangle on a
// 20,480-triangle torus, whose tree is deep enough for pruning to matter: a
// point's and a segment's nearest surface point (exact closed forms), and a
// box's distance (FCL's GJK per triangle, the same call the brute force
// makes, so the two must agree exactly), with and without a limit, and
// overlapping boxes said to overlap.
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "mesh_obstacle.h"
#include "narrowgap/conformance/collision_reference.h"

namespace narrowgap::collision_fcl {
namespace {

using Eigen::Vector3d;

class MeshObstacleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torus_ = conformance::makeTorusMesh(400.0, 90.0, 160, 64);
    mesh_ = std::make_unique<MeshObstacle>(*torus_);
  }

  // A point within 150 mm of the torus' tube, anywhere around it.
  Vector3d nearTorus() {
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    std::uniform_real_distribution<double> radius(0.0, 240.0);
    const double a = angle(rng_), b = angle(rng_), r = radius(rng_);
    return Vector3d((400.0 + r * std::cos(b)) * std::cos(a), (400.0 + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  }

  // Brute force: the least GJK distance over every triangle, or -1 when one touches.
  double bruteBox(const Vector3d& half, const Eigen::Isometry3d& X) const {
    const fcl::Boxd box(2.0 * half);
    const fcl::Transform3d tf(X.matrix());
    fcl::detail::GJKSolver_libccd<double> gjk;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : torus_->triangles) {
      double d = 0.0;
      const auto& v = torus_->vertices_mm;
      if (!gjk.shapeTriangleDistance(box, tf, v[t[0]], v[t[1]], v[t[2]], &d) || !(d > 0.0)) return -1.0;
      best = std::min(best, d);
    }
    return best;
  }

  double bruteSegment(const Vector3d& a, const Vector3d& b) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : torus_->triangles) {
      const auto& v = torus_->vertices_mm;
      best = std::min(best, std::sqrt(closestSegmentTriangle(a, b, v[t[0]], v[t[1]], v[t[2]]).distance_sq));
    }
    return best;
  }

  std::shared_ptr<TriangleMesh> torus_;
  std::unique_ptr<MeshObstacle> mesh_;
  std::mt19937 rng_{17};
};

TEST_F(MeshObstacleTest, PointsAndSegmentsFindTheNearestTriangle) {
  std::uniform_real_distribution<double> offset(-60.0, 60.0);
  for (int k = 0; k < 150; ++k) {
    const Vector3d a = nearTorus();
    const Vector3d b = k % 2 == 0 ? a : Vector3d(a + Vector3d(offset(rng_), offset(rng_), offset(rng_)));
    const double expected = bruteSegment(a, b);
    MeshNearest near;
    ASSERT_TRUE(mesh_->nearest(a, b, std::numeric_limits<double>::infinity(), &near)) << k;
    EXPECT_NEAR(near.distance, expected, 1e-9) << k;
    EXPECT_NEAR((near.p_query - near.p_surface).norm(), near.distance, 1e-9) << k;
    if (expected > 1.0) {
      MeshNearest capped;
      EXPECT_FALSE(mesh_->nearest(a, b, 0.5 * expected, &capped)) << k << ": nothing within half the distance";
    }
  }
}

TEST_F(MeshObstacleTest, BoxesFindTheNearestTriangleOrSayTheyOverlap) {
  std::uniform_real_distribution<double> size(2.0, 40.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 120; ++k) {
    const Vector3d half(size(rng_), size(rng_), 0.25 * size(rng_));
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(unit(rng_), unit(rng_), unit(rng_), unit(rng_)).normalized().toRotationMatrix();
    X.translation() = nearTorus();
    const double expected = bruteBox(half, X);
    MeshNearest near;
    bool overlap = false;
    const bool found = mesh_->boxNearest(half, X, std::numeric_limits<double>::infinity(), &near, &overlap);
    if (expected < 0.0) {
      ++overlapping;
      EXPECT_FALSE(found) << k;
      EXPECT_TRUE(overlap) << k << ": the box touches the surface";
      continue;
    }
    ++apart;
    ASSERT_TRUE(found) << k;
    EXPECT_FALSE(overlap) << k;
    EXPECT_EQ(near.distance, expected) << k << ": the same GJK call on the nearest triangle";
    EXPECT_NEAR((near.p_query - near.p_surface).norm(), near.distance, 1e-5) << k;
    EXPECT_LE((X.inverse() * near.p_query).cwiseAbs().maxCoeff(), half.maxCoeff() + 1e-6) << k << ": on the box";
    MeshNearest capped;
    overlap = true;
    EXPECT_FALSE(mesh_->boxNearest(half, X, 0.5 * expected, &capped, &overlap)) << k;
    EXPECT_FALSE(overlap) << k << ": farther than the limit is not overlapping";
  }
  EXPECT_GT(apart, 20);
  EXPECT_GT(overlapping, 5);
}

}  // namespace
}  // namespace narrowgap::collision_fcl
