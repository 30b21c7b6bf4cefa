// A mesh's tree of rectangle swept spheres, built straight into FCL's
// arrays (BVHModel<RSS>, as endModel() leaves them), so that FCL's own
// box-versus-mesh queries and our traversals read the same tree.
//
// The layout and the split are FCL's: nodes in depth-first order, a node's
// children side by side (first_child, first_child + 1), a leaf per triangle
// (first_child = -(triangle + 1)); a node's triangles split at the mean of
// their centroids along its first axis (a centroid above it goes right; all
// on one side: halved), with FCL's in-place partition, so the tree is the one
// FCL's builder would make with this fit. What FCL's builder did in two passes
// over a node's vertices, each reading the corners through the triangles (the
// fit; then the centroids, through an out-of-line call and a virtual split
// test per triangle) is one pass here: the fit's pass also leaves each
// triangle's centroid along the first axis, and the partition reads those.
// The recursion is a stack of its own: a lopsided mesh (means that split
// off one triangle at a time) cannot exhaust the thread's stack.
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

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/RSS.h>

#include <Eigen/Core>
#include <vector>

namespace narrowgap::collision_fcl {

// Builds the tree of the mesh (vertices, triangles) into a new model: its
// vertices, triangles, nodes and primitive order filled, processed (FCL's
// BVH_BUILD_STATE_PROCESSED), its local AABB computed. The triangles'
// indices must be in range and there must be at least one.
void buildRssTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles,
                  fcl::BVHModel<fcl::RSSd>* model);

}  // namespace narrowgap::collision_fcl
