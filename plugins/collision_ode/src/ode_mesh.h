// A triangle mesh obstacle as ODE sees it, built once and shared by every
// clone (read-only after construction but for ODE's trimesh data, built on
// first use; collisions on it hold meshLock()).
//
// ODE's sphere and capsule trimesh colliders skip a triangle when the probe's
// centre lies behind its plane, so a single trimesh is a one-sided surface.
// The trimesh therefore holds every triangle twice, as given and with its
// winding reversed (`two_sided`, one BVH traversal for both sides): distances
// to it are unsigned surface distances, and a ray (culling no back faces)
// meets each crossing twice at the same distance. A mesh whose
// every edge is shared by exactly two triangles is `closed` and bounds a
// solid (inside tests by ray parity, in OdeWorld). The plugin's own tree over
// the triangles (mesh_tree.h) finds where a probe is nearest to the mesh, so
// that ODE is asked there only.
//
// ODE's trimesh data (OPCODE's tree over the two-sided triangles, about
// 1.5 us a mesh triangle) is built when a query first needs it, once for every
// clone: a mesh no probe comes near (in a product scene, most of them) costs
// only our tree. The broad phase stands in a box for the mesh until then
// (OdeWorld).
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <mutex>
#include <vector>

#include "mesh_tree.h"
#include "narrowgap/geometry.h"

namespace narrowgap::collision_ode {

class OdeMesh {
 public:
  explicit OdeMesh(const TriangleMesh& mesh);
  ~OdeMesh();
  OdeMesh(const OdeMesh&) = delete;
  OdeMesh& operator=(const OdeMesh&) = delete;

  // ODE's trimesh data, built on the first call (thread-safe; the caller must
  // not hold meshLock(), which the build takes).
  dTriMeshDataID twoSided() const;
  bool closed() const { return closed_; }
  // The mesh's triangles; the trimesh's triangle i + triangleCount() is triangle i reversed.
  int triangleCount() const { return static_cast<int>(two_sided_indices_.size() / 6); }
  const MeshTree& tree() const { return tree_; }
  // A vertex, in the mesh frame: a point on the surface, for upper bounds.
  const Eigen::Vector3d& anyVertex() const { return any_vertex_; }
  // The length of the diagonal of the mesh's bounding box, mm.
  double diagonal() const { return diagonal_; }
  const Eigen::Vector3d& boxMin() const { return box_min_; }
  const Eigen::Vector3d& boxMax() const { return box_max_; }

 private:
  std::vector<dReal> vertices_;
  std::vector<dTriIndex> two_sided_indices_;
  mutable std::once_flag built_;
  mutable dTriMeshDataID two_sided_ = nullptr;
  bool closed_ = false;
  MeshTree tree_;
  Eigen::Vector3d any_vertex_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max_ = Eigen::Vector3d::Zero();
  double diagonal_ = 0.0;
};

}  // namespace narrowgap::collision_ode
