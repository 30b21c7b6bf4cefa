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
// Options: `broadphase` (bool, default true): cull obstacles with a box tree;
// false tests every obstacle exactly (a reference). `solid_meshes` (bool,
// default true): closed meshes are solids; false treats every mesh as a surface.
#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "mesh_obstacle.h"
#include "narrowgap/collision_world.h"
#include "narrowgap/options.h"
#include "obstacle_tree.h"

namespace narrowgap::fcl_backend {

// One obstacle, immutable, in world coordinates where useful.
struct ObstacleModel {
  ShapeType type = ShapeType::kSphere;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();
  Vec3 half_mm = Vec3::Zero();  // box half extents
  double radius_mm = 0.0;       // sphere, cylinder, capsule
  double half_length_mm = 0.0;  // cylinder, capsule
  Vec3 p_W_a = Vec3::Zero();    // capsule axis ends (sphere: both the centre)
  Vec3 p_W_b = Vec3::Zero();
  std::shared_ptr<const MeshObstacle> mesh;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Aabb box_W;
};

// One body shape, immutable.
struct BodyShapeModel {
  ShapeType type = ShapeType::kSphere;
  double radius_mm = 0.0;
  double half_length_mm = 0.0;
  Vec3 half_mm = Vec3::Zero();
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

// What clones share.
struct WorldModel {
  std::vector<ObstacleModel> obstacles;
  std::vector<BodyShapeModel> shapes;
  std::vector<std::pair<int, int>> self_pairs;
  // The self pairs by shapes: those naming shapes {a, b}, a < b, are
  // self_pair_ids[pair_begin[a * n + b] .. pair_begin[a * n + b + 1]).
  std::vector<int> pair_begin;
  std::vector<int> self_pair_ids;
  ObstacleTree tree;
  bool broadphase = true;
  bool solid_meshes = true;
};

class FclWorld final : public CollisionWorld {
 public:
  FclWorld(const CollisionSetup& setup, const PluginOptions& options);

  CollisionCapabilities capabilities() const override;
  std::unique_ptr<CollisionWorld> clone() const override;
  void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) override;
  void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) override;
  ShapeDistance minBodyDistance(const DistanceQuery& query) override;
  void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) override;
  bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override;
  double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle = nullptr) override;
  bool sphereFree(const Eigen::Vector3d& center_W, double radius_mm) override;

 private:
  explicit FclWorld(std::shared_ptr<const WorldModel> model);
  void makeObjects();

  // The body shape's current pose and derived data.
  struct BodyState {
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
    Vec3 p_W_a = Vec3::Zero();  // axis ends (sphere: the centre twice)
    Vec3 p_W_b = Vec3::Zero();
    Aabb box_W;
  };

  // Nearest obstacle of one shape if nearer than `limit` (which it lowers).
  bool nearestObstacle(int shape, double& limit, ShapeDistance* out);
  // Signed distance of body shape `shape` to obstacle `obstacle` if < limit.
  bool shapeObstacle(int shape, int obstacle, double limit, ShapeDistance* out);
  bool axisObstacle(const Vec3& a, const Vec3& b, double radius, int obstacle, double limit, ShapeDistance* out) const;
  bool boxObstacle(int shape, int obstacle, double limit, ShapeDistance* out);
  bool boxMesh(int shape, int obstacle, double limit, ShapeDistance* out);
  bool fclConvexPair(const fcl::CollisionObjectd& body, const fcl::CollisionObjectd& other, ShapeDistance* out) const;
  // Self pair `pair` (an index of WorldModel::self_pairs) if nearer than max_distance_mm.
  bool selfPair(int pair, double max_distance_mm, ShapeDistance* out);
  // Visits obstacles near a box in world coordinates, every one without the broad phase.
  template <typename Visit>
  void forObstacles(const Aabb& box, double& limit, const Visit& visit) const;
  // FCL's object of a body shape at its current pose. Only box pairs and
  // meshes go through FCL, so setBodyPoses() marks the objects stale and they
  // take the pose (and recompute FCL's bounding box) on first use.
  fcl::CollisionObjectd& bodyObject(int shape);

  std::shared_ptr<const WorldModel> model_;
  std::vector<BodyState> body_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> body_objects_;
  std::vector<char> body_object_stale_;  // per shape: body_objects_ lags body_
  bool body_boxes_finite_ = true;        // every body_[i].box_W
  // selfDistances()' sweep: the shapes by their boxes' least x, re-sorted
  // from the last order each call, and the pairs whose boxes come near.
  std::vector<int> sweep_order_;
  std::vector<int> near_pairs_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacle_objects_;
};

}  // namespace narrowgap::fcl_backend
