// pointInsideShape: primitives against their definitions, meshes (ray parity)
// against the solids they bound, at random points of a seeded generator.
#include "narrowgap/scene/point_inside.h"

#include <gtest/gtest.h>

#include <random>

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes";

Eigen::Isometry3d pose(const Eigen::Vector3d& axis, double angle_rad, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

TEST(PointInside, Box) {
  const Eigen::Isometry3d X = pose(Eigen::Vector3d::UnitZ(), M_PI / 4, Eigen::Vector3d(100, 0, 0));
  const Shape box = Shape::box(Eigen::Vector3d(20, 20, 10));
  EXPECT_TRUE(pointInsideShape(box, X, Eigen::Vector3d(100, 0, 0)));
  EXPECT_TRUE(pointInsideShape(box, X, Eigen::Vector3d(100 + 14.0, 0, 4.9)));  // along the diagonal, half 14.14
  EXPECT_FALSE(pointInsideShape(box, X, Eigen::Vector3d(100 + 14.3, 0, 0)));
  EXPECT_FALSE(pointInsideShape(box, X, Eigen::Vector3d(100 + 8, 8, 0)));  // inside the unrotated box only
  EXPECT_FALSE(pointInsideShape(box, X, Eigen::Vector3d(100, 0, 5.1)));
}

TEST(PointInside, SphereCylinderCapsule) {
  const Eigen::Isometry3d X = pose(Eigen::Vector3d::UnitY(), M_PI / 2, Eigen::Vector3d(600, 0, 950));  // axis along x
  EXPECT_TRUE(pointInsideShape(Shape::sphere(10), X, Eigen::Vector3d(600, 0, 959.9)));
  EXPECT_FALSE(pointInsideShape(Shape::sphere(10), X, Eigen::Vector3d(607.1, 0, 957.1)));

  const Shape cylinder = Shape::cylinder(20, 600);
  EXPECT_TRUE(pointInsideShape(cylinder, X, Eigen::Vector3d(899, 0, 969)));
  EXPECT_FALSE(pointInsideShape(cylinder, X, Eigen::Vector3d(901, 0, 950)));  // past the flat end
  EXPECT_FALSE(pointInsideShape(cylinder, X, Eigen::Vector3d(600, 14.2, 964.2)));

  const Shape capsule = Shape::capsule(20, 600);
  EXPECT_TRUE(pointInsideShape(capsule, X, Eigen::Vector3d(919, 0, 950)));   // in the end sphere
  EXPECT_FALSE(pointInsideShape(capsule, X, Eigen::Vector3d(915, 0, 965)));  // beside it, outside
  EXPECT_FALSE(pointInsideShape(capsule, X, Eigen::Vector3d(921, 0, 950)));
}

TEST(PointInside, ClosedMeshMatchesTheSolid) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-15.0, 15.0);
  const Eigen::Isometry3d X = pose(Eigen::Vector3d(1, 2, 3), 0.7, Eigen::Vector3d(10, -20, 300));
  const Shape cube = Shape::triangleMesh(loadMesh(kMeshes / "cube_ascii.stl"));
  const Shape octahedron = Shape::triangleMesh(loadMesh(kMeshes / "octahedron_binary.stl"));
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p_S(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p_W = X * p_S;
    const double cube_margin = 10.0 - p_S.cwiseAbs().maxCoeff();
    if (std::abs(cube_margin) > 1e-6) {
      EXPECT_EQ(pointInsideShape(cube, X, p_W), cube_margin > 0) << p_S.transpose();
      inside += cube_margin > 0;
    }
    const double octa_margin = 10.0 - p_S.cwiseAbs().sum();
    if (std::abs(octa_margin) > 1e-6) {
      EXPECT_EQ(pointInsideShape(octahedron, X, p_W), octa_margin > 0) << p_S.transpose();
    }
  }
  EXPECT_GT(inside, 100);  // the samples did test both answers
  EXPECT_LT(inside, 1900);
}

TEST(PointInside, MeshCentreAndFaceCentreLines) {
  // Points on the cube's symmetry axes: the rays of a naive axis-aligned test would run along edges.
  const Shape cube = Shape::triangleMesh(loadMesh(kMeshes / "cube_two_objects.obj"));
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(pointInsideShape(cube, I, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(pointInsideShape(cube, I, Eigen::Vector3d(0, 0, 9.99)));
  EXPECT_FALSE(pointInsideShape(cube, I, Eigen::Vector3d(0, 0, 10.01)));
  EXPECT_FALSE(pointInsideShape(cube, I, Eigen::Vector3d(30, 0, 0)));
}

TEST(PointInside, ObstacleContainingNamesTheFirst) {
  SceneGeometry scene;
  scene.obstacles.push_back({"far", Shape::sphere(5), pose(Eigen::Vector3d::UnitZ(), 0, Eigen::Vector3d(0, 0, 100))});
  scene.obstacles.push_back({"near", Shape::box(Eigen::Vector3d(10, 10, 10)), Eigen::Isometry3d::Identity()});
  EXPECT_EQ(obstacleContaining(scene, Eigen::Vector3d(1, 1, 1)), std::optional<std::size_t>(1));
  EXPECT_EQ(obstacleContaining(scene, Eigen::Vector3d(0, 0, 103)), std::optional<std::size_t>(0));
  EXPECT_FALSE(obstacleContaining(scene, Eigen::Vector3d(0, 0, 50)).has_value());
}

}  // namespace
}  // namespace narrowgap
