#include "narrowgap/conformance/obstacle_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "narrowgap/closest_points.h"

namespace narrowgap::conformance {
namespace {

double boxSignedDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = (p - center).cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

// Closest point parameter of p on the segment [a, b].
double closestParameter(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

// Slab test of the closed segment [a, b] against an axis-aligned box.
bool segmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i];
    double tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

void ObstacleWorld::addBox(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W, std::string name) {
  boxes_.push_back({0.5 * (min_W + max_W), 0.5 * (max_W - min_W).cwiseAbs(), std::move(name)});
}

void ObstacleWorld::addCapsule(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p1_W, double radius_mm,
                               std::string name) {
  capsules_.push_back({p0_W, p1_W, radius_mm, std::move(name)});
}

std::shared_ptr<const SceneGeometry> ObstacleWorld::scene(const Aabb& workspace) const {
  auto scene = std::make_shared<SceneGeometry>();
  for (const auto& b : boxes_) {
    Obstacle o;
    o.name = b.name;
    o.shape = Shape::box(2.0 * b.half);
    o.X_WO.translation() = b.center;
    scene->obstacles.push_back(o);
  }
  for (const auto& c : capsules_) {
    Obstacle o;
    o.name = c.name;
    const Eigen::Vector3d axis = c.p1 - c.p0;
    o.shape = Shape::capsule(c.radius, axis.norm());
    o.X_WO.translation() = 0.5 * (c.p0 + c.p1);
    if (axis.norm() > 0.0) {
      o.X_WO.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    }
    scene->obstacles.push_back(o);
  }
  scene->workspace = workspace;
  return scene;
}

double ObstacleWorld::pointDistance(const Eigen::Vector3d& p_W, int* obstacle) const {
  double best = std::numeric_limits<double>::infinity();
  int index = -1;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const double d = boxSignedDistance(p_W, boxes_[i].center, boxes_[i].half);
    if (d < best) {
      best = d;
      index = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < capsules_.size(); ++i) {
    const Capsule& c = capsules_[i];
    const double t = closestParameter(p_W, c.p0, c.p1);
    const double d = (p_W - (c.p0 + t * (c.p1 - c.p0))).norm() - c.radius;
    if (d < best) {
      best = d;
      index = static_cast<int>(boxes_.size() + i);
    }
  }
  if (obstacle != nullptr) *obstacle = index;
  return best;
}

CollisionCapabilities ObstacleWorld::capabilities() const {
  CollisionCapabilities caps;
  caps.distance_tolerance_mm = 0.0;
  caps.penetration_tolerance_mm = 0.0;
  caps.meshes = false;
  caps.self_collision = false;
  caps.mesh_interior_is_solid = false;
  return caps;
}

std::unique_ptr<CollisionWorld> ObstacleWorld::clone() const {
  auto copy = std::make_unique<ObstacleWorld>();
  copy->boxes_ = boxes_;
  copy->capsules_ = capsules_;
  return copy;
}

void ObstacleWorld::setBodyPoses(std::span<const Eigen::Isometry3d> /*X_WS*/) {}

void ObstacleWorld::bodyDistances(const DistanceQuery& /*query*/, std::vector<ShapeDistance>& out) { out.clear(); }

void ObstacleWorld::selfDistances(double /*max_distance_mm*/, std::vector<ShapeDistance>& out) { out.clear(); }

bool ObstacleWorld::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  ++queries_;
  for (const auto& b : boxes_) {
    if (segmentHitsBox(a_W, b_W, b.center - b.half, b.center + b.half)) return true;
  }
  for (const auto& c : capsules_) {
    if (closestPointsOfSegments(a_W, b_W, c.p0, c.p1).distance_sq <= c.radius * c.radius) return true;
  }
  return false;
}

double ObstacleWorld::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  ++queries_;
  return pointDistance(center_W, obstacle) - radius_mm;
}

bool ObstacleWorld::sphereFree(const Eigen::Vector3d& center_W, double radius_mm) {
  ++queries_;
  return pointDistance(center_W, nullptr) > radius_mm;
}

}  // namespace narrowgap::conformance
