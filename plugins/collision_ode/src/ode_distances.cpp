// A probe (a body shape, a sphere or a segment) against one obstacle, the
// nearest obstacle of a probe, and the self pairs: ODE's contacts of inflated
// copies, the axis searches where ODE's depths fall short, and the interior
// of solid meshes.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "ode_runtime.h"
#include "ode_world.h"

namespace narrowgap::collision_ode {

bool OdeWorld::roundGeom(const Vec3& a, const Vec3& b, double r, dGeomID target, bool mesh, double m,
                         ShapeDistance* out) {
  const double length = (b - a).norm();
  dGeomID probe = probe_sphere_;
  if (length > 0.0) {
    probe = probe_capsule_;
    dGeomCapsuleSetParams(probe, r + m, length);
    setPose(probe, segmentPose(a, b));
  } else {
    dGeomSphereSetRadius(probe, r + m);
    dGeomSetPosition(probe, a.x(), a.y(), a.z());
  }
  Contact c;
  const bool found = mesh && length == 0.0 ? nearestOnMesh(probe, a, target, &c) : deepest(probe, target, mesh, &c);
  if (!found) return false;
  const ShapeDistance d = fromContact(a, b, r, m, c);
  if (!(d.distance_mm < m)) return false;
  *out = d;
  return true;
}

double OdeWorld::sphereAt(const Vec3& p, double r, int obstacle, double m, ShapeDistance* out) {
  const bool mesh = model_->obstacles[obstacle].type == ShapeType::kMesh;
  out->distance_mm = std::numeric_limits<double>::infinity();
  ShapeDistance d;
  if (roundGeom(p, p, r, obstacleGeom(obstacle), mesh, m, &d)) *out = d;
  return out->distance_mm;
}

bool OdeWorld::axisSearch(const Vec3& a, const Vec3& b, double r, int obstacle, bool convex, double m,
                          ShapeDistance* out) {
  // The least distance of the spheres along the axis, p(t) = a + t (b - a):
  // exact sphere distances from ODE, minimised over t. Spheres inflated by
  // m + L reach the obstacle from every t when the capsule is within m.
  // The spheres' inflation bounds the triangles each one touches, so it is
  // kept as small as the bound |f(t) - f(s)| <= |t - s| L allows.
  const double length = (b - a).norm();
  double reach = m + length;
  auto at = [&](double t, ShapeDistance* d) { return sphereAt(a + t * (b - a), r, obstacle, reach, d); };
  double lo = 0.0;
  double hi = 1.0;
  ShapeDistance best;
  if (!convex) {
    // A mesh: the distance along the axis is a minimum of convex functions.
    // Sample it, then refine around the best sample.
    ShapeDistance mid;
    const double f_mid = sphereAt(0.5 * (a + b), r, obstacle, m + 0.5 * length, &mid);
    if (!std::isfinite(f_mid)) return false;
    reach = std::max(f_mid, 0.0) + 0.5 * length + kPad_mm;
    int best_k = 0;
    for (int k = 0; k < kSamples; ++k) {
      ShapeDistance d;
      if (at(double(k) / (kSamples - 1), &d) < best.distance_mm) {
        best = d;
        best_k = k;
      }
    }
    lo = std::max(0.0, double(best_k - 1) / (kSamples - 1));
    hi = std::min(1.0, double(best_k + 1) / (kSamples - 1));
    reach = std::max(best.distance_mm, 0.0) + length / (kSamples - 1) + kPad_mm;
  } else {
    for (double t : {0.0, 1.0}) {  // the minimum may sit at an end, where golden section only converges
      ShapeDistance e;
      if (at(t, &e) < best.distance_mm) best = e;
    }
  }
  // Every evaluation is a true sphere distance: keep the least seen.
  brentMinimise(lo, hi, 1e-9 / std::max(1.0, length), [&](double t) {
    ShapeDistance d;
    const double f = at(t, &d);
    if (f < best.distance_mm) best = d;
    return std::isfinite(f) ? f : 1e300;
  });
  if (!(best.distance_mm < m)) return false;
  *out = best;
  return true;
}

bool OdeWorld::meshDistance(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out) {
  // The plugin's tree finds the point of the axis nearest to the surface and
  // its distance; ODE measures at that point, with a sphere just past the
  // tree's distance (so it visits only the triangles there).
  const ObstacleModel& o = model_->obstacles[obstacle];
  SegmentNearest near;
  if (!o.mesh->tree().nearest(o.X_OW * a, o.X_OW * b, r + m + kConfirm_mm, &near)) return false;
  const Vec3 p = a + near.t * (b - a);
  ShapeDistance d;
  if (roundGeom(p, p, r, obstacleGeom(obstacle), true, near.distance_mm - r + kConfirm_mm, &d)) {
    if (!(d.distance_mm < m)) return false;
    *out = d;
    return true;
  }
  // ODE found no triangle where the tree did (seen when the axis crosses the
  // surface at the sphere's centre, once in 30,000 queries of the engine bay
  // study): ODE alone, the sphere inflated by the margin, or the axis sampled
  // and refined.
  if ((b - a).norm() > 0.0) return axisSearch(a, b, r, obstacle, false, m, out);
  return roundGeom(a, a, r, obstacleGeom(obstacle), true, m, out);
}

bool OdeWorld::insideMesh(const Vec3& p_W, int obstacle) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const Eigen::Isometry3d& X_WO = scene().obstacles[obstacle].X_WO;
  const Vec3 p_M = o.X_OW * p_W;
  if ((p_M.array() < o.mesh->boxMin().array()).any() || (p_M.array() > o.mesh->boxMax().array()).any()) return false;
  // Parity of the crossings of three oblique rays; the majority decides (a ray
  // through an edge or a vertex may count a crossing twice).
  static const Vec3 kDirs[3] = {Vec3(0.5773, 0.6234, 0.5274).normalized(), Vec3(-0.4142, 0.2718, -0.8689).normalized(),
                                Vec3(0.1234, -0.9123, 0.3910).normalized()};
  const double length = (p_M - 0.5 * (o.mesh->boxMin() + o.mesh->boxMax())).norm() + o.mesh->diagonal() + 1.0;
  int odd = 0;
  dContactGeom contacts[kMaxContacts];
  for (const Vec3& dir_M : kDirs) {
    const Vec3 dir = X_WO.linear() * dir_M;
    dGeomRaySetLength(ray_, length);
    dGeomRaySet(ray_, p_W.x(), p_W.y(), p_W.z(), dir.x(), dir.y(), dir.z());
    int count = 0;
    const dGeomID target = obstacleGeom(obstacle);  // before the lock: making it may take it
    {
      std::lock_guard<std::mutex> lock(meshLock());
      count = dCollide(ray_, target, kMaxContacts, contacts, sizeof(dContactGeom));
    }
    // The trimesh holds each triangle twice: the reversed copies (indices
    // from triangleCount() on) are not counted. Crossings at the same
    // distance along the ray are one crossing.
    std::vector<double> t;
    for (int i = 0; i < count; ++i) {
      const int triangle = contacts[i].g1 == ray_ ? contacts[i].side2 : contacts[i].side1;
      if (triangle < o.mesh->triangleCount()) t.push_back(contacts[i].depth);
    }
    std::sort(t.begin(), t.end());
    int crossings = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i == 0 || t[i] - t[i - 1] > 1e-9) ++crossings;
    }
    odd += crossings % 2;
  }
  return odd >= 2;
}

void OdeWorld::interiorEnds(std::initializer_list<Vec3> ends, double r, int obstacle, ShapeDistance* best,
                            bool* found) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  for (const Vec3& p : ends) {
    if (!insideMesh(p, obstacle)) continue;
    // The distance from p to the surface: a sphere grown until it touches.
    // The tree's distance first, so that ODE's sphere reaches only the nearest triangles.
    SegmentNearest near;
    const Vec3 p_M = o.X_OW * p;
    const double start = o.mesh->tree().nearest(p_M, p_M, std::numeric_limits<double>::infinity(), &near)
                             ? near.distance_mm + kConfirm_mm
                             : kPad_mm;
    ShapeDistance s;
    bool hit = false;
    for (double rho = start; !hit && rho < 4.0 * o.mesh->diagonal() + 4.0 * kPad_mm; rho *= kGrowth) {
      hit = roundGeom(p, p, 0.0, obstacleGeom(obstacle), true, rho, &s);
    }
    if (!hit) continue;
    const double dist = std::max(s.distance_mm, 0.0);
    // s.normal_W points away from the surface, into the solid.
    ShapeDistance d;
    d.distance_mm = -(dist + r);
    d.normal_W = -s.normal_W;
    d.p_W_obstacle = p + dist * d.normal_W;
    d.p_W_shape = p - r * d.normal_W;
    if (!*found || d.distance_mm < best->distance_mm) {
      *best = d;
      *found = true;
    }
  }
}

bool OdeWorld::roundObstacle(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const bool segment = (b - a).norm() > 0.0;
  const bool mesh = o.type == ShapeType::kMesh;
  bool found = false;
  ShapeDistance best;
  if (mesh) {
    found = meshDistance(a, b, r, obstacle, m, &best);
  } else if (!segment || o.type == ShapeType::kSphere || o.type == ShapeType::kCapsule) {
    // ODE's closed forms (sphere against anything, capsule against sphere and capsule).
    found = std::isfinite(sphereOrCapsule(a, b, r, obstacle, m, &best));
  } else if (o.type == ShapeType::kBox) {
    // ODE's capsule-box is exact when separated; overlapping, its depth is
    // that of one axis point, not the deepest.
    found = roundGeom(a, b, r, obstacleGeom(obstacle), false, m, &best);
    if (found && best.distance_mm <= 0.0) found = axisSearch(a, b, r, obstacle, true, m, &best);
  } else {
    // Cylinders: no capsule-cylinder collider in ODE without libccd.
    found = axisSearch(a, b, r, obstacle, true, m, &best);
  }
  if (mesh && model_->options.solid_meshes && o.mesh->closed()) interiorEnds({a, b}, r, obstacle, &best, &found);
  if (found) *out = best;
  return found;
}

double OdeWorld::sphereOrCapsule(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out) {
  const bool mesh = model_->obstacles[obstacle].type == ShapeType::kMesh;
  out->distance_mm = std::numeric_limits<double>::infinity();
  ShapeDistance d;
  if (roundGeom(a, b, r, obstacleGeom(obstacle), mesh, m, &d)) *out = d;
  return out->distance_mm;
}

bool OdeWorld::boxTarget(const Probe& probe, dGeomID target, bool mesh, double m, ShapeDistance* out) {
  // The box grown by a ball of radius m: the union of the box grown by m
  // along each axis and the twelve edges inflated by m.
  bool found = false;
  for (int k = 0; k < 3; ++k) {
    Vec3 size = 2.0 * probe.half_mm;
    size[k] += 2.0 * m;
    dGeomBoxSetLengths(grown_boxes_[k], size.x(), size.y(), size.z());
    setPose(grown_boxes_[k], probe.X_WS);
    Contact c;
    if (!deepest(grown_boxes_[k], target, mesh, &c)) continue;
    const double d = m - c.depth;
    if (!(d < m) || (found && d >= out->distance_mm)) continue;
    out->distance_mm = d;
    out->normal_W = c.n;
    out->p_W_obstacle = c.pos;
    out->p_W_shape = c.pos + d * c.n;
    found = true;
  }
  return found;
}

bool OdeWorld::probeObstacle(const Probe& probe, int obstacle, double m, ShapeDistance* out) {
  if (!probe.box) return roundObstacle(probe.a, probe.b, probe.radius_mm, obstacle, m, out);
  const ObstacleModel& o = model_->obstacles[obstacle];
  bool found = false;
  ShapeDistance best;
  found = boxTarget(probe, obstacleGeom(obstacle), o.type == ShapeType::kMesh, m, &best);
  for (const auto& [e0, e1] : boxEdges(probe.half_mm)) {
    ShapeDistance d;
    if (roundObstacle(probe.X_WS * e0, probe.X_WS * e1, 0.0, obstacle, m, &d) &&
        (!found || d.distance_mm < best.distance_mm)) {
      best = d;
      found = true;
    }
  }
  if (found) *out = best;
  return found;
}

bool OdeWorld::nearestToProbe(const Probe& probe, double limit, ShapeDistance* out) {
  if (model_->obstacles.empty()) return false;
  const bool bounded = std::isfinite(limit);
  double m = bounded ? std::max(limit, 0.0) + kPad_mm : model_->options.margin_mm;
  const double cap = bounded ? m : upperBound(probe) + kPad_mm;
  m = std::min(m, cap);
  // The probe's bounding sphere, to order the candidates by the distance to
  // their boxes: the nearest are measured first, and the best so far cuts
  // the rest short (a mesh farther than it is never handed to ODE, nor its
  // trimesh built). The least distance wins, the lowest index among equals,
  // as in index order.
  const Vec3 centre = probe.box ? Vec3(probe.X_WS.translation()) : Vec3(0.5 * (probe.a + probe.b));
  const double reach = probe.box ? probe.half_mm.norm() : 0.5 * (probe.b - probe.a).norm() + probe.radius_mm;
  for (;;) {
    bool found = false;
    ShapeDistance best;
    near_.clear();
    for (int o : candidates(probe, m)) {
      dReal aabb[6];  // min x, max x, min y, ...
      dGeomGetAABB(space_geoms_[o], aabb);
      const Vec3 lo(aabb[0], aabb[2], aabb[4]);
      const Vec3 hi(aabb[1], aabb[3], aabb[5]);
      const Vec3 gap = (lo - centre).cwiseMax(centre - hi).cwiseMax(0.0);
      near_.emplace_back(gap.norm() - reach, o);
    }
    std::sort(near_.begin(), near_.end());
    for (const auto& [lower, o] : near_) {
      const double cut = found ? std::min(m, std::max(best.distance_mm, 0.0) + kPad_mm) : m;
      if (found && lower > cut) break;
      // A primitive is measured with the margin as before (ODE's inflated
      // closed forms round differently with another), a mesh with the cut.
      const bool mesh = model_->obstacles[o].type == ShapeType::kMesh;
      ShapeDistance d;
      if (probeObstacle(probe, o, mesh ? cut : m, &d) &&
          (!found || d.distance_mm < best.distance_mm || (d.distance_mm == best.distance_mm && o < best.obstacle))) {
        best = d;
        best.obstacle = o;
        found = true;
      }
    }
    if (found) {
      if (best.distance_mm > limit) return false;
      *out = best;
      return true;
    }
    if (m >= cap) return false;
    m = std::min(m * kGrowth, cap);
  }
}

bool OdeWorld::nearestObstacle(int shape, double limit, ShapeDistance* out) {
  OdeThread::ensure();
  return nearestToProbe(body_[shape], limit, out);
}

bool OdeWorld::selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) {
  OdeThread::ensure();
  const auto [i, j] = body().self_pairs[pair];
  const Probe& pi = body_[i];
  const Probe& pj = body_[j];
  auto reach = [](const Probe& p) { return p.box ? p.half_mm.norm() : 0.5 * (p.b - p.a).norm() + p.radius_mm; };
  auto centre = [](const Probe& p) { return Vec3(0.5 * (p.a + p.b)); };
  const double centres = (centre(pi) - centre(pj)).norm();
  if (centres - reach(pi) - reach(pj) > max_distance_mm) return false;
  // The centres lie in both shapes, so their distance bounds the answer.
  const double m =
      std::min(std::isfinite(max_distance_mm) ? std::max(max_distance_mm, 0.0) : centres, centres) + kPad_mm;
  ShapeDistance d;
  bool found = false;
  if (!pi.box) {
    found = roundGeom(pi.a, pi.b, pi.radius_mm, body_geoms_[j], false, m, &d);
  } else if (!pj.box) {
    found = roundGeom(pj.a, pj.b, pj.radius_mm, body_geoms_[i], false, m, &d);
    if (found) {
      std::swap(d.p_W_shape, d.p_W_obstacle);
      d.normal_W = -d.normal_W;
    }
  } else {
    found = boxTarget(pi, body_geoms_[j], false, m, &d);
    for (const auto& [e0, e1] : boxEdges(pi.half_mm)) {
      ShapeDistance e;
      if (roundGeom(pi.X_WS * e0, pi.X_WS * e1, 0.0, body_geoms_[j], false, m, &e) &&
          (!found || e.distance_mm < d.distance_mm)) {
        d = e;
        found = true;
      }
    }
  }
  if (!found || d.distance_mm > max_distance_mm) return false;
  *out = d;
  return true;
}

}  // namespace narrowgap::collision_ode
