#include "ode_contacts.h"

#include <algorithm>
#include <mutex>
#include <vector>

#include "ode_runtime.h"

namespace narrowgap::collision_ode {
namespace {

Vec3 toVec(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

thread_local std::vector<dContactGeom> t_contacts(kMaxContacts);

int collide(dGeomID probe, dGeomID target, bool mesh) {
  if (mesh) {
    std::lock_guard<std::mutex> lock(meshLock());
    return dCollide(probe, target, kMaxContacts, t_contacts.data(), sizeof(dContactGeom));
  }
  return dCollide(probe, target, kMaxContacts, t_contacts.data(), sizeof(dContactGeom));
}

// The point of segment [a, b] on the line through p along n (the nearest to it).
Vec3 axisPointOnLine(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& n) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0.0) return a;
  // Minimise |(a + t d - p) x n|^2: the component of a + t d - p across n.
  const Vec3 d_perp = d - d.dot(n) * n;
  const double denom = d_perp.squaredNorm();
  if (denom <= 1e-12 * dd) return d.dot(n) <= 0.0 ? b : a;  // along n: the end deepest against n
  const Vec3 w = (a - p) - (a - p).dot(n) * n;
  const double t = std::clamp(-w.dot(d_perp) / denom, 0.0, 1.0);
  return a + t * d;
}

}  // namespace

std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 12> boxEdges(const Eigen::Vector3d& h) {
  std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 12> edges;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d e0, e1;
      e0[axis] = -h[axis];
      e1[axis] = h[axis];
      e0[u] = e1[u] = (k & 1 ? 1 : -1) * h[u];
      e0[v] = e1[v] = (k & 2 ? 1 : -1) * h[v];
      edges[4 * axis + k] = {e0, e1};
    }
  }
  return edges;
}

void setPose(dGeomID g, const Eigen::Isometry3d& X) {
  const Vec3 p = X.translation();
  dGeomSetPosition(g, p.x(), p.y(), p.z());
  dMatrix3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[4 * i + j] = X.linear()(i, j);
    R[4 * i + 3] = 0.0;
  }
  dGeomSetRotation(g, R);
}

bool deepest(dGeomID probe, dGeomID target, bool mesh, Contact* best) {
  const int count = collide(probe, target, mesh);
  bool found = false;
  for (int i = 0; i < count; ++i) {
    const dContactGeom& c = t_contacts[i];
    if (!std::isfinite(c.depth) || c.depth <= best->depth) continue;
    Vec3 n = toVec(c.normal);
    if (c.g1 != probe) n = -n;
    const double norm = n.norm();
    if (!(norm > 0.5)) continue;  // ODE gives unit normals; anything else is not a contact
    best->depth = c.depth;
    best->pos = toVec(c.pos);
    best->n = n / norm;
    found = true;
  }
  return found;
}

bool nearestOnMesh(dGeomID probe, const Vec3& c, dGeomID target, Contact* best) {
  const int count = collide(probe, target, true);
  bool found = false;
  double best_sq = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const Vec3 pos = toVec(t_contacts[i].pos);
    const double sq = (c - pos).squaredNorm();
    if (!std::isfinite(sq) || sq >= best_sq) continue;
    best_sq = sq;
    best->pos = pos;
    const double dist = std::sqrt(sq);
    Vec3 n = toVec(t_contacts[i].normal);
    if (t_contacts[i].g1 != probe) n = -n;
    best->n = dist > 1e-9 ? Vec3((c - pos) / dist) : Vec3(n.normalized());
    best->depth = dGeomSphereGetRadius(probe) - dist;
    found = true;
  }
  return found;
}

ShapeDistance fromContact(const Vec3& a, const Vec3& b, double r, double m, const Contact& c) {
  ShapeDistance d;
  d.distance_mm = m - c.depth;
  d.normal_W = c.n;
  const Vec3 axis = axisPointOnLine(a, b, c.pos, c.n);
  d.p_W_shape = axis - r * c.n;
  d.p_W_obstacle = d.p_W_shape - d.distance_mm * c.n;
  return d;
}

Eigen::Isometry3d segmentPose(const Vec3& a, const Vec3& b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Vec3 d = b - a;
  X.translation() = 0.5 * (a + b);
  if (d.norm() > 0.0) X.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  return X;
}

}  // namespace narrowgap::collision_ode
