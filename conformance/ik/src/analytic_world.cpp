#include "narrowgap/conformance/analytic_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "narrowgap/closest_points.h"

namespace narrowgap::conformance {
namespace {

// The segment of a sphere (both ends at the centre) or a capsule, in W.
void segmentOf(const Shape& shape, const Eigen::Isometry3d& X_WS, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  const double half = shape.type == ShapeType::kCapsule ? 0.5 * shape.length_mm : 0.0;
  a = X_WS * Eigen::Vector3d(0.0, 0.0, -half);
  b = X_WS * Eigen::Vector3d(0.0, 0.0, half);
}

Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 1e-12 ? Eigen::Vector3d(v / n) : fallback;
}

}  // namespace

ShapeDistance sweptSphereDistance(const Shape& a, const Eigen::Isometry3d& X_WA, const Shape& b,
                                  const Eigen::Isometry3d& X_WB) {
  Eigen::Vector3d a0, a1, b0, b1;
  segmentOf(a, X_WA, a0, a1);
  segmentOf(b, X_WB, b0, b1);
  const SegmentClosestPoints closest = closestPointsOfSegments(a0, a1, b0, b1);
  const Eigen::Vector3d& pa = closest.on_a;
  const Eigen::Vector3d& pb = closest.on_b;
  const double centre_distance = std::sqrt(closest.distance_sq);
  ShapeDistance out;
  out.normal_W = unitOr(pa - pb, Eigen::Vector3d::UnitZ());
  out.distance_mm = centre_distance - a.radius_mm - b.radius_mm;
  out.p_W_shape = pa - a.radius_mm * out.normal_W;
  out.p_W_obstacle = pb + b.radius_mm * out.normal_W;
  return out;
}

AnalyticWorld::AnalyticWorld(std::shared_ptr<const BodyGeometry> body, std::vector<SphereObstacle> obstacles)
    : body_(std::move(body)), obstacles_(std::move(obstacles)) {
  if (!body_) throw std::invalid_argument("AnalyticWorld: no body geometry");
  for (const BodyShape& s : body_->shapes) {
    if (s.shape.type != ShapeType::kSphere && s.shape.type != ShapeType::kCapsule && s.shape.type != ShapeType::kBox) {
      throw std::invalid_argument(std::string("AnalyticWorld: body shape type ") + shapeTypeName(s.shape.type) +
                                  " is not supported");
    }
  }
  X_WS_.assign(body_->shapes.size(), Eigen::Isometry3d::Identity());
}

CollisionCapabilities AnalyticWorld::capabilities() const {
  CollisionCapabilities c;
  c.meshes = false;
  c.self_collision = true;
  return c;
}

std::unique_ptr<CollisionWorld> AnalyticWorld::clone() const {
  auto copy = std::make_unique<AnalyticWorld>(body_, obstacles_);
  copy->X_WS_ = X_WS_;
  return copy;
}

void AnalyticWorld::setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != X_WS_.size()) throw std::invalid_argument("AnalyticWorld::setBodyPoses: wrong pose count");
  std::copy(X_WS.begin(), X_WS.end(), X_WS_.begin());
}

ShapeDistance AnalyticWorld::shapeToObstacle(int shape, int obstacle) const {
  const Shape& s = body_->shapes[shape].shape;
  const SphereObstacle& o = obstacles_[obstacle];
  ShapeDistance out;
  out.shape = shape;
  out.obstacle = obstacle;
  if (s.type == ShapeType::kBox) {
    const Eigen::Isometry3d& X = X_WS_[shape];
    const Eigen::Vector3d p = X.inverse() * o.center_W;
    const Eigen::Vector3d h = 0.5 * s.size_mm;
    const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
    if ((p - q).norm() > 0.0) {
      out.p_W_shape = X * q;
      out.normal_W = unitOr(out.p_W_shape - o.center_W, Eigen::Vector3d::UnitZ());
      out.distance_mm = (p - q).norm() - o.radius_mm;
    } else {
      // Centre inside the box: leave through the nearest face.
      int axis = 0;
      (h - p.cwiseAbs()).minCoeff(&axis);
      Eigen::Vector3d face = Eigen::Vector3d::Zero();
      face[axis] = p[axis] >= 0.0 ? 1.0 : -1.0;
      Eigen::Vector3d q_face = p;
      q_face[axis] = face[axis] * h[axis];
      out.p_W_shape = X * q_face;
      out.normal_W = -(X.linear() * face);
      out.distance_mm = -(h[axis] - std::abs(p[axis])) - o.radius_mm;
    }
    out.p_W_obstacle = o.center_W - o.radius_mm * out.normal_W;
    return out;
  }
  ShapeDistance d = sweptSphereDistance(s, X_WS_[shape], Shape::sphere(o.radius_mm),
                                        Eigen::Isometry3d(Eigen::Translation3d(o.center_W)));
  d.shape = shape;
  d.obstacle = obstacle;
  return d;
}

ShapeDistance AnalyticWorld::shapeDistance(int shape) const {
  ShapeDistance best;
  best.shape = shape;
  for (int o = 0; o < static_cast<int>(obstacles_.size()); ++o) {
    const ShapeDistance d = shapeToObstacle(shape, o);
    if (d.distance_mm < best.distance_mm) best = d;
  }
  return best;
}

void AnalyticWorld::bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) {
  ++queries_;
  out.clear();
  const int count = static_cast<int>(body_->shapes.size());
  const auto visit = [&](int s) {
    if (s < 0 || s >= count) return;
    const ShapeDistance d = shapeDistance(s);
    if (d.obstacle >= 0 && d.distance_mm <= query.max_distance_mm) out.push_back(d);
  };
  if (query.all) {
    for (int s = 0; s < count; ++s) visit(s);
  } else {
    for (int s : query.shapes) visit(s);
  }
}

void AnalyticWorld::selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) {
  ++queries_;
  out.clear();
  for (const auto& [a, b] : body_->self_pairs) {
    const Shape& sa = body_->shapes[a].shape;
    const Shape& sb = body_->shapes[b].shape;
    if (sa.type == ShapeType::kBox || sb.type == ShapeType::kBox) continue;
    ShapeDistance d = sweptSphereDistance(sa, X_WS_[a], sb, X_WS_[b]);
    if (d.distance_mm > max_distance_mm) continue;
    d.shape = a;
    d.obstacle = b;
    out.push_back(d);
  }
}

bool AnalyticWorld::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  for (const SphereObstacle& o : obstacles_) {
    if (closestPointsOfSegments(a_W, b_W, o.center_W, o.center_W).distance_sq <= o.radius_mm * o.radius_mm) return true;
  }
  return false;
}

double AnalyticWorld::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  double best = std::numeric_limits<double>::infinity();
  for (int o = 0; o < static_cast<int>(obstacles_.size()); ++o) {
    const double d = (center_W - obstacles_[o].center_W).norm() - obstacles_[o].radius_mm - radius_mm;
    if (d < best) {
      best = d;
      if (obstacle) *obstacle = o;
    }
  }
  return best;
}

}  // namespace narrowgap::conformance
