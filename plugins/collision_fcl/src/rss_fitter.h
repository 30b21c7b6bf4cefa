// The bounding rectangle swept spheres of a mesh's tree, fitted in linear
// time: FCL's own RSS fitter (a Jacobi eigen solver per node and a rectangle
// shrunk corner by corner) built a 1,000,000-triangle tree in about 1.7 s of
// the 2.2 s a cold run spent setting up; this one is a drop-in
// BVFitterBase<RSS> (BVHModel::bv_fitter) that FCL's own builder calls for
// every node, so the tree's layout, split rule and every query stay FCL's.
//
// A node's RSS: the axes are the principal axes of its vertices (of 64
// triangles evenly spread over a bigger node; Eigen's closed-form 3x3 eigen
// solver), largest spread first; a single triangle's
// are its longest edge and its normal. The rectangle spans the vertices'
// extent along the first two axes, at the middle of their extent along the
// third, and the radius is half that extent: every vertex lies within the
// radius of the rectangle (straight above or below it), so the volume holds
// the triangles. It is looser than FCL's by up to the radius along the
// rectangle's edges (FCL rounds the corners in); that costs a few more node
// visits, not exactness (docs/collision_fcl.md).
#pragma once

#include <fcl/geometry/bvh/detail/BV_fitter_base.h>
#include <fcl/math/bv/RSS.h>

namespace narrowgap::collision_fcl {

class RssFitter final : public fcl::detail::BVFitterBase<fcl::RSSd> {
 public:
  void set(fcl::Vector3d* vertices, fcl::Triangle* triangles, fcl::BVHModelType type) override;
  void set(fcl::Vector3d* vertices, fcl::Vector3d* previous, fcl::Triangle* triangles, fcl::BVHModelType type) override;
  fcl::RSSd fit(unsigned int* primitives, int count) override;
  void clear() override;

 private:
  const fcl::Vector3d* vertices_ = nullptr;
  const fcl::Triangle* triangles_ = nullptr;
};

}  // namespace narrowgap::collision_fcl
