// Helpers shared by the manikin tests: an independent closed-form capsule
// distance (not the library's), and finite differences.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap::test {

// Distance between segments P(s) = p0 + s d1 and Q(t) = q0 + t d2, s, t in
// [0, 1]: the least of the interior stationary point (when it lies inside the
// unit square) and the best point on each of the four edges.
inline double segmentDistanceClosedForm(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                        const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const auto dist = [&](double s, double t) { return (r + s * d1 - t * d2).norm(); };
  const auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
  const double a = d1.dot(d1), b = d1.dot(d2), c = d2.dot(d2), d = d1.dot(r), e = d2.dot(r);
  double best = std::min({dist(0, 0), dist(0, 1), dist(1, 0), dist(1, 1)});
  // Edges: s fixed at 0 or 1, best t; t fixed, best s.
  if (c > 0) {
    for (double s : {0.0, 1.0}) best = std::min(best, dist(s, clamp01((e + s * b) / c)));
  }
  if (a > 0) {
    for (double t : {0.0, 1.0}) best = std::min(best, dist(clamp01((t * b - d) / a), t));
  }
  const double det = a * c - b * b;
  if (det > 1e-12 * a * c) {
    const double s = (b * e - c * d) / det, t = (a * e - b * d) / det;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) best = std::min(best, dist(s, t));
  }
  return best;
}

// The core segment of a sphere or capsule at pose X_WS.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> core(const Shape& shape, const Eigen::Isometry3d& X_WS) {
  const double h = shape.type == ShapeType::kCapsule ? 0.5 * shape.length_mm : 0.0;
  return {X_WS * Eigen::Vector3d(0, 0, -h), X_WS * Eigen::Vector3d(0, 0, h)};
}

inline double shapeDistance(const Shape& a, const Eigen::Isometry3d& X_WA, const Shape& b,
                            const Eigen::Isometry3d& X_WB) {
  const auto [a0, a1] = core(a, X_WA);
  const auto [b0, b1] = core(b, X_WB);
  return segmentDistanceClosedForm(a0, a1, b0, b1) - a.radius_mm - b.radius_mm;
}

// Signed distance from a point to a sphere or capsule.
inline double pointShapeDistance(const Eigen::Vector3d& p, const Shape& s, const Eigen::Isometry3d& X_WS) {
  const auto [a, b] = core(s, X_WS);
  return segmentDistanceClosedForm(p, p, a, b) - s.radius_mm;
}

// A configuration drawn uniformly within the joint limits (root translations
// within +-range_mm so that positions stay of body size).
inline Eigen::VectorXd randomConfiguration(const ManikinModel& model, std::mt19937& rng, double range_mm = 2000.0) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    double lo = model.links[i].lower, hi = model.links[i].upper;
    if (model.links[i].type == JointType::kPrismatic) {
      lo = std::max(lo, -range_mm);
      hi = std::min(hi, range_mm);
    }
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// World position of the joint of the link named `link` at configuration q.
inline Eigen::Vector3d jointPosition(const ManikinModel& model, const Eigen::VectorXd& q, const std::string& link) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  return data.p_WJ.at(model.linkIndex(link));
}

inline Eigen::Vector3d framePosition(const ManikinModel& model, const Eigen::VectorXd& q, const std::string& frame) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  return data.X_WF.at(model.frameIndex(frame)).translation();
}

}  // namespace narrowgap::test
