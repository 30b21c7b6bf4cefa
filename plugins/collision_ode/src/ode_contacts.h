// ODE's contacts turned into the pieces of a signed distance: the deepest
// contact of a probe geom, the exact nearest point on a trimesh, the answer
// of an inflated swept sphere, poses, the edges of a box, and the minimiser
// of the axis searches.
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "narrowgap/collision_world.h"

namespace narrowgap::collision_ode {

using Vec3 = Eigen::Vector3d;

inline constexpr double kPad_mm = 1.0;     // margin beyond a bounded query: touching shapes are in contact
inline constexpr double kTouch_mm = 1e-6;  // segment ends this close to a mesh touch it
inline constexpr int kMaxContacts = 4096;  // per dCollide; ODE stops at this many (a probe touching more triangles)
inline constexpr int kSamples = 9;         // axis samples of a capsule against a mesh
inline constexpr double kGrowth = 4.0;     // margin growth of unbounded queries
// ODE's sphere at the mesh tree's nearest point reaches this far past the
// tree's distance: beyond OPCODE's single-precision vertices (1e-4 mm at 2 m).
inline constexpr double kConfirm_mm = 0.01;

// The twelve edges of a box of half extents h, in its frame: along each axis,
// the two other coordinates at their four sign combinations.
std::array<std::pair<Vec3, Vec3>, 12> boxEdges(const Vec3& h);

void setPose(dGeomID g, const Eigen::Isometry3d& X);

// The deepest contact of `probe` against `target`, its normal turned to the
// direction in which the probe moves to separate.
struct Contact {
  double depth = -std::numeric_limits<double>::infinity();
  Vec3 pos = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
};

// The deepest contact of probe against target if they touch (meshes under meshLock()).
bool deepest(dGeomID probe, dGeomID target, bool mesh, Contact* best);

// A sphere probe centred at c against a trimesh. ODE's sphere-triangle
// contact point is the triangle's closest point to c, but its depth is
// projected on the face normal (short near edges and vertices): the distance
// is taken from the point instead, |c - pos|, exact.
bool nearestOnMesh(dGeomID probe, const Vec3& c, dGeomID target, Contact* best);

// A swept sphere's (segment [a, b], radius r) answer from the deepest contact
// of its copy inflated by m.
ShapeDistance fromContact(const Vec3& a, const Vec3& b, double r, double m, const Contact& c);

// The pose of a capsule geom (axis along z) with axis [a, b].
Eigen::Isometry3d segmentPose(const Vec3& a, const Vec3& b);

// Brent's minimiser of f on [lo, hi] (golden section with parabolic steps),
// to `tol` in the argument. f must be finite on [lo, hi].
template <typename F>
inline void brentMinimise(double lo, double hi, double tol, const F& f) {
  constexpr double kGolden = 0.3819660112501051;
  double a = lo;
  double b = hi;
  double x = a + kGolden * (b - a);
  double w = x;
  double v = x;
  double fx = f(x);
  double fw = fx;
  double fv = fx;
  double d = 0.0;
  double e = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double xm = 0.5 * (a + b);
    const double tol2 = 2.0 * tol;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) return;
    bool golden = true;
    if (std::abs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_before = e;
      e = d;
      if (std::isfinite(p) && std::isfinite(q) && std::abs(p) < std::abs(0.5 * q * e_before) && p > q * (a - x) &&
          p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = x >= xm ? a - x : b - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d >= 0.0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
}

}  // namespace narrowgap::collision_ode
