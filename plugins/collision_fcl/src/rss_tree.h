// A mesh's tree of rectangle swept spheres (FCL's RSS volume and its
// distance between volumes; our own layout and traversals, mesh_obstacle.h).
//
// Layout: nodes in depth-first pre-order, so a node's left child is the
// next node and its right child is `first_child`; a leaf (first_child = -1)
// holds up to kLeafTriangles triangles, order[first_primitive, first_primitive
// + num_primitives), and every node holds the range of its children. Leaves
// of a few triangles, not FCL's one, make about 0.7 nodes a triangle instead
// of 2: a node is 136 bytes, so at a million triangles the tree is some
// 90 MB instead of 270, which the build, the cache file and the first touch
// of the pages all pay for, while a query tests at most a few more triangles
// at the bottom. A node's triangles split at the mean of their centroids
// along its first axis (a centroid above it goes right; all on one side:
// halved), partitioned in place. The fit's single pass over a node's
// vertices also leaves each triangle's centroid along the first axis, which
// the partition reads. The recursion is a stack of its own: a lopsided mesh
// (means that split off one triangle at a time) cannot exhaust the thread's
// stack.
//
// A node's volume: the axes are the principal axes of its vertices (of 64
// triangles evenly spread over a bigger node; Eigen's closed-form 3x3 eigen
// solver), largest spread first; a single triangle's are its longest edge
// and its normal. The radius is half the vertices' extent along the third
// axis, the rectangle lies at its middle, and spans their extent along the
// first two axes drawn in by what the radius allows: a vertex at height dz
// may lie outside by sqrt(r^2 - dz^2), taken as 1/sqrt(2) of it along each
// axis. Every vertex is then within the radius of the rectangle, so the
// volume holds the triangles. (FCL's own fit, a Jacobi solver per node and a
// rectangle shrunk corner by corner, took 1.7 s of the 2.2 s a
// 1,000,000-triangle scene spent setting up; docs/collision_fcl.md.)
#pragma once

#include <fcl/geometry/bvh/BV_node.h>
#include <fcl/math/bv/RSS.h>

#include <Eigen/Core>
#include <type_traits>
#include <vector>

namespace narrowgap::collision_fcl {

using RssNode = fcl::BVNode<fcl::RSSd>;
static_assert(std::is_trivially_destructible_v<RssNode>);

inline constexpr int kLeafTriangles = 4;

struct RssTree {
  std::vector<RssNode> nodes;   // pre-order; nodes[0] the root
  std::vector<unsigned> order;  // the triangles, leaf by leaf
};

// The tree of the mesh (vertices, triangles). The triangles' indices must be
// in range and there must be at least one.
RssTree buildRssTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles);

}  // namespace narrowgap::collision_fcl
