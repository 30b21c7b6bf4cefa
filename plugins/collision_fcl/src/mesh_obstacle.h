// A triangle mesh obstacle: a tree of rectangle swept spheres over its
// triangles (rss_tree.h), traversed here with exact point and segment to
// triangle closed forms (FCL's own shape-versus-mesh distance runs GJK per
// triangle, 5-15x slower, and has no true penetration depth), and for a box
// with FCL's GJK (libccd) per triangle, as FCL's mesh-versus-box distance
// does, with the box's own swept rectangle as its bound.
//
// Solidity. A mesh whose every edge is shared by exactly two triangles is
// `closed`; it then bounds a solid, and a point is inside when a ray from it
// crosses the surface an odd number of times (parity; ambiguous rays through
// edges or vertices are cast again in another direction). When the closed
// mesh is also consistently oriented, the side of a point whose nearest
// surface point is known comes from the angle-weighted pseudo-normal of the
// nearest feature (Baerentzen & Aanaes 2005), with no ray. A mesh that is not
// closed is a surface only.
//
// All queries are in the mesh's own frame M, mm. The object is immutable
// after construction and may be shared between threads.
#pragma once

#include <fcl/math/bv/RSS.h>

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "closest_points.h"
#include "narrowgap/geometry.h"
#include "rss_tree.h"

namespace narrowgap::collision_fcl {

// The nearest surface point of a query point or segment.
struct MeshNearest {
  double distance = std::numeric_limits<double>::infinity();
  Vec3 p_query = Vec3::Zero();    // on the query segment
  Vec3 p_surface = Vec3::Zero();  // on the mesh
  int triangle = -1;
};

// The signed distance from the solid (or the surface) to a segment's points:
// phi = min over the segment's points p of sd(p). `p_axis` is where it is
// reached, `q` the surface point paired with it, `n` the outward direction
// (moving p_axis along n increases phi).
struct AxisDistance {
  double phi = std::numeric_limits<double>::infinity();
  Vec3 p_axis = Vec3::Zero();
  Vec3 q = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
};

class MeshObstacle {
 public:
  explicit MeshObstacle(const TriangleMesh& mesh);

  bool closed() const { return closed_; }
  bool oriented() const { return oriented_; }
  const Vec3& boxMin() const { return box_min_; }
  const Vec3& boxMax() const { return box_max_; }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }

  // Nearest surface point of the segment [a, b] (a point when a == b) if
  // nearer than `limit`; distance 0 when the segment touches or crosses.
  bool nearest(const Vec3& a, const Vec3& b, double limit, MeshNearest* out) const;

  // The box of half extents `half` at X_MB (box frame to mesh frame) and the
  // surface apart and nearer than `limit`: the distance, p_query on the box,
  // p_surface and the triangle. False when farther, and when they touch or
  // overlap (*overlap then set, when given), which GJK cannot measure.
  bool boxNearest(const Vec3& half, const Eigen::Isometry3d& X_MB, double limit, MeshNearest* out,
                  bool* overlap = nullptr) const;

  // True when [a, b] touches or crosses the surface.
  bool touches(const Vec3& a, const Vec3& b) const;

  // Parity test; false for a mesh that is not closed.
  bool contains(const Vec3& p) const;

  // Sorted parameters in [0, 1] where [a, b] crosses the surface.
  std::vector<double> crossings(const Vec3& a, const Vec3& b) const;

  // The signed distance of the axis [a, b] (a point when a == b) when below
  // `limit`. With `solid` and a closed mesh, points inside are negative:
  // -(depth of the deepest of the axis ends and of the midpoints of the
  // inside stretches between crossings), which is exact when the deepest axis
  // point is one of these (an end poking in: the usual case) and otherwise a
  // lower bound of the depth. For a surface, an axis crossing it reads
  // -(the length from the crossing to the nearer axis end), the most
  // crossing if several.
  bool axisDistance(const Vec3& a, const Vec3& b, double limit, bool solid, AxisDistance* out) const;

  // Unit outward normal of a triangle (zero for a degenerate one).
  const Vec3& faceNormal(int triangle) const { return face_normals_[triangle]; }
  // Unit outward pseudo-normal at the point of `triangle` nearest to p.
  Vec3 pseudoNormal(int triangle, const Vec3& p) const;

  // Mesh vertices, for tests of vertices against a box.
  const std::vector<Vec3>& vertices() const { return vertices_; }

 private:
  friend class MeshObstacleFile;  // the on-disk cache (bvh_cache.h) reads and fills every member
  MeshObstacle() = default;

  // The axis distance from the deepest of points known to be inside.
  void deepestInside(std::span<const Vec3> candidates, AxisDistance* out) const;
  // The axis distance of a point on the surface.
  void touchingAt(const MeshNearest& near, AxisDistance* out) const;
  // The axis distance of a segment that touches or crosses the surface.
  void crossingDistance(const Vec3& a, const Vec3& b, const MeshNearest& near, bool solid, AxisDistance* out) const;
  // Visits every triangle whose leaf lies within `limit` of the query,
  // nearer leaves first; bound(node) is a lower bound of the query's distance
  // to the node's volume, visit(triangle, limit) may lower limit and returns
  // true to stop.
  template <typename Bound, typename Visit>
  void traverse(const Bound& bound, double& limit, const Visit& visit) const;
  // The same for the segment [a, b] (a point when a == b).
  template <typename Visit>
  void traverse(const Vec3& a, const Vec3& b, double& limit, const Visit& visit) const;
  bool insideNear(const MeshNearest& nearest) const;
  bool parityInside(const Vec3& p) const;
  double depth(const Vec3& p, MeshNearest* nearest) const;

  RssTree tree_;
  std::vector<Vec3> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<Vec3> face_normals_;
  std::vector<Vec3> vertex_normals_;
  // Per triangle, the triangle across each of its edges ab, bc, ca (when
  // oriented): an edge's pseudo-normal is the sum of its two faces' normals.
  std::vector<Eigen::Vector3i> neighbours_;
  Vec3 box_min_ = Vec3::Zero();
  Vec3 box_max_ = Vec3::Zero();
  bool closed_ = false;
  bool oriented_ = false;
};

}  // namespace narrowgap::collision_fcl
