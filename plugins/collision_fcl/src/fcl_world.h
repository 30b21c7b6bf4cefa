// The `fcl` collision backend: FCL 0.7 geometry and GJK (libccd) where no
// closed form exists, exact closed forms everywhere else.
//
// What is computed how (body shape versus obstacle):
//   sphere, capsule  vs sphere, capsule      closed form (point/segment pairs)
//   sphere, capsule  vs box, cylinder        the least signed distance of the
//                                            axis points, a convex function
//                                            minimised along the axis (exact)
//   sphere, capsule  vs mesh                 the axis queried as a point or a
//                                            segment against the mesh BVH with
//                                            closed-form triangle distances,
//                                            the radius subtracted (exact when
//                                            separated; see MeshObstacle for
//                                            penetration and closed meshes)
//   box              vs sphere, capsule      closed form / convex minimisation
//   box              vs box, cylinder        FCL GJK (libccd) when separated,
//                                            FCL contact depth when overlapping
//   box              vs mesh                 FCL GJK (mesh first) when separated;
//                                            overlapping: the deepest box corner
//                                            inside a closed mesh or mesh vertex
//                                            inside the box (a lower bound)
// FCL's signed-distance requests are never made: on meshes they abort on an
// assertion for touching shapes and do not give a true depth (NOTES.md).
//
// Capsules and spheres: distance = phi(axis) - radius where phi is the least
// signed distance from the obstacle of the axis points, so for overlapping
// shapes the depth is that of the deepest axis point plus the radius: the true
// penetration depth when that point is an axis end or the obstacle is locally
// flat there, and a lower bound when the axis passes right through.
//
// Options: see options.h. The checks of the geometry and of every argument,
// and the loops over the body shapes and self pairs, are CollisionBackend's;
// this class computes the distances. Where: fcl_world.cpp (poses, obstacle
// queries), fcl_box.cpp (box body shapes through FCL), fcl_self.cpp (self
// pairs), fcl_model.cpp (the shared model), axis_distances.h (closed forms).
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "fcl_model.h"
#include "narrowgap/collision_backend.h"
#include "narrowgap/options.h"
#include "options.h"

namespace narrowgap::collision_fcl {

class FclWorld final : public CollisionBackend {
 public:
  FclWorld(const CollisionSetup& setup, const PluginOptions& options);
  FclWorld(const CollisionSetup& setup, const Options& options);

 protected:
  std::unique_ptr<CollisionBackend> cloneBackend() const override;
  void moveBodyShapes(std::span<const Eigen::Isometry3d> X_WS) override;
  bool nearestObstacle(int shape, double limit, ShapeDistance* out) override;
  void selfPairCandidates(double max_distance_mm, std::vector<int>& pairs) override;
  bool selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) override;
  bool segmentTouches(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override;
  ShapeDistance sphereNearest(const Eigen::Vector3d& center_W, double radius_mm) override;
  bool sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm) override;

 private:
  FclWorld(const FclWorld& other);  // clones: share the model, copy the poses
  void makeObjects();

  // The body shape's current pose and derived data.
  struct BodyState {
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
    Vec3 p_W_a = Vec3::Zero();  // axis ends (sphere: the centre twice)
    Vec3 p_W_b = Vec3::Zero();
    Aabb box_W;
  };

  // Signed distance of body shape `shape` to obstacle `obstacle` if < limit.
  bool shapeObstacle(int shape, int obstacle, double limit, ShapeDistance* out);
  bool axisObstacle(const Vec3& a, const Vec3& b, double radius, int obstacle, double limit, ShapeDistance* out) const;
  bool boxObstacle(int shape, int obstacle, double limit, ShapeDistance* out);
  bool boxMesh(int shape, int obstacle, double limit, ShapeDistance* out);
  // Overlapping box and mesh: the deepest box corner inside a solid mesh or
  // mesh vertex inside the box, starting from the nearest surface point.
  void boxMeshOverlap(int shape, int obstacle, const MeshNearest* near, ShapeDistance* out) const;
  bool fclConvexPair(const fcl::CollisionObjectd& body, const fcl::CollisionObjectd& other, ShapeDistance* out) const;
  // Visits obstacles near a box in world coordinates, every one without the broad phase.
  template <typename Visit>
  void forObstacles(const Aabb& box, double& limit, const Visit& visit) const;
  // FCL's object of a body shape at its current pose. Only box pairs and
  // meshes go through FCL, so moveBodyShapes() marks the objects stale and
  // they take the pose (and recompute FCL's bounding box) on first use.
  fcl::CollisionObjectd& bodyObject(int shape);

  std::shared_ptr<const WorldModel> model_;
  std::vector<BodyState> body_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> body_objects_;
  std::vector<char> body_object_stale_;  // per shape: body_objects_ lags body_
  bool body_boxes_finite_ = true;        // every body_[i].box_W
  // The self-pair sweep: the shapes by their boxes' least coordinate,
  // re-sorted from the last order each call.
  std::vector<int> sweep_order_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacle_objects_;
};

}  // namespace narrowgap::collision_fcl
