// The ode backend's own bounding-box tree over a mesh's triangles (mesh
// frame, double precision), built once per mesh and shared read-only by every
// clone. It answers one question: which point of a segment (a capsule's axis,
// or a point) is nearest to the mesh surface, and how near. OdeWorld then asks
// ODE's sphere-trimesh collider for the distance at that point only, with a
// sphere just past the tree's distance, so that ODE visits the few triangles
// around the nearest one instead of every triangle within the query's margin
// (docs/collision_ode.md, "Meshes at scale").
//
// Exactness: a node is pruned only by a true lower bound of the distance from
// the segment to its box (the per-axis gaps and the gaps along the three axes
// across the segment, both separating axes), leaves use exact
// segment-triangle distances, so the nearest triangle is the nearest one.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap::collision_ode {

struct SegmentNearest {
  double distance_mm = std::numeric_limits<double>::infinity();  // unsigned, >= 0
  double t = 0.0;                                                // the segment's point a + t (b - a)
  int triangle = -1;
};

class MeshTree {
 public:
  MeshTree() = default;  // no triangles
  // The mesh's indices must be in range.
  explicit MeshTree(const TriangleMesh& mesh);

  // The mesh's nearest point to segment [a, b] (mesh frame; a == b: a point)
  // if it is nearer than `bound`; false otherwise.
  bool nearest(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double bound, SegmentNearest* out) const;

  std::size_t nodeCount() const { return nodes_.size(); }

 private:
  struct Node {
    Eigen::Vector3d center;
    Eigen::Vector3d half;
    int begin = 0;  // leaves: triangles [begin, end) of corners_
    int end = 0;
    int right = -1;  // inner nodes: the right child (the left one follows the node); leaves: -1
  };
  int build(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& centroids, std::vector<int>& order, int begin,
            int end);

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3d> corners_;  // three per triangle, in leaf order
  std::vector<int> triangle_ids_;         // the mesh's index of each triangle, in leaf order
};

// The exact distance between segment [p, q] and triangle (a, b, c), and the
// segment parameter of a nearest point. Degenerate triangles count as their
// edges.
SegmentNearest segmentTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// A lower bound of the distance between segment [p, q] and the box with the
// given centre and half extents (exact when they are separated along a box
// axis or across the segment; never above the distance).
double segmentBoxLowerBound(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& center,
                            const Eigen::Vector3d& half);

}  // namespace narrowgap::collision_ode
