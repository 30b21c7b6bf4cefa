// A tiny CollisionWorld with closed-form distances, for the planner
// conformance suite and benchmarks: axis-aligned boxes and capsules (pipes),
// no body shapes. Exact signed distances (negative inside), mm, frame W.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/geometry.h"

namespace narrowgap::conformance {

class ObstacleWorld final : public CollisionWorld {
 public:
  // An axis-aligned box from its two opposite corners, mm.
  void addBox(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W, std::string name = "box");
  // A capsule (a pipe with round ends) around the segment [p0, p1].
  void addCapsule(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p1_W, double radius_mm,
                  std::string name = "capsule");

  // The same obstacles as SceneGeometry, for PlannerSetup; workspace = `workspace`.
  std::shared_ptr<const SceneGeometry> scene(const Aabb& workspace) const;
  std::size_t obstacleCount() const { return boxes_.size() + capsules_.size(); }
  // sphereDistance/sphereFree/segmentHits calls since construction or the last reset.
  std::uint64_t queries() const { return queries_; }
  void resetQueries() { queries_ = 0; }

  CollisionCapabilities capabilities() const override;
  std::unique_ptr<CollisionWorld> clone() const override;
  void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) override;
  void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) override;
  void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) override;
  bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override;
  double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle = nullptr) override;
  bool sphereFree(const Eigen::Vector3d& center_W, double radius_mm) override;

 private:
  struct Box {
    Eigen::Vector3d center;
    Eigen::Vector3d half;
    std::string name;
  };
  struct Capsule {
    Eigen::Vector3d p0;
    Eigen::Vector3d p1;
    double radius;
    std::string name;
  };
  // Signed distance from a point to obstacle i (boxes first, then capsules).
  double pointDistance(const Eigen::Vector3d& p_W, int* obstacle) const;

  std::vector<Box> boxes_;
  std::vector<Capsule> capsules_;
  std::uint64_t queries_ = 0;
};

}  // namespace narrowgap::conformance
