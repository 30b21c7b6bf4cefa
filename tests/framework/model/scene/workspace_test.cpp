#include "narrowgap/scene/workspace.h"

#include <gtest/gtest.h>

namespace narrowgap {
namespace {

TEST(Workspace, UnionOfObstaclesAndPointsWithMargin) {
  SceneGeometry scene;
  Obstacle a{"a", Shape::box(Eigen::Vector3d(100, 100, 100)), Eigen::Isometry3d::Identity()};
  a.X_WO.translation() = Eigen::Vector3d(500, 0, 1000);
  Obstacle b{"b", Shape::sphere(10), Eigen::Isometry3d::Identity()};
  b.X_WO.translation() = Eigen::Vector3d(800, 300, 900);
  scene.obstacles = {a, b};
  const Aabb box = workspaceBounds(scene, {Eigen::Vector3d(0, -200, 1200)}, 50.0);
  EXPECT_TRUE(box.min_mm.isApprox(Eigen::Vector3d(0 - 50, -200 - 50, 890 - 50))) << box.min_mm.transpose();
  EXPECT_TRUE(box.max_mm.isApprox(Eigen::Vector3d(810 + 50, 310 + 50, 1200 + 50))) << box.max_mm.transpose();
}

TEST(Workspace, EmptySceneIsAMarginCubeAboutTheOrigin) {
  const Aabb box = workspaceBounds(SceneGeometry{}, {}, 20.0);
  EXPECT_TRUE(box.min_mm.isApprox(Eigen::Vector3d::Constant(-20)));
  EXPECT_TRUE(box.max_mm.isApprox(Eigen::Vector3d::Constant(20)));
}

TEST(Workspace, PointsAloneSpanTheBox) {
  const Aabb box = workspaceBounds(SceneGeometry{}, {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-4, 5, 0)}, 0.0);
  EXPECT_TRUE(box.min_mm.isApprox(Eigen::Vector3d(-4, 2, 0)));
  EXPECT_TRUE(box.max_mm.isApprox(Eigen::Vector3d(1, 5, 3)));
}

TEST(Workspace, MergeBounds) {
  const Aabb m = mergeBounds(Aabb{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)},
                             Aabb{Eigen::Vector3d(-1, 0.5, 2), Eigen::Vector3d(0.5, 3, 4)});
  EXPECT_TRUE(m.min_mm.isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(m.max_mm.isApprox(Eigen::Vector3d(1, 3, 4)));
}

}  // namespace
}  // namespace narrowgap
