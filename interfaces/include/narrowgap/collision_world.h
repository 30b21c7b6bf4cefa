// The collision backend: distances between the manikin and the product
// assembly, and the cheap segment and sphere tests of the planner.
//
// Threading contract: an instance is used by one thread at a time (queries may
// keep scratch state). clone() may be called concurrently on a const instance
// and returns an independent instance that shares the immutable geometry; the
// framework makes one clone per worker thread.
//
// Units: millimetres, world frame W. Signed distance: positive is the
// separation, negative the penetration depth (how far the shapes overlap).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "narrowgap/geometry.h"
#include "narrowgap/options.h"

namespace narrowgap {

// What a backend can do and how exact it is, as OMPL's PlannerSpecs.
struct CollisionCapabilities {
  // |reported - true| for separated shapes, mm (0 for closed forms).
  double distance_tolerance_mm = 0.0;
  // |reported - true| of the penetration depth for overlapping shapes, mm.
  double penetration_tolerance_mm = 0.0;
  bool meshes = true;          // mesh obstacles are supported
  bool self_collision = true;  // selfDistances() is implemented
  // True when a shape wholly inside a closed mesh is reported as penetrating;
  // false when the mesh is treated as a surface (positive distance to its
  // nearest face).
  bool mesh_interior_is_solid = false;
};

// The nearest obstacle of one body shape.
struct ShapeDistance {
  int shape = -1;     // index into BodyGeometry::shapes
  int obstacle = -1;  // index into SceneGeometry::obstacles (or the other shape, for self pairs)
  double distance_mm = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p_W_shape = Eigen::Vector3d::Zero();     // witness point on the body shape
  Eigen::Vector3d p_W_obstacle = Eigen::Vector3d::Zero();  // witness point on the obstacle
  // Unit direction in W along which moving the body's witness point increases
  // the distance (the gradient of distance_mm with respect to p_W_shape).
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
};

struct DistanceQuery {
  // Body shapes to test (indices into BodyGeometry::shapes); `all` overrides.
  std::span<const int> shapes;
  bool all = true;
  // Shapes farther than this from every obstacle may be omitted from the
  // answer (a broad phase may stop early); infinity asks for every shape.
  double max_distance_mm = std::numeric_limits<double>::infinity();
};

class CollisionWorld {
 public:
  CollisionWorld() = default;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  virtual ~CollisionWorld() = default;

  virtual CollisionCapabilities capabilities() const = 0;
  virtual std::unique_ptr<CollisionWorld> clone() const = 0;

  // Moves the body shapes: X_WS[i] is the world pose of BodyGeometry::shapes[i]
  // (size must equal the number of shapes). Geometry is not rebuilt.
  virtual void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) = 0;

  // For every queried body shape within max_distance_mm of an obstacle, its
  // nearest obstacle, appended to `out` (which is cleared first), in the order
  // of the query. Uses the poses of the last setBodyPoses().
  virtual void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) = 0;

  // The least signed distance of the queried shapes; `distance_mm` is infinity
  // when no shape lies within max_distance_mm. Backends may override with a
  // faster search.
  virtual ShapeDistance minBodyDistance(const DistanceQuery& query) {
    bodyDistances(query, scratch_);
    ShapeDistance best;
    for (const auto& d : scratch_) {
      if (d.distance_mm < best.distance_mm) best = d;
    }
    return best;
  }

  // Self-collision: signed distances of the BodyGeometry::self_pairs closer
  // than max_distance_mm, `shape` and `obstacle` holding the two shape indices.
  virtual void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) = 0;

  // True when the closed segment [a, b] touches or crosses any obstacle.
  virtual bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) = 0;

  // Signed distance from a sphere (centre, radius) to the nearest obstacle:
  // the sphere's clearance. `obstacle`, if given, receives the obstacle index.
  virtual double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle = nullptr) = 0;

  // The sphere is free when it touches nothing. Backends may override with a
  // cheaper boolean test.
  virtual bool sphereFree(const Eigen::Vector3d& center_W, double radius_mm) {
    return sphereDistance(center_W, radius_mm) > 0.0;
  }

 private:
  std::vector<ShapeDistance> scratch_;
};

// What a collision factory receives. The geometry outlives every instance.
struct CollisionSetup {
  std::shared_ptr<const SceneGeometry> scene;
  std::shared_ptr<const BodyGeometry> body;
  // (API 1.2) Threads a backend may use to build its geometry (a big mesh's
  // bounding-volume tree); 0: as many as the machine has. The study's
  // parameters.threads.
  unsigned threads = 0;
};

}  // namespace narrowgap
