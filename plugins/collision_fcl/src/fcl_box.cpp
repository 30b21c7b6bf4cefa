// Box body shapes against boxes, cylinders and meshes: through FCL's GJK
// (libccd) when separated, FCL's contacts or the deepest corner or vertex
// when overlapping.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

#include "axis_distances.h"
#include "fcl_world.h"

namespace narrowgap::collision_fcl {

bool FclWorld::fclConvexPair(const fcl::CollisionObjectd& body, const fcl::CollisionObjectd& other,
                             ShapeDistance* out) const {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;  // the signed path can abort (NOTES.md)
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&body, &other, request, result);
  const Vec3 centres = body.getTranslation() - other.getTranslation();
  const Vec3 fallback = centres.norm() > 0.0 ? Vec3(centres.normalized()) : Vec3(Vec3::UnitZ());
  if (result.min_distance > 0.0) {
    out->distance_mm = result.min_distance;
    out->p_W_shape = result.nearest_points[0];
    out->p_W_obstacle = result.nearest_points[1];
    const Vec3 diff = out->p_W_shape - out->p_W_obstacle;
    out->normal_W = diff.norm() > 0.0 ? Vec3(diff.normalized()) : fallback;
    return true;
  }
  fcl::CollisionRequestd request_c(1, true);
  request_c.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result_c;
  fcl::collide(&body, &other, request_c, result_c);
  if (result_c.numContacts() > 0) {
    const auto& contact = result_c.getContact(0);
    const double depth = std::max(0.0, contact.penetration_depth);
    // FCL's contact normal points from the first object to the second; the
    // body separates by moving against it.
    Vec3 n = contact.normal;
    if (!(n.norm() > 0.0)) n = -fallback;
    n.normalize();
    if (contact.o1 != body.collisionGeometry().get()) n = -n;
    out->distance_mm = -depth;
    out->p_W_shape = contact.pos + 0.5 * depth * n;
    out->p_W_obstacle = contact.pos - 0.5 * depth * n;
    out->normal_W = -n;
    return true;
  }
  // Touching: no contact with depth was reported.
  out->distance_mm = 0.0;
  out->p_W_shape = out->p_W_obstacle = result.nearest_points[0];
  out->normal_W = fallback;
  return true;
}

bool FclWorld::boxMesh(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  const BodyState& s = body_[shape];
  const ObstacleModel& ob = model_->obstacles[obstacle];
  // The box's bounding sphere first: FCL's mesh distance has no cut-off.
  const Vec3 c_M = ob.X_OW * s.X_WS.translation();
  const double bound = m.half_mm.norm();
  MeshNearest near;
  const bool near_surface = ob.mesh->nearest(c_M, c_M, limit + bound, &near);
  const bool centre_inside = model_->solid_meshes && ob.mesh->contains(c_M);
  if (!near_surface && !centre_inside) return false;

  if (!centre_inside) {
    MeshNearest apart;
    bool overlap = false;
    if (ob.mesh->boxNearest(m.half_mm, ob.X_OW * s.X_WS, limit, &apart, &overlap)) {
      out->distance_mm = apart.distance;
      out->p_W_obstacle = ob.X_WO * apart.p_surface;
      out->p_W_shape = ob.X_WO * apart.p_query;
      const Vec3 diff = out->p_W_shape - out->p_W_obstacle;
      out->normal_W =
          diff.norm() > 0.0 ? Vec3(diff.normalized()) : ob.X_WO.linear() * ob.mesh->faceNormal(apart.triangle);
      out->obstacle = obstacle;
      return true;
    }
    if (!overlap) return false;  // farther than the limit
  }
  boxMeshOverlap(shape, obstacle, near_surface ? &near : nullptr, out);
  return true;
}

void FclWorld::boxMeshOverlap(int shape, int obstacle, const MeshNearest* near, ShapeDistance* out) const {
  const BodyShapeModel& m = model_->shapes[shape];
  const BodyState& s = body_[shape];
  const ObstacleModel& ob = model_->obstacles[obstacle];
  // Overlapping: the deepest box corner inside a solid mesh, or mesh vertex inside the box.
  double best = 0.0;
  const Eigen::Isometry3d X_SW = s.X_WS.inverse();
  out->p_W_shape = out->p_W_obstacle = s.X_WS.translation();
  out->normal_W = Vec3::UnitZ();
  if (near) {
    out->p_W_obstacle = out->p_W_shape = ob.X_WO * near->p_surface;
    out->normal_W = ob.X_WO.linear() * ob.mesh->pseudoNormal(near->triangle, near->p_query);
  }
  if (model_->solid_meshes && ob.mesh->closed()) {
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner_S((k & 1 ? 1 : -1) * m.half_mm.x(), (k & 2 ? 1 : -1) * m.half_mm.y(),
                          (k & 4 ? 1 : -1) * m.half_mm.z());
      const Vec3 corner_W = s.X_WS * corner_S;
      const Vec3 corner_M = ob.X_OW * corner_W;
      if (!ob.mesh->contains(corner_M)) continue;
      MeshNearest n;
      ob.mesh->nearest(corner_M, corner_M, std::numeric_limits<double>::infinity(), &n);
      if (n.distance > best && n.distance > kTouch_mm) {  // corners on the surface are touching, not inside
        best = n.distance;
        out->p_W_shape = corner_W;
        out->p_W_obstacle = ob.X_WO * n.p_surface;
        out->normal_W = ob.X_WO.linear() * (n.p_surface - corner_M).normalized();
      }
    }
  }
  const Eigen::Isometry3d X_SM = X_SW * ob.X_WO;
  for (const auto& v : ob.mesh->vertices()) {
    const SurfacePoint sp = boxSdf(X_SM * v, m.half_mm);
    if (-sp.phi > best && -sp.phi > kTouch_mm) {
      best = -sp.phi;
      out->p_W_obstacle = ob.X_WO * v;
      out->p_W_shape = s.X_WS * sp.q;
      out->normal_W = -(s.X_WS.linear() * sp.n);
    }
  }
  out->distance_mm = -best;
  out->obstacle = obstacle;
}

}  // namespace narrowgap::collision_fcl
