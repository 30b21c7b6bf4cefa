// shapeBounds: exact axis-aligned bounds of each shape type under rotation,
// checked against points sampled on the shape's surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {
namespace {

Eigen::Isometry3d randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 500.0;
  return X;
}

// Bounds of the points, which must lie within `box`; returns how far the box
// overshoots them on the worst side.
double overshoot(const Aabb& box, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& p : points) {
    EXPECT_TRUE((p.array() >= box.min_mm.array() - 1e-9).all() && (p.array() <= box.max_mm.array() + 1e-9).all())
        << p.transpose();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return std::max((lo - box.min_mm).maxCoeff(), (box.max_mm - hi).maxCoeff());
}

// Points on circles of radius r about the local z axis at heights z.
std::vector<Eigen::Vector3d> rims(const Eigen::Isometry3d& X, double r, const std::vector<double>& z, int n = 3600) {
  std::vector<Eigen::Vector3d> out;
  for (double h : z) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      out.push_back(X * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h));
    }
  }
  return out;
}

TEST(ShapeBounds, BoxIsExactUnderRotation) {
  std::mt19937 rng(7);
  const Eigen::Vector3d size(30.0, 80.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X = randomPose(rng);
    std::vector<Eigen::Vector3d> corners;
    for (int c = 0; c < 8; ++c) {
      corners.push_back(X * (0.5 * size.cwiseProduct(Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1))));
    }
    EXPECT_NEAR(overshoot(shapeBounds(Shape::box(size), X), corners), 0.0, 1e-9);
  }
}

TEST(ShapeBounds, SphereIgnoresRotation) {
  std::mt19937 rng(8);
  const Eigen::Isometry3d X = randomPose(rng);
  const Aabb box = shapeBounds(Shape::sphere(12.5), X);
  EXPECT_TRUE(box.min_mm.isApprox(X.translation() - Eigen::Vector3d::Constant(12.5)));
  EXPECT_TRUE(box.max_mm.isApprox(X.translation() + Eigen::Vector3d::Constant(12.5)));
}

TEST(ShapeBounds, CylinderIsTightOnItsRims) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X = randomPose(rng);
    const Aabb box = shapeBounds(Shape::cylinder(20.0, 600.0), X);
    // 3600 rim samples miss the true extreme by at most r (1 - cos(pi / 3600)) < 1e-5 mm.
    EXPECT_NEAR(overshoot(box, rims(X, 20.0, {-300.0, 300.0})), 0.0, 1e-5);
  }
}

TEST(ShapeBounds, CylinderAlongXFromRpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(600, 0, 950);
  const Aabb box = shapeBounds(Shape::cylinder(20.0, 600.0), X);
  EXPECT_TRUE(box.min_mm.isApprox(Eigen::Vector3d(300, -20, 930), 1e-12)) << box.min_mm.transpose();
  EXPECT_TRUE(box.max_mm.isApprox(Eigen::Vector3d(900, 20, 970), 1e-12)) << box.max_mm.transpose();
}

TEST(ShapeBounds, CapsuleLengthIsBetweenSphereCentres) {
  std::mt19937 rng(10);
  const Aabb upright = shapeBounds(Shape::capsule(5.0, 100.0), Eigen::Isometry3d::Identity());
  EXPECT_TRUE(upright.min_mm.isApprox(Eigen::Vector3d(-5, -5, -55)));
  EXPECT_TRUE(upright.max_mm.isApprox(Eigen::Vector3d(5, 5, 55)));
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X = randomPose(rng);
    const Aabb box = shapeBounds(Shape::capsule(5.0, 100.0), X);
    // The capsule's extremes are those of its end spheres.
    std::vector<Eigen::Vector3d> extremes;
    for (double z : {-50.0, 50.0}) {
      const Eigen::Vector3d c = X * Eigen::Vector3d(0, 0, z);
      for (int i = 0; i < 3; ++i) {
        extremes.push_back(c + 5.0 * Eigen::Vector3d::Unit(i));
        extremes.push_back(c - 5.0 * Eigen::Vector3d::Unit(i));
      }
    }
    EXPECT_NEAR(overshoot(box, extremes), 0.0, 1e-9);
  }
}

TEST(ShapeBounds, MeshUsesItsVertices) {
  std::mt19937 rng(11);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices_mm = {{0, 0, 0}, {100, 0, 0}, {0, 50, 0}, {0, 0, 20}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const Eigen::Isometry3d X = randomPose(rng);
  std::vector<Eigen::Vector3d> placed;
  for (const auto& v : mesh->vertices_mm) placed.push_back(X * v);
  EXPECT_NEAR(overshoot(shapeBounds(Shape::triangleMesh(mesh), X), placed), 0.0, 1e-12);
}

}  // namespace
}  // namespace narrowgap
