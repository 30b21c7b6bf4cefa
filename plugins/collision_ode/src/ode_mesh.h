// A triangle mesh obstacle as ODE sees it, built once and shared by every
// clone (read-only after construction; collisions on it hold meshLock()).
//
// ODE's sphere and capsule trimesh colliders skip a triangle when the probe's
// centre lies behind its plane, so a single trimesh is a one-sided surface.
// The mesh is therefore built twice: as given (`front`, for rays), and with
// every triangle also present with its winding reversed (`two_sided`, one BVH
// traversal for both sides): distances to it are unsigned surface distances. A mesh whose
// every edge is shared by exactly two triangles is `closed` and bounds a
// solid (inside tests by ray parity, in OdeWorld).
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap::collision_ode {

class OdeMesh {
 public:
  explicit OdeMesh(const TriangleMesh& mesh);
  ~OdeMesh();
  OdeMesh(const OdeMesh&) = delete;
  OdeMesh& operator=(const OdeMesh&) = delete;

  dTriMeshDataID front() const { return front_; }
  dTriMeshDataID twoSided() const { return two_sided_; }
  bool closed() const { return closed_; }
  // A vertex, in the mesh frame: a point on the surface, for upper bounds.
  const Eigen::Vector3d& anyVertex() const { return any_vertex_; }
  // The length of the diagonal of the mesh's bounding box, mm.
  double diagonal() const { return diagonal_; }
  const Eigen::Vector3d& boxMin() const { return box_min_; }
  const Eigen::Vector3d& boxMax() const { return box_max_; }

 private:
  std::vector<dReal> vertices_;
  std::vector<dTriIndex> front_indices_;
  std::vector<dTriIndex> two_sided_indices_;
  dTriMeshDataID front_ = nullptr;
  dTriMeshDataID two_sided_ = nullptr;
  bool closed_ = false;
  Eigen::Vector3d any_vertex_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max_ = Eigen::Vector3d::Zero();
  double diagonal_ = 0.0;
};

}  // namespace narrowgap::collision_ode
