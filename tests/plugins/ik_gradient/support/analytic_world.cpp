#include "analytic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace narrowgap::testing {
namespace {

// Closest point to p on segment [a, b].
Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Closest points c1 on [p1, q1] and c2 on [p2, q2] (Ericson, Real-Time Collision Detection, 5.1.9).
void closestSegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                           const Eigen::Vector3d& q2, Eigen::Vector3d& c1, Eigen::Vector3d& c2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-12;
  double s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) {
  } else if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
}

// Unit vector along v, or a fixed one when v vanishes.
Eigen::Vector3d direction(const Eigen::Vector3d& v) {
  const double len = v.norm();
  return len > 1e-12 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::UnitZ();
}

}  // namespace

AnalyticWorld::AnalyticWorld(std::shared_ptr<const BodyGeometry> body, std::vector<SphereObstacle> obstacles)
    : body_(std::move(body)), obstacles_(std::move(obstacles)), segments_(body_->shapes.size()) {}

CollisionCapabilities AnalyticWorld::capabilities() const {
  CollisionCapabilities caps;
  caps.meshes = false;
  return caps;
}

std::unique_ptr<CollisionWorld> AnalyticWorld::clone() const {
  auto copy = std::make_unique<AnalyticWorld>(body_, obstacles_);
  copy->segments_ = segments_;
  return copy;
}

void AnalyticWorld::setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != segments_.size()) throw std::invalid_argument("AnalyticWorld: wrong number of poses");
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Shape& shape = body_->shapes[i].shape;
    Eigen::Vector3d half_axis_S = Eigen::Vector3d::Zero();
    double radius = shape.radius_mm;
    if (shape.type == ShapeType::kCapsule || shape.type == ShapeType::kCylinder) {
      half_axis_S = 0.5 * shape.length_mm * Eigen::Vector3d::UnitZ();
    } else if (shape.type == ShapeType::kBox) {
      Eigen::Index longest = 0;
      shape.size_mm.maxCoeff(&longest);
      Eigen::Vector3d rest = 0.5 * shape.size_mm;
      rest[longest] = std::numeric_limits<double>::infinity();
      radius = rest.minCoeff();
      half_axis_S[longest] = std::max(0.0, 0.5 * shape.size_mm[longest] - radius);
    }
    segments_[i].a = X_WS[i] * (-half_axis_S);
    segments_[i].b = X_WS[i] * half_axis_S;
    segments_[i].radius_mm = radius;
  }
}

ShapeDistance AnalyticWorld::shapeDistance(int shape) const {
  ShapeDistance best;
  best.shape = shape;
  const Segment& s = segments_[shape];
  for (std::size_t o = 0; o < obstacles_.size(); ++o) {
    const Eigen::Vector3d p = closestOnSegment(s.a, s.b, obstacles_[o].center_W);
    const Eigen::Vector3d n = direction(p - obstacles_[o].center_W);
    const double d = (p - obstacles_[o].center_W).norm() - s.radius_mm - obstacles_[o].radius_mm;
    if (d < best.distance_mm) {
      best.distance_mm = d;
      best.obstacle = static_cast<int>(o);
      best.normal_W = n;
      best.p_W_shape = p - s.radius_mm * n;
      best.p_W_obstacle = obstacles_[o].center_W + obstacles_[o].radius_mm * n;
    }
  }
  return best;
}

void AnalyticWorld::bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) {
  ++body_queries_;
  out.clear();
  const auto visit = [&](int shape) {
    const ShapeDistance d = shapeDistance(shape);
    if (d.obstacle >= 0 && d.distance_mm <= query.max_distance_mm) out.push_back(d);
  };
  if (query.all) {
    for (int s = 0; s < static_cast<int>(segments_.size()); ++s) visit(s);
  } else {
    for (int s : query.shapes) visit(s);
  }
}

void AnalyticWorld::selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) {
  ++self_queries_;
  out.clear();
  for (const auto& [i, j] : body_->self_pairs) {
    Eigen::Vector3d ci, cj;
    closestSegmentSegment(segments_[i].a, segments_[i].b, segments_[j].a, segments_[j].b, ci, cj);
    const double d = (ci - cj).norm() - segments_[i].radius_mm - segments_[j].radius_mm;
    if (d > max_distance_mm) continue;
    ShapeDistance sd;
    sd.shape = i;
    sd.obstacle = j;
    sd.distance_mm = d;
    sd.normal_W = direction(ci - cj);
    sd.p_W_shape = ci - segments_[i].radius_mm * sd.normal_W;
    sd.p_W_obstacle = cj + segments_[j].radius_mm * sd.normal_W;
    out.push_back(sd);
  }
}

bool AnalyticWorld::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  for (const SphereObstacle& o : obstacles_) {
    if ((closestOnSegment(a_W, b_W, o.center_W) - o.center_W).norm() <= o.radius_mm) return true;
  }
  return false;
}

double AnalyticWorld::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < obstacles_.size(); ++o) {
    const double d = (center_W - obstacles_[o].center_W).norm() - radius_mm - obstacles_[o].radius_mm;
    if (d < best) {
      best = d;
      if (obstacle) *obstacle = static_cast<int>(o);
    }
  }
  return best;
}

}  // namespace narrowgap::testing
