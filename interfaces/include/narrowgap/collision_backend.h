// The base of the collision backends: what every backend of CollisionWorld
// does the same way, written once, as Drake's geometry engines do.
//
// The public methods (CollisionWorld's) are final and implemented here: they
// check their arguments (pose counts, shape indices, and for backends that
// declare it, finite inputs), run the loops over the manikin's shapes and
// self pairs, and fill in the indices of the answers. The constructor checks
// the geometry (every obstacle and body shape, every self pair) before the
// backend builds anything from it. A backend derives from this class and
// implements the protected hooks: only the geometry it really computes.
//
//   class MyWorld final : public CollisionBackend {
//    public:
//     MyWorld(const CollisionSetup& setup, const PluginOptions& options)
//         : CollisionBackend({"mine", capabilities...}, setup) { /* build from setup */ }
//    protected:
//     bool nearestObstacle(int shape, double limit, ShapeDistance* out) override;
//     ...
//   };
//
// Hooks are called only with valid arguments: shape and self pair indices in
// range, and (when `finite_inputs` is set) finite poses, points and radii.
// They run on the thread that calls the public method, one at a time per
// instance (CollisionWorld's threading contract).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "narrowgap/api.h"
#include "narrowgap/collision_world.h"
#include "narrowgap/options.h"

namespace narrowgap {

// What a backend tells the base once, at construction.
struct CollisionBackendInfo {
  // Names the backend in every error message ("fcl: body shape 3 ...").
  std::string name;
  // Returned by capabilities(); fixed for the lifetime of the instance.
  CollisionCapabilities capabilities;
  // Refuse non-finite poses (of obstacles and of body shapes), points and
  // radii with std::invalid_argument instead of passing them to the hooks:
  // for backends whose library asserts on them (ODE). Off, they reach the
  // hooks, which must answer (with non-finite distances if need be).
  bool finite_inputs = false;
};

// The options the backends of this tree share, with the same meaning; a
// backend's own Options derives from it and adds its keys.
struct NARROWGAP_EXPORT CollisionBackendOptions {
  // Cull obstacles with the backend's broad phase; false tests every
  // obstacle exactly (a reference for the broad phase).
  bool broadphase = true;
  // Closed meshes are solids (a shape inside one is penetrating); false
  // treats every mesh as a surface.
  bool solid_meshes = true;

  // Reads `broadphase` and `solid_meshes` (defaults as above).
  void read(const PluginOptions& options);
  // What a backend with these options declares: meshes and self pairs, the
  // interior of closed meshes solid as `solid_meshes` says, and the given
  // tolerances (CollisionCapabilities).
  CollisionCapabilities capabilities(double distance_tolerance_mm, double penetration_tolerance_mm) const;
};

class NARROWGAP_EXPORT CollisionBackend : public CollisionWorld {
 public:
  CollisionCapabilities capabilities() const final;
  std::unique_ptr<CollisionWorld> clone() const final;
  void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) final;
  void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) final;
  ShapeDistance minBodyDistance(const DistanceQuery& query) final;
  void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) final;
  bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) final;
  double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle = nullptr) final;
  bool sphereFree(const Eigen::Vector3d& center_W, double radius_mm) final;

  // Throws std::invalid_argument, prefixed "<name>: ", naming the first
  // obstacle, body shape or self pair the backends cannot take: no scene or
  // body; non-positive or non-finite sizes (a capsule body shape may have
  // length 0, a sphere); a mesh without triangles or with an index out of
  // range; a body shape that is not a sphere, capsule or box; a self pair
  // that does not name two different shapes; with finite_inputs, a
  // non-finite obstacle pose. Called by the constructor.
  static void validate(const CollisionSetup& setup, const std::string& name, bool finite_inputs);

 protected:
  // Validates `setup` (see validate()) and keeps it for the hooks.
  CollisionBackend(CollisionBackendInfo info, const CollisionSetup& setup);
  // For clones: shares the other's geometry and description.
  CollisionBackend(const CollisionBackend& other);

  const std::string& name() const { return shared_->info.name; }
  const SceneGeometry& scene() const { return *shared_->setup.scene; }
  const BodyGeometry& body() const { return *shared_->setup.body; }
  int shapeCount() const { return shared_->shape_count; }

  // A copy that shares the immutable geometry and holds this one's poses.
  virtual std::unique_ptr<CollisionBackend> cloneBackend() const = 0;
  // X_WS.size() is the number of body shapes.
  virtual void moveBodyShapes(std::span<const Eigen::Isometry3d> X_WS) = 0;
  // The nearest obstacle of body shape `shape` if its signed distance is at
  // most `limit`, with `obstacle` set (the base sets `shape`). Obstacles
  // farther than `limit` may be skipped; `limit` may be infinite.
  virtual bool nearestObstacle(int shape, double limit, ShapeDistance* out) = 0;
  // The self pairs (indices into BodyGeometry::self_pairs, ascending) that
  // may lie within max_distance_mm; the default is every pair. A broad phase
  // overrides it.
  virtual void selfPairCandidates(double max_distance_mm, std::vector<int>& pairs);
  // The signed distance of self pair `pair`, shape first, other shape as the
  // obstacle, if at most max_distance_mm (the base sets both indices).
  virtual bool selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) = 0;
  virtual bool segmentTouches(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) = 0;
  // The nearest obstacle of a sphere, `obstacle` -1 and distance infinity
  // when there is none.
  virtual ShapeDistance sphereNearest(const Eigen::Vector3d& center_W, double radius_mm) = 0;
  // True when the sphere touches no obstacle; the default asks sphereNearest().
  virtual bool sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm);

 private:
  // Throws std::out_of_range for a queried shape index not in
  // [0, shapeCount()), before any hook runs.
  void checkShapes(const DistanceQuery& query) const;
  void checkPoint(const char* method, const Eigen::Vector3d& p_W) const;
  void checkSphere(const char* method, const Eigen::Vector3d& center_W, double radius_mm) const;

  struct Shared {
    CollisionBackendInfo info;
    CollisionSetup setup;
    int shape_count = 0;
  };
  std::shared_ptr<const Shared> shared_;
  std::vector<int> pairs_;  // selfDistances()' candidates, kept to avoid an allocation per call
};

}  // namespace narrowgap
