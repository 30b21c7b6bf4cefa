// FCL keeps a tree's arrays private; its one friend is the template
// MakeParentRelativeRecurseImpl, whose specialisation for our tag type reads
// and fills them: the on-disk cache (bvh_cache.cpp) and our own tree builder
// (rss_tree.cpp) write a processed BVHModel<RSS> directly, as endModel()
// would leave it. FCL 0.7's layout; the cache's key holds FCL's version, so
// another FCL never reads our files.
#pragma once

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/RSS.h>

namespace narrowgap::collision_fcl {
struct BvhAccess {};
}  // namespace narrowgap::collision_fcl

template <>
struct fcl::MakeParentRelativeRecurseImpl<double, narrowgap::collision_fcl::BvhAccess> {
  using Model = fcl::BVHModel<fcl::RSSd>;
  static int nodeCount(const Model& m) { return m.num_bvs; }
  static const fcl::BVNode<fcl::RSSd>* nodes(const Model& m) { return m.bvs; }
  static const unsigned* primitives(const Model& m) { return m.primitive_indices; }
  // A processed model of nv vertices, nt triangles and nb nodes, its arrays
  // allocated as endModel() allocates them, for the caller to fill.
  static void allocate(Model& m, int nv, int nt, int nb) {
    m.vertices = new fcl::Vector3d[nv];
    m.tri_indices = new fcl::Triangle[nt];
    m.bvs = new fcl::BVNode<fcl::RSSd>[2 * nt - 1];
    m.primitive_indices = new unsigned[2 * nt - 1];
    m.num_vertices = m.num_vertices_allocated = nv;
    m.num_tris = m.num_tris_allocated = nt;
    m.num_bvs_allocated = 2 * nt - 1;
    m.num_bvs = nb;
    m.num_vertex_updated = 0;
    m.build_state = fcl::BVH_BUILD_STATE_PROCESSED;
  }
  static fcl::BVNode<fcl::RSSd>* nodes(Model& m) { return m.bvs; }
  static unsigned* primitives(Model& m) { return m.primitive_indices; }
};

namespace narrowgap::collision_fcl {
using BvhArrays = fcl::MakeParentRelativeRecurseImpl<double, BvhAccess>;
}  // namespace narrowgap::collision_fcl
