// A tiny CollisionWorld with closed-form distances, so that the IK conformance
// suite (and the IK benchmarks) need no collision library: sphere obstacles
// against body spheres, capsules and boxes; self distances between body
// spheres and capsules (box pairs are skipped). Exact to rounding.
//
// Threading: as CollisionWorld (one thread per instance; clone() shares nothing
// mutable).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/geometry.h"

namespace narrowgap::conformance {

struct SphereObstacle {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();  // mm
  double radius_mm = 0.0;
};

// Signed distance between two body shapes (spheres or capsules) at poses X_WA,
// X_WB, with witness points and the normal that separates A from B.
ShapeDistance sweptSphereDistance(const Shape& a, const Eigen::Isometry3d& X_WA, const Shape& b,
                                  const Eigen::Isometry3d& X_WB);

class AnalyticWorld final : public CollisionWorld {
 public:
  AnalyticWorld(std::shared_ptr<const BodyGeometry> body, std::vector<SphereObstacle> obstacles);

  CollisionCapabilities capabilities() const override;
  std::unique_ptr<CollisionWorld> clone() const override;
  void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) override;
  void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) override;
  void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) override;
  bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override;
  double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle = nullptr) override;

  const std::vector<SphereObstacle>& obstacles() const { return obstacles_; }
  // Distance of one body shape to its nearest obstacle at the last poses.
  ShapeDistance shapeDistance(int shape) const;
  // Number of bodyDistances() and selfDistances() calls so far.
  long queries() const { return queries_; }

 private:
  ShapeDistance shapeToObstacle(int shape, int obstacle) const;

  std::shared_ptr<const BodyGeometry> body_;
  std::vector<SphereObstacle> obstacles_;
  std::vector<Eigen::Isometry3d> X_WS_;
  long queries_ = 0;
};

}  // namespace narrowgap::conformance
