// A CollisionWorld in closed form for the gradient IK tests and benchmark:
// sphere obstacles against the manikin's capsule and sphere shapes (a box
// shape stands in as the capsule along its longest edge, its smaller half
// extent the radius: good enough for a test double). Self pairs are capsule
// against capsule. Exact signed distances, witness points and normals.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "narrowgap/collision_world.h"

namespace narrowgap::testing {

struct SphereObstacle {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  double radius_mm = 10.0;
};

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

  // Counts of distance queries answered, for tests that check the solver used the world.
  int bodyQueries() const { return body_queries_; }
  int selfQueries() const { return self_queries_; }

 private:
  // A body shape as a segment [a, b] in W with a radius.
  struct Segment {
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    double radius_mm = 0.0;
  };
  ShapeDistance shapeDistance(int shape) const;

  std::shared_ptr<const BodyGeometry> body_;
  std::vector<SphereObstacle> obstacles_;
  std::vector<Segment> segments_;
  int body_queries_ = 0, self_queries_ = 0;
};

}  // namespace narrowgap::testing
