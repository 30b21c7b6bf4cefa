// Small builders for a collision backend's own tests: poses, one-line bodies
// and scenes, and the distance of a one-shape body. Header-only.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <initializer_list>
#include <memory>
#include <span>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/geometry.h"

namespace narrowgap::conformance {

// The pose at p, turned by `angle` (rad) about `axis`.
inline Eigen::Isometry3d at(const Eigen::Vector3d& p, double angle = 0.0,
                            const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// A body of these shapes, each on its own link, no self pairs.
inline std::shared_ptr<BodyGeometry> bodyOf(std::initializer_list<Shape> shapes) {
  auto body = std::make_shared<BodyGeometry>();
  for (const Shape& s : shapes) {
    BodyShape b;
    b.link = static_cast<int>(body->shapes.size());
    b.shape = s;
    body->shapes.push_back(b);
  }
  return body;
}

inline std::shared_ptr<SceneGeometry> sceneOf(std::initializer_list<Obstacle> obstacles) {
  auto scene = std::make_shared<SceneGeometry>();
  scene->obstacles = obstacles;
  return scene;
}

// The distance of a one-shape body placed at X.
inline ShapeDistance only(CollisionWorld& world, const Eigen::Isometry3d& X) {
  world.setBodyPoses(std::span<const Eigen::Isometry3d>(&X, 1));
  std::vector<ShapeDistance> out;
  world.bodyDistances(DistanceQuery{}, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? ShapeDistance{} : out[0];
}

}  // namespace narrowgap::conformance
