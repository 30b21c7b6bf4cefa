#include "closest_points.h"

#include <Eigen/Geometry>  // cross(); Eigen/Core only declares it
#include <algorithm>
#include <cmath>
#include <limits>

namespace narrowgap::collision_fcl {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace

double closestSegmentParameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0.0) return 0.0;
  return clamp01((p - a).dot(d) / dd);
}

// Ericson, Real-Time Collision Detection, 5.1.9.
// Ericson, Real-Time Collision Detection, 5.1.5.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleFeature* feature) {
  TriangleFeature unused;
  TriangleFeature& f = feature ? *feature : unused;
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    f = TriangleFeature::kVertexA;
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    f = TriangleFeature::kVertexB;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    f = TriangleFeature::kEdgeAB;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    f = TriangleFeature::kVertexC;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    f = TriangleFeature::kEdgeCA;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    f = TriangleFeature::kEdgeBC;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = va + vb + vc;
  f = TriangleFeature::kFace;
  if (denom <= 0.0) return a;  // degenerate triangle: every region test failed
  const double v = vb / denom;
  const double w = vc / denom;
  return a + ab * v + ac * w;
}

SegmentTriangle closestSegmentTriangle(const Vec3& s0, const Vec3& s1, const Vec3& a, const Vec3& b, const Vec3& c) {
  SegmentTriangle best;
  // A crossing of the triangle's interior is the one case the features below miss.
  const Vec3 n = (b - a).cross(c - a);
  const double h0 = n.dot(s0 - a);
  const double h1 = n.dot(s1 - a);
  if ((h0 <= 0.0 && h1 >= 0.0) || (h0 >= 0.0 && h1 <= 0.0)) {
    if (h0 != h1) {
      const double t = h0 / (h0 - h1);
      const Vec3 x = s0 + t * (s1 - s0);
      const Vec3 q = closestPointOnTriangle(x, a, b, c);
      const double scale = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (s1 - s0).squaredNorm()});
      if ((x - q).squaredNorm() <= 1e-24 * scale) {
        best.p_segment = x;
        best.p_triangle = x;
        best.t = t;
        best.distance_sq = 0.0;
        return best;
      }
    }
  }
  best.distance_sq = std::numeric_limits<double>::infinity();
  auto consider = [&](const Vec3& ps, const Vec3& pt, double t) {
    const double d = (ps - pt).squaredNorm();
    if (d < best.distance_sq) {
      best.distance_sq = d;
      best.p_segment = ps;
      best.p_triangle = pt;
      best.t = t;
    }
  };
  consider(s0, closestPointOnTriangle(s0, a, b, c), 0.0);
  consider(s1, closestPointOnTriangle(s1, a, b, c), 1.0);
  const Vec3* edges[3][2] = {{&a, &b}, {&b, &c}, {&c, &a}};
  for (const auto& e : edges) {
    const SegmentClosestPoints sp = closestPointsOfSegments(s0, s1, *e[0], *e[1]);
    consider(sp.on_a, sp.on_b, sp.s);
  }
  return best;
}

bool segmentCrossesTriangle(const Vec3& s0, const Vec3& s1, const Vec3& a, const Vec3& b, const Vec3& c, double* t,
                            bool* ambiguous) {
  constexpr double kEdgeEps = 1e-9;
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 d = s1 - s0;
  const Vec3 pvec = d.cross(e2);
  const double det = e1.dot(pvec);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (std::abs(det) <= 1e-12 * scale) {
    // Parallel: only a segment lying in the plane could touch, which a parity
    // count cannot use.
    const Vec3 n = e1.cross(e2);
    const double nn = n.norm();
    if (nn > 0.0 && std::abs(n.dot(s0 - a)) <= 1e-9 * nn * std::max(1.0, d.norm())) *ambiguous = true;
    return false;
  }
  const double inv = 1.0 / det;
  const Vec3 tvec = s0 - a;
  const double u = tvec.dot(pvec) * inv;
  if (u < -kEdgeEps || u > 1.0 + kEdgeEps) return false;
  const Vec3 qvec = tvec.cross(e1);
  const double v = d.dot(qvec) * inv;
  if (v < -kEdgeEps || u + v > 1.0 + kEdgeEps) return false;
  const double tt = e2.dot(qvec) * inv;
  if (tt < -kEdgeEps || tt > 1.0 + kEdgeEps) return false;
  if (u < kEdgeEps || v < kEdgeEps || u + v > 1.0 - kEdgeEps || tt < kEdgeEps || tt > 1.0 - kEdgeEps) {
    *ambiguous = true;
  }
  *t = std::clamp(tt, 0.0, 1.0);
  return true;
}

SurfacePoint boxSdf(const Vec3& p, const Vec3& h) {
  SurfacePoint out;
  const Vec3 d = p.cwiseAbs() - h;
  if ((d.array() > 0.0).any()) {
    out.q = p.cwiseMax(-h).cwiseMin(h);
    const Vec3 diff = p - out.q;
    out.phi = diff.norm();
    out.n = diff / out.phi;
    return out;
  }
  int k = 0;
  out.phi = d.maxCoeff(&k);
  const double side = p[k] < 0.0 ? -1.0 : 1.0;
  out.q = p;
  out.q[k] = side * h[k];
  out.n = Vec3::Zero();
  out.n[k] = side;
  return out;
}

SurfacePoint cylinderSdf(const Vec3& p, double r, double hl) {
  SurfacePoint out;
  const double rho = std::hypot(p.x(), p.y());
  const double ux = rho > 0.0 ? p.x() / rho : 1.0;
  const double uy = rho > 0.0 ? p.y() / rho : 0.0;
  const double dr = rho - r;
  const double dz = std::abs(p.z()) - hl;
  const double side = p.z() < 0.0 ? -1.0 : 1.0;
  if (dr > 0.0 || dz > 0.0) {
    const double cr = std::min(rho, r);
    out.q = Vec3(ux * cr, uy * cr, std::clamp(p.z(), -hl, hl));
    const Vec3 diff = p - out.q;
    out.phi = diff.norm();
    out.n = diff / out.phi;
  } else if (dr > dz) {
    out.phi = dr;
    out.q = Vec3(ux * r, uy * r, p.z());
    out.n = Vec3(ux, uy, 0.0);
  } else {
    out.phi = dz;
    out.q = Vec3(p.x(), p.y(), side * hl);
    out.n = Vec3(0.0, 0.0, side);
  }
  return out;
}

SurfacePoint sphereSdf(const Vec3& p, double r) {
  SurfacePoint out;
  const double rho = p.norm();
  out.n = rho > 0.0 ? Vec3(p / rho) : Vec3(Vec3::UnitZ());
  out.phi = rho - r;
  out.q = out.n * r;
  return out;
}

}  // namespace narrowgap::collision_fcl
