// The planner's view of the collision world: the sphere S's clearance,
// validity and clearance gradient at a centre point. Units: mm, frame W.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "narrowgap/collision_world.h"
#include "narrowgap/geometry.h"

namespace narrowgap::planner_ompl {

// Inflation that makes discrete checks conservative: when two centres at most
// `spacing_mm` apart are free for a sphere of radius r + margin, the sphere of
// radius r is free on the whole segment between them (the worst obstacle is a
// point or an edge: the chord of a ball of radius r + margin, length spacing,
// stays at least r from its centre).
double checkMargin(double radius_mm, double spacing_mm);

// Where the sphere's centre may go: the request's box, cut down to the ball of
// the hand's reach when the request gives one. Both are convex, and so is
// their intersection: a segment whose two ends are inside lies inside.
struct Region {
  Region() = default;
  Region(const Aabb& box_W) : box(box_W) {}  // NOLINT(google-explicit-constructor): a box is a region

  Aabb box;
  Eigen::Vector3d reach_center_W = Eigen::Vector3d::Zero();
  double reach_radius_mm = std::numeric_limits<double>::infinity();

  bool contains(const Eigen::Vector3d& p_W) const {
    return box.contains(p_W) && (p_W - reach_center_W).squaredNorm() <= reach_radius_mm * reach_radius_mm;
  }
  // How far p_W lies beyond the reach ball, mm (<= 0 inside it).
  double beyondReachMm(const Eigen::Vector3d& p_W) const { return (p_W - reach_center_W).norm() - reach_radius_mm; }
};

class SphereProbe {
 public:
  SphereProbe(CollisionWorld& world, double radius_mm, double margin_mm, const Region& region)
      : world_(world), radius_mm_(radius_mm), margin_mm_(margin_mm), region_(region) {}

  // Signed clearance of the sphere at p_W, mm.
  double clearance(const Eigen::Vector3d& p_W) {
    ++distance_queries_;
    return world_.sphereDistance(p_W, radius_mm_);
  }
  // Inside the region.
  bool inside(const Eigen::Vector3d& p_W) const { return region_.contains(p_W); }
  // Inside the region and free with the safety margin.
  bool valid(const Eigen::Vector3d& p_W) {
    if (!region_.contains(p_W)) return false;
    ++free_queries_;
    return world_.sphereFree(p_W, radius_mm_ + margin_mm_);
  }
  // Central-difference gradient of clearance(), step h_mm; zero where flat.
  Eigen::Vector3d gradient(const Eigen::Vector3d& p_W, double h_mm);

  double radiusMm() const { return radius_mm_; }
  double marginMm() const { return margin_mm_; }
  // The region's box (the OMPL state space's bounds) and the region itself.
  const Aabb& bounds() const { return region_.box; }
  const Region& region() const { return region_; }
  CollisionWorld& world() { return world_; }
  std::uint64_t distanceQueries() const { return distance_queries_; }
  std::uint64_t freeQueries() const { return free_queries_; }

 private:
  CollisionWorld& world_;
  double radius_mm_;
  double margin_mm_;
  Region region_;
  std::uint64_t distance_queries_ = 0;
  std::uint64_t free_queries_ = 0;
};

}  // namespace narrowgap::planner_ompl
