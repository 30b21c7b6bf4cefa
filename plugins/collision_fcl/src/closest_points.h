// Closed-form closest points and signed distances between points, segments,
// triangles and convex primitives. Everything here is exact up to rounding,
// except minimizeAlongSegment(), which minimises a convex function to within
// 5e-8 mm (see there).
//
// Units: mm; all inputs in one common frame, which the caller chooses.
#pragma once

#include <Eigen/Core>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include "narrowgap/closest_points.h"

namespace narrowgap::collision_fcl {

using Vec3 = Eigen::Vector3d;

// The closest boundary point of a solid and the signed distance to it.
// phi > 0 outside, < 0 inside; n is the outward unit gradient of phi at the
// query point (on the boundary, the outward face normal).
struct SurfacePoint {
  double phi = 0.0;
  Vec3 q = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
};

// Parameter in [0, 1] of the point of [a, b] closest to p.
double closestSegmentParameter(const Vec3& p, const Vec3& a, const Vec3& b);

// The feature of a triangle a closest point lies on.
enum class TriangleFeature { kFace, kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA };

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision
// Detection 5.1.5), and the feature it lies on when `feature` is given.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            TriangleFeature* feature = nullptr);

// Closest points of segment [s0, s1] and triangle (a, b, c); distance 0 when
// the segment crosses the triangle (then p_segment == p_triangle is the crossing).
struct SegmentTriangle {
  Vec3 p_segment = Vec3::Zero();
  Vec3 p_triangle = Vec3::Zero();
  double t = 0.0;  // parameter of p_segment on the segment
  double distance_sq = 0.0;
};
SegmentTriangle closestSegmentTriangle(const Vec3& s0, const Vec3& s1, const Vec3& a, const Vec3& b, const Vec3& c);

// Where the closed segment [s0, s1] crosses the plane of triangle (a, b, c)
// inside the triangle: returns false when it does not (or is parallel to the
// plane). `t` is the parameter of the crossing. `ambiguous` is set when the
// crossing lies within a relative 1e-9 of an edge or the segment is nearly
// parallel to the plane, which parity tests must treat as unreliable.
bool segmentCrossesTriangle(const Vec3& s0, const Vec3& s1, const Vec3& a, const Vec3& b, const Vec3& c, double* t,
                            bool* ambiguous);

// Signed distance of p to solid primitives in their own frames: a box of half
// extents h centred on the origin; a cylinder of radius r and half length hl
// along z; a sphere of radius r at the origin.
SurfacePoint boxSdf(const Vec3& p, const Vec3& h);
SurfacePoint cylinderSdf(const Vec3& p, double r, double hl);
SurfacePoint sphereSdf(const Vec3& p, double r);

// The signed distances alone, equal to boxSdf(p, h).phi and
// cylinderSdf(p, r, hl).phi up to rounding: what the segment searches below
// evaluate dozens of times a query, inline and without the closest point.
inline double boxPhi(const Vec3& p, const Vec3& h) {
  const Vec3 d = p.cwiseAbs() - h;
  const double outside = d.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : d.maxCoeff();
}
inline double cylinderPhi(const Vec3& p, double r, double hl) {
  const double dr = std::sqrt(p.x() * p.x() + p.y() * p.y()) - r;
  const double dz = std::abs(p.z()) - hl;
  if (dr > 0.0 || dz > 0.0) {
    const double er = std::max(dr, 0.0);
    const double ez = std::max(dz, 0.0);
    return std::sqrt(er * er + ez * ez);
  }
  return std::max(dr, dz);
}

// The point of segment [a, b] where a convex signed distance function is least,
// found by golden-section search (the signed distance of a convex solid is a
// convex function, so its restriction to a segment has one minimum interval).
// Returns the parameter t in [0, 1].
//
// The search stops when the bracket is kBracket_mm long on the segment: a
// signed distance changes by at most the distance moved, so the value at the
// bracket's middle is then within kBracket_mm / 2 = 5e-8 mm of the least one,
// a twentieth of the backend's declared 1e-6 mm. A 300 mm forearm axis needs
// 45 steps instead of a fixed 60.
template <typename Sdf>
double minimizeAlongSegment(const Vec3& a, const Vec3& b, const Sdf& sdf) {
  constexpr double kInvPhi = 0.6180339887498949;
  constexpr double kBracket_mm = 1e-7;
  constexpr int kMaxIterations = 60;  // 0.618^60 ~ 3e-13 of the segment length
  const double stop = kBracket_mm / std::max((b - a).norm(), kBracket_mm);
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo);
  double x2 = lo + kInvPhi * (hi - lo);
  double f1 = sdf(a + x1 * (b - a));
  double f2 = sdf(a + x2 * (b - a));
  for (int i = 0; i < kMaxIterations && hi - lo > stop; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = sdf(a + x1 * (b - a));
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = sdf(a + x2 * (b - a));
    }
  }
  // The ends are candidates too: the search brackets an interior minimum and
  // converges to an end only asymptotically.
  double best_t = 0.5 * (lo + hi);
  double best = sdf(a + best_t * (b - a));
  const double f0 = sdf(a);
  const double f_1 = sdf(b);
  if (f0 <= best) {
    best = f0;
    best_t = 0.0;
  }
  if (f_1 < best) best_t = 1.0;
  return best_t;
}

}  // namespace narrowgap::collision_fcl
