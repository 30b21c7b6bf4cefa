// Closest points of two segments, the closed form every swept-sphere
// (capsule) distance rests on; header-only, for the framework and backends.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace narrowgap {

// The closest points a0 + s (a1 - a0) and b0 + t (b1 - b0), s, t in [0, 1].
struct SegmentClosestPoints {
  double s = 0.0, t = 0.0;
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_b = Eigen::Vector3d::Zero();
  double distance_sq = 0.0;
};

// Ericson, Real-Time Collision Detection, 5.1.9. A segment may be a point
// (a0 == a1). Parallel segments have many closest pairs: s = 0 is taken.
inline SegmentClosestPoints closestPointsOfSegments(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                                    const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) {
  const auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
  const Eigen::Vector3d d1 = a1 - a0;
  const Eigen::Vector3d d2 = b1 - b0;
  const Eigen::Vector3d r = a0 - b0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  SegmentClosestPoints out;
  if (a <= 0.0 && e <= 0.0) {
    // both points
  } else if (a <= 0.0) {
    out.t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      out.s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      out.s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      out.t = (b * out.s + f) / e;
      if (out.t < 0.0) {
        out.t = 0.0;
        out.s = clamp01(-c / a);
      } else if (out.t > 1.0) {
        out.t = 1.0;
        out.s = clamp01((b - c) / a);
      }
    }
  }
  out.on_a = a0 + out.s * d1;
  out.on_b = b0 + out.t * d2;
  out.distance_sq = (out.on_a - out.on_b).squaredNorm();
  return out;
}

}  // namespace narrowgap
