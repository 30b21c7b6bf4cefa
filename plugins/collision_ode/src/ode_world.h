// The `ode` collision backend: ODE 0.16 contacts (Debian's libode-dev, double
// precision, no libccd) turned into signed distances.
//
// Method. ODE reports contacts (point, normal, penetration depth) of
// overlapping geoms and has no separation distance. Every body shape of the
// manikin is a swept sphere (a capsule, or a sphere: the paper's RSS model),
// so the query shape is collided as a copy whose radius is inflated by a known
// margin m: the deepest contact depth d of the inflated copy gives the signed
// distance m - d. Any obstacle nearer than m is in contact with the copy, so
// the nearest of the contacts is the nearest obstacle. The margin is the
// query's max_distance_mm (plus 1 mm, so that touching shapes are in contact);
// for unbounded queries it starts at `margin_mm` and grows fourfold until a
// contact is found, up to an upper bound from a point inside every obstacle
// (so every distance is resolved, at any range).
//
// What is exact and what is not (measured by the tests; docs/collision_ode.md):
//   sphere, capsule vs sphere, capsule      ODE's closed forms: rounding
//   sphere vs box, cylinder                 ODE's closed forms: rounding
//   capsule vs box                          ODE capsule-box when separated;
//                                           overlapping (ODE's depth is that
//                                           of one axis point) the deepest
//                                           axis point by golden section on
//                                           ODE sphere-box depths (convex)
//   capsule vs cylinder                     no collider without libccd: golden
//                                           section over the axis on ODE
//                                           sphere-cylinder contacts
//   sphere vs mesh                          ODE's sphere-triangle contact point
//                                           is the exact closest point but its
//                                           depth is projected on the face
//                                           normal (short near edges and
//                                           vertices): the distance is taken
//                                           from the point. OPCODE keeps the
//                                           vertices in single precision:
//                                           about 2e-6 mm at 200 mm
//   capsule vs mesh                         ODE's capsule-trimesh depths are
//                                           wrong when deep: not used; the
//                                           sphere distance at the axis point
//                                           nearest to the mesh
//   (both against meshes)                   the plugin's own box tree over the
//                                           triangles (mesh_tree.h) finds that
//                                           point and its distance; ODE's
//                                           sphere is inflated just past it,
//                                           so ODE visits a few triangles
//   box (body shape)                        the rounded box (box + ball of
//                                           radius m) as three boxes grown
//                                           along one axis each and twelve
//                                           edge capsules: exact for
//                                           separated primitives, overlaps a
//                                           lower bound of the depth
// The conformance suite's parameter, and the declared capabilities: 1e-5 mm.
// Closed meshes are solids when `solid_meshes` is on: an axis end (a box
// corner) inside the mesh, by ray parity, has depth = its distance to the
// surface plus the radius (a lower bound when the axis passes through).
//
// Segment tests use ODE rays plus ODE point depths (an end inside a primitive
// or, for solid meshes, inside a closed mesh), and a sphere of 1e-6 mm at each
// end against meshes (touching counts as a hit).
//
// Threading: see ode_runtime.h. Each instance (each clone) owns its ODE geoms
// and its space; the mesh data is shared. Collisions involving trimeshes are
// serialised on one process-wide lock (Debian's ODE has no thread-safe
// trimesh collision), primitive collisions run in parallel.
//
// Options: see options.h. The checks of the geometry and of every argument
// (ODE asserts on non-finite input, so it is refused), and the loops over the
// body shapes and self pairs, are CollisionBackend's; this class computes the
// distances. Where: ode_world.cpp (geoms, poses, broad phase, segments and
// spheres), ode_distances.cpp (a probe against an obstacle, self pairs),
// ode_contacts.cpp (ODE's contacts turned into distances).
#pragma once

#include <ode/ode.h>

#include <array>
#include <memory>
#include <vector>

#include "narrowgap/collision_backend.h"
#include "narrowgap/options.h"
#include "ode_contacts.h"
#include "ode_mesh.h"
#include "options.h"

namespace narrowgap::collision_ode {

// What the queries derive from one obstacle of the scene (the obstacle
// itself, its shape and pose, is CollisionBackend::scene()'s).
struct ObstacleModel {
  ShapeType type = ShapeType::kSphere;
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();
  Vec3 p_W_inside = Vec3::Zero();  // a point in the solid (a vertex of a mesh): for upper bounds
  std::shared_ptr<const OdeMesh> mesh;
};

// What clones share.
struct WorldModel {
  std::vector<ObstacleModel> obstacles;
  Options options;
  bool has_meshes = false;
};

class OdeWorld final : public CollisionBackend {
 public:
  OdeWorld(const CollisionSetup& setup, const PluginOptions& options);
  OdeWorld(const CollisionSetup& setup, const Options& options);
  ~OdeWorld() override;

 protected:
  std::unique_ptr<CollisionBackend> cloneBackend() const override;
  void moveBodyShapes(std::span<const Eigen::Isometry3d> X_WS) override;
  bool nearestObstacle(int shape, double limit, ShapeDistance* out) override;
  bool selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) override;
  bool segmentTouches(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override;
  ShapeDistance sphereNearest(const Eigen::Vector3d& center_W, double radius_mm) override;
  bool sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm) override;

 private:
  OdeWorld(const OdeWorld& other);  // clones: share the model, own their geoms
  void makeGeoms();

  // A query shape: a swept sphere (segment [a, b], radius r) or a box.
  struct Probe {
    bool box = false;
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    double radius_mm = 0.0;
    Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  // box
    Vec3 half_mm = Vec3::Zero();                             // box
  };
  Probe bodyProbe(int shape) const;
  static Probe sphereProbe(const Vec3& center_W, double radius_mm);

  // The nearest obstacle of a probe if its signed distance is <= limit.
  bool nearestToProbe(const Probe& probe, double limit, ShapeDistance* out);
  // Signed distance of a probe to one obstacle if it is < m (the margin).
  bool probeObstacle(const Probe& probe, int obstacle, double m, ShapeDistance* out);
  bool roundObstacle(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out);
  // A swept sphere against a mesh obstacle, if < m: where the mesh tree puts
  // the axis nearest, measured by ODE.
  bool meshDistance(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out);
  // The least sphere distance along the axis (golden section; sampled first when not convex).
  bool axisSearch(const Vec3& a, const Vec3& b, double r, int obstacle, bool convex, double m, ShapeDistance* out);
  // Exact distance of a sphere (radius r at p) to an obstacle, if < m; infinity otherwise.
  double sphereAt(const Vec3& p, double r, int obstacle, double m, ShapeDistance* out);
  double sphereOrCapsule(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out);
  bool boxTarget(const Probe& probe, dGeomID target, bool mesh, double m, ShapeDistance* out);
  // The swept sphere inflated by m against one geom: distance if < m.
  bool roundGeom(const Vec3& a, const Vec3& b, double r, dGeomID target, bool mesh, double m, ShapeDistance* out);
  // Solid closed meshes: the deepest of the points `ends` inside, as a body of radius r.
  void interiorEnds(std::initializer_list<Vec3> ends, double r, int obstacle, ShapeDistance* best, bool* found);
  bool insideMesh(const Vec3& p_W, int obstacle);
  bool pointInPrimitive(const Vec3& p_W, int obstacle) const;
  bool rayHits(const Vec3& a_W, const Vec3& b_W, dGeomID target, bool mesh);
  // The obstacle's geom; a mesh's trimesh is made on the first call (and
  // ODE's data for it built then, once for every clone). Not to be called
  // holding meshLock().
  dGeomID obstacleGeom(int obstacle);
  // Obstacles whose boxes meet the probe grown by m (every one without the broad phase).
  const std::vector<int>& candidates(const Probe& probe, double m);
  double upperBound(const Probe& probe) const;

  std::shared_ptr<const WorldModel> model_;
  std::vector<Probe> body_;  // the current poses
  dSpaceID space_ = nullptr;
  std::vector<int> obstacle_index_;  // what each obstacle geom's data points at
  // Meshes: the two-sided trimesh (a ray meets each crossing twice), made on
  // first use and kept out of space_, where a box stands for it.
  std::vector<dGeomID> obstacle_geoms_;
  std::vector<dGeomID> space_geoms_;  // each obstacle's geom in space_ (a mesh's box)
  std::vector<dGeomID> body_geoms_;   // plain body shapes, for self pairs
  dGeomID probe_sphere_ = nullptr;
  dGeomID probe_capsule_ = nullptr;
  dGeomID bound_ = nullptr;  // a sphere around a probe, for the broad phase
  std::array<dGeomID, 3> grown_boxes_{};
  dGeomID ray_ = nullptr;
  std::vector<int> candidates_;
  std::vector<std::pair<double, int>> near_;  // nearestToProbe's candidates by their boxes' distance
  std::vector<unsigned> stamp_;
  unsigned stamp_now_ = 0;
};

}  // namespace narrowgap::collision_ode
