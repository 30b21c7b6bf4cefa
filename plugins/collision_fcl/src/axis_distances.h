// Closed forms and helpers of the fcl backend's distances: an axis (a
// sphere's centre or a capsule's segment, with a radius) against spheres,
// capsules, boxes and cylinders, and the boxes of the broad phase. Inline:
// they are the hot path of every query and must stay inlined into it.
#pragma once

#include <fcl/common/types.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "fcl_model.h"

namespace narrowgap::collision_fcl {

inline constexpr double kTouch_mm = 1e-9;  // shapes this close count as touching

inline Vec3 anyPerpendicular(const Vec3& v) {
  const Vec3 helper = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 p = v.cross(helper);
  const double n = p.norm();
  return n > 0.0 ? Vec3(p / n) : Vec3(Vec3::UnitZ());
}

// A direction to separate two axes that meet: across both, else across one.
inline Vec3 separatingDirection(const Vec3& a1, const Vec3& b1, const Vec3& a2, const Vec3& b2) {
  const Vec3 d1 = b1 - a1;
  const Vec3 d2 = b2 - a2;
  const Vec3 c = d1.cross(d2);
  if (c.norm() > 1e-12 * (d1.norm() * d2.norm() + 1e-300)) return c.normalized();
  if (d1.squaredNorm() > 0.0) return anyPerpendicular(d1);
  if (d2.squaredNorm() > 0.0) return anyPerpendicular(d2);
  return Vec3::UnitZ();
}

// The same pair seen from the other shape.
inline ShapeDistance flipped(const ShapeDistance& d) {
  ShapeDistance f = d;
  std::swap(f.p_W_shape, f.p_W_obstacle);
  f.normal_W = -d.normal_W;
  return f;
}

// Distance from an axis (segment [a, b], radius r) to what has signed
// distance phi at p_axis with surface point q and outward direction n there.
inline ShapeDistance fromAxis(double phi, const Vec3& p_axis, const Vec3& q, const Vec3& n, double r) {
  ShapeDistance d;
  d.distance_mm = phi - r;
  d.p_W_shape = p_axis - r * n;
  d.p_W_obstacle = q;
  d.normal_W = n;
  return d;
}

inline ShapeDistance axisVsAxis(const Vec3& a1, const Vec3& b1, double r1, const Vec3& a2, const Vec3& b2, double r2) {
  const SegmentClosestPoints sp = closestPointsOfSegments(a1, b1, a2, b2);
  const Vec3 diff = sp.on_a - sp.on_b;
  const double d = diff.norm();
  const Vec3 n = d > 0.0 ? Vec3(diff / d) : separatingDirection(a1, b1, a2, b2);
  return fromAxis(d - r2, sp.on_a, sp.on_b + r2 * n, n, r1);
}

// Axis against a solid convex primitive given by its signed distance in its
// frame P: phi alone for the search, sdf with the closest point at its end.
template <typename Phi, typename Sdf>
inline ShapeDistance axisVsConvex(const Vec3& a, const Vec3& b, double r, const Eigen::Isometry3d& X_WP, const Phi& phi,
                                  const Sdf& sdf) {
  const Eigen::Isometry3d X_PW = X_WP.inverse();
  const Vec3 a_P = X_PW * a;
  const Vec3 b_P = X_PW * b;
  const double t = a_P == b_P ? 0.0 : minimizeAlongSegment(a_P, b_P, phi);
  const Vec3 p_P = a_P + t * (b_P - a_P);
  const SurfacePoint s = sdf(p_P);
  return fromAxis(s.phi, X_WP * p_P, X_WP * s.q, X_WP.linear() * s.n, r);
}

inline ShapeDistance axisVsBox(const Vec3& a, const Vec3& b, double r, const Eigen::Isometry3d& X_WB,
                               const Vec3& half) {
  return axisVsConvex(
      a, b, r, X_WB, [&](const Vec3& p) { return boxPhi(p, half); }, [&](const Vec3& p) { return boxSdf(p, half); });
}

inline ShapeDistance axisVsCylinder(const Vec3& a, const Vec3& b, double r, const ObstacleModel& ob) {
  return axisVsConvex(
      a, b, r, ob.X_WO, [&](const Vec3& p) { return cylinderPhi(p, ob.radius_mm, ob.half_length_mm); },
      [&](const Vec3& p) { return cylinderSdf(p, ob.radius_mm, ob.half_length_mm); });
}

// A lower bound of the distance from axis [a, b] (radius r) to a box or a
// cylinder obstacle, a few operations against the search's forty: the box
// against the segment's bounding box in the box's frame; the cylinder as the
// capsule around it. Exact where the closest point lies on a box face or on
// the cylinder's side, which is where most near misses are. Callers skip the
// search when the bound exceeds their limit by more than kBoundSlack_mm, so
// that rounding in the bound never drops a pair at the limit.
inline constexpr double kBoundSlack_mm = 1e-9;
inline double convexLowerBound(const Vec3& a, const Vec3& b, double r, const ObstacleModel& ob) {
  if (ob.type == ShapeType::kBox) {
    const Vec3 a_O = ob.X_OW * a;
    const Vec3 b_O = ob.X_OW * b;
    const Vec3 gap = (a_O.cwiseMin(b_O) - ob.half_mm).cwiseMax(-ob.half_mm - a_O.cwiseMax(b_O)).cwiseMax(0.0);
    return gap.norm() - r;
  }
  return std::sqrt(closestPointsOfSegments(a, b, ob.p_W_a, ob.p_W_b).distance_sq) - ob.radius_mm - r;
}

inline bool segmentHitsBox(const Vec3& a, const Vec3& b, const Vec3& half) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    const double h = half[k] + kTouch_mm;
    if (std::abs(d[k]) < 1e-300) {
      if (std::abs(a[k]) > h) return false;
      continue;
    }
    double ta = (-h - a[k]) / d[k];
    double tb = (h - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The index of the unordered shape pair {a, b} in WorldModel::pair_begin, n shapes.
inline std::size_t shapePairKey(int a, int b, std::size_t n) {
  return static_cast<std::size_t>(std::min(a, b)) * n + static_cast<std::size_t>(std::max(a, b));
}

inline Aabb boxAround(const Vec3& a, const Vec3& b, double r) {
  Aabb box;
  box.min_mm = a.cwiseMin(b).array() - r;
  box.max_mm = a.cwiseMax(b).array() + r;
  return box;
}

inline Aabb orientedBoxAabb(const Eigen::Isometry3d& X_WB, const Vec3& half) {
  const Vec3 extent = X_WB.linear().cwiseAbs() * half;
  Aabb box;
  box.min_mm = X_WB.translation() - extent;
  box.max_mm = X_WB.translation() + extent;
  return box;
}

inline fcl::Transform3d toFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = X.linear();
  tf.translation() = X.translation();
  return tf;
}

}  // namespace narrowgap::collision_fcl
