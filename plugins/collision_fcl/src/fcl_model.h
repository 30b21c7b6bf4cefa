// The immutable model of the fcl backend, built once from a validated
// CollisionSetup and shared by every clone: the obstacles in world
// coordinates with their FCL geometry (boxes and cylinders) or mesh and
// their box tree, the body shapes, and
// the self pairs indexed by shape pair.
#pragma once

#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <utility>
#include <vector>

#include "bvh_cache.h"
#include "mesh_obstacle.h"
#include "narrowgap/collision_world.h"
#include "obstacle_tree.h"
#include "options.h"

namespace narrowgap::collision_fcl {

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
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  // boxes and cylinders, for FCL's GJK; null otherwise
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
  // Writes the trees built for the on-disk cache; its destruction (with the
  // last clone's model) waits for the files.
  std::shared_ptr<CacheWriter> cache_writer;
};

// The model of `setup`, which CollisionBackend has validated.
std::shared_ptr<const WorldModel> buildModel(const CollisionSetup& setup, const Options& options);

}  // namespace narrowgap::collision_fcl
