// The ode collision backend: its geoms, poses, broad phase, segment and
// sphere queries. The method and its accuracy are described at the top of
// ode_world.h and in docs/collision_ode.md.
#include "ode_world.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "ode_runtime.h"

namespace narrowgap::collision_ode {
namespace {

// Measured by the conformance suite: ODE's primitive closed forms agree to
// rounding; against meshes OPCODE keeps the vertices in single precision,
// which costs up to about 2e-6 mm at 200 mm from the origin.
constexpr double kDistanceTolerance_mm = 1e-5;
// On the conformance poses (an axis end or a box corner poking in); see the
// header comment for the cases where the depth is only a lower bound.
constexpr double kPenetrationTolerance_mm = 1e-5;

// Meshes shared by several obstacles are built once.
using MeshCache = std::map<const TriangleMesh*, std::shared_ptr<const OdeMesh>>;

ObstacleModel obstacleModel(const Obstacle& obstacle, MeshCache& meshes) {
  ObstacleModel m;
  m.type = obstacle.shape.type;
  m.X_OW = obstacle.X_WO.inverse();
  m.p_W_inside = obstacle.X_WO.translation();
  if (m.type == ShapeType::kMesh) {
    auto& shared = meshes[obstacle.shape.mesh.get()];
    if (!shared) shared = std::make_shared<OdeMesh>(*obstacle.shape.mesh);
    m.mesh = shared;
    m.p_W_inside = obstacle.X_WO * shared->anyVertex();
  }
  return m;
}

std::shared_ptr<const WorldModel> buildModel(const CollisionSetup& setup, const Options& options) {
  auto model = std::make_shared<WorldModel>();
  model->options = options;
  MeshCache meshes;
  for (const Obstacle& obstacle : setup.scene->obstacles) {
    model->obstacles.push_back(obstacleModel(obstacle, meshes));
    model->has_meshes = model->has_meshes || obstacle.shape.type == ShapeType::kMesh;
  }
  return model;
}

}  // namespace

OdeWorld::OdeWorld(const CollisionSetup& setup, const PluginOptions& options)
    : OdeWorld(setup, parseOptions(options)) {}

OdeWorld::OdeWorld(const CollisionSetup& setup, const Options& options)
    : CollisionBackend({"ode", options.capabilities(kDistanceTolerance_mm, kPenetrationTolerance_mm),
                        /*finite_inputs=*/true},
                       setup),
      model_(buildModel(setup, options)) {
  makeGeoms();
}

OdeWorld::OdeWorld(const OdeWorld& other) : CollisionBackend(other), model_(other.model_) {
  makeGeoms();
  body_ = other.body_;
  for (std::size_t i = 0; i < body_.size(); ++i) setPose(body_geoms_[i], body_[i].X_WS);
}

OdeWorld::~OdeWorld() {
  std::lock_guard<std::mutex> lock(meshLock());
  for (dGeomID g : body_geoms_) dGeomDestroy(g);
  for (dGeomID g : {probe_sphere_, probe_capsule_, bound_, ray_}) {
    if (g) dGeomDestroy(g);
  }
  for (dGeomID g : grown_boxes_) {
    if (g) dGeomDestroy(g);
  }
  for (std::size_t i = 0; i < obstacle_geoms_.size(); ++i) {  // the trimeshes made, outside the space
    if (model_->obstacles[i].type == ShapeType::kMesh && obstacle_geoms_[i]) dGeomDestroy(obstacle_geoms_[i]);
  }
  if (space_) dSpaceDestroy(space_);  // destroys the other obstacle geoms and the meshes' boxes in it
}

dGeomID OdeWorld::obstacleGeom(int obstacle) {
  dGeomID& g = obstacle_geoms_[obstacle];
  if (!g) {  // a mesh not yet asked about in this world
    const dTriMeshDataID data = model_->obstacles[obstacle].mesh->twoSided();  // built once, for every clone
    std::lock_guard<std::mutex> lock(meshLock());
    g = dCreateTriMesh(nullptr, data, nullptr, nullptr, nullptr);
    setPose(g, scene().obstacles[obstacle].X_WO);
    dGeomSetData(g, &obstacle_index_[obstacle]);
  }
  return g;
}

void OdeWorld::makeGeoms() {
  OdeThread::ensure();
  std::lock_guard<std::mutex> lock(meshLock());
  // Each geom's data points at its obstacle's index (a fixed vector: the pointers stay valid).
  obstacle_index_.resize(model_->obstacles.size());
  std::iota(obstacle_index_.begin(), obstacle_index_.end(), 0);
  space_ = dHashSpaceCreate(nullptr);
  dSpaceSetCleanup(space_, 1);
  for (std::size_t i = 0; i < model_->obstacles.size(); ++i) {
    const ObstacleModel& o = model_->obstacles[i];
    const Obstacle& source = scene().obstacles[i];
    const Shape& s = source.shape;
    dGeomID g = nullptr;
    switch (s.type) {
      case ShapeType::kBox:
        g = dCreateBox(space_, s.size_mm.x(), s.size_mm.y(), s.size_mm.z());
        break;
      case ShapeType::kSphere:
        g = dCreateSphere(space_, s.radius_mm);
        break;
      case ShapeType::kCapsule:
        g = dCreateCapsule(space_, s.radius_mm, s.length_mm);
        break;
      case ShapeType::kCylinder:
        g = dCreateCylinder(space_, s.radius_mm, s.length_mm);
        break;
      case ShapeType::kMesh: {
        // In the broad phase, the box of the mesh's bounds in its own frame:
        // the world box ODE would give the trimesh (its bounds' box, turned).
        // The trimesh is made when a query first needs it (obstacleGeom).
        const Vec3 size = o.mesh->boxMax() - o.mesh->boxMin();
        Eigen::Isometry3d X_WB = source.X_WO;
        X_WB.translate(0.5 * (o.mesh->boxMin() + o.mesh->boxMax()));
        const dGeomID proxy = dCreateBox(space_, size.x(), size.y(), size.z());
        setPose(proxy, X_WB);
        dGeomSetData(proxy, &obstacle_index_[i]);
        space_geoms_.push_back(proxy);
        break;
      }
    }
    if (g) {
      setPose(g, source.X_WO);
      dGeomSetData(g, &obstacle_index_[i]);
      space_geoms_.push_back(g);
    }
    obstacle_geoms_.push_back(g);
  }
  for (const BodyShape& body_shape : body().shapes) {
    const Shape& s = body_shape.shape;
    switch (s.type) {
      case ShapeType::kBox:
        body_geoms_.push_back(dCreateBox(nullptr, s.size_mm.x(), s.size_mm.y(), s.size_mm.z()));
        break;
      case ShapeType::kCapsule:
        body_geoms_.push_back(s.length_mm > 0.0 ? dCreateCapsule(nullptr, s.radius_mm, s.length_mm)
                                                : dCreateSphere(nullptr, s.radius_mm));
        break;
      default:
        body_geoms_.push_back(dCreateSphere(nullptr, s.radius_mm));
        break;
    }
  }
  probe_sphere_ = dCreateSphere(nullptr, 1.0);
  probe_capsule_ = dCreateCapsule(nullptr, 1.0, 1.0);
  bound_ = dCreateSphere(nullptr, 1.0);
  for (dGeomID& g : grown_boxes_) g = dCreateBox(nullptr, 1.0, 1.0, 1.0);
  ray_ = dCreateRay(nullptr, 1.0);
  dGeomRaySetFirstContact(ray_, 0);  // every hit, front and back faces
  dGeomRaySetBackfaceCull(ray_, 0);
  dGeomRaySetClosestHit(ray_, 0);
  stamp_.assign(model_->obstacles.size(), 0);
  body_.assign(static_cast<std::size_t>(shapeCount()), Probe{});
  std::vector<Eigen::Isometry3d> identity(static_cast<std::size_t>(shapeCount()), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < identity.size(); ++i) {
    body_[i] = bodyProbe(static_cast<int>(i));
  }
}

std::unique_ptr<CollisionBackend> OdeWorld::cloneBackend() const {
  return std::unique_ptr<CollisionBackend>(new OdeWorld(*this));
}

OdeWorld::Probe OdeWorld::bodyProbe(int shape) const {
  const Shape& s = body().shapes[shape].shape;
  Probe p = body_[shape];
  p.box = s.type == ShapeType::kBox;
  p.half_mm = p.box ? Vec3(0.5 * s.size_mm) : Vec3::Zero();
  p.radius_mm = p.box ? 0.0 : s.radius_mm;
  const double half_length_mm = s.type == ShapeType::kCapsule ? 0.5 * s.length_mm : 0.0;
  if (p.box) {
    p.a = p.b = p.X_WS.translation();
  } else {
    p.a = p.X_WS * Vec3(0.0, 0.0, -half_length_mm);
    p.b = p.X_WS * Vec3(0.0, 0.0, half_length_mm);
  }
  return p;
}

void OdeWorld::moveBodyShapes(std::span<const Eigen::Isometry3d> X_WS) {
  for (std::size_t i = 0; i < X_WS.size(); ++i) {
    body_[i].X_WS = X_WS[i];
    body_[i] = bodyProbe(static_cast<int>(i));
    setPose(body_geoms_[i], X_WS[i]);
  }
}

double OdeWorld::upperBound(const Probe& probe) const {
  // The distance from a point of the probe to a point of an obstacle bounds the signed distance.
  double bound = std::numeric_limits<double>::infinity();
  for (const ObstacleModel& o : model_->obstacles) bound = std::min(bound, (probe.a - o.p_W_inside).norm());
  return bound;
}

const std::vector<int>& OdeWorld::candidates(const Probe& probe, double m) {
  candidates_.clear();
  if (!model_->options.broadphase) {
    for (int o = 0; o < static_cast<int>(model_->obstacles.size()); ++o) candidates_.push_back(o);
    return candidates_;
  }
  // A sphere around the probe grown by m, against the scene's hash space.
  const Vec3 centre = probe.box ? Vec3(probe.X_WS.translation()) : Vec3(0.5 * (probe.a + probe.b));
  const double reach = probe.box ? probe.half_mm.norm() : 0.5 * (probe.b - probe.a).norm() + probe.radius_mm;
  dGeomSphereSetRadius(bound_, reach + m);
  dGeomSetPosition(bound_, centre.x(), centre.y(), centre.z());
  if (++stamp_now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    stamp_now_ = 1;
  }
  auto near = [](void* data, dGeomID, dGeomID o2) {
    auto* self = static_cast<OdeWorld*>(data);
    const int index = *static_cast<const int*>(dGeomGetData(o2));
    if (self->stamp_[index] == self->stamp_now_) return;
    self->stamp_[index] = self->stamp_now_;
    self->candidates_.push_back(index);
  };
  if (model_->has_meshes) {
    std::lock_guard<std::mutex> lock(meshLock());
    dSpaceCollide2(bound_, reinterpret_cast<dGeomID>(space_), this, near);
  } else {
    dSpaceCollide2(bound_, reinterpret_cast<dGeomID>(space_), this, near);
  }
  std::sort(candidates_.begin(), candidates_.end());
  return candidates_;
}

bool OdeWorld::pointInPrimitive(const Vec3& p_W, int obstacle) const {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const Shape& s = scene().obstacles[obstacle].shape;
  const dGeomID g = obstacle_geoms_[obstacle];
  switch (o.type) {
    case ShapeType::kBox: {
      // dGeomBoxPointDepth returns -(distance to the far face) just outside a face: useless for touching.
      const Vec3 p = o.X_OW * p_W;
      return (p.cwiseAbs().array() <= 0.5 * s.size_mm.array() + kTouch_mm).all();
    }
    case ShapeType::kSphere:
      return dGeomSpherePointDepth(g, p_W.x(), p_W.y(), p_W.z()) >= -kTouch_mm;
    case ShapeType::kCapsule:
      return dGeomCapsulePointDepth(g, p_W.x(), p_W.y(), p_W.z()) >= -kTouch_mm;
    case ShapeType::kCylinder: {
      // ODE 0.16 has no cylinder point depth.
      const Vec3 p = o.X_OW * p_W;
      return std::hypot(p.x(), p.y()) <= s.radius_mm + kTouch_mm && std::abs(p.z()) <= 0.5 * s.length_mm + kTouch_mm;
    }
    case ShapeType::kMesh:
      break;
  }
  return false;
}

bool OdeWorld::rayHits(const Vec3& a_W, const Vec3& b_W, dGeomID target, bool mesh) {
  const Vec3 d = b_W - a_W;
  const double length = d.norm();
  if (!(length > 0.0)) return false;
  dGeomRaySetLength(ray_, length);
  dGeomRaySet(ray_, a_W.x(), a_W.y(), a_W.z(), d.x() / length, d.y() / length, d.z() / length);
  dContactGeom contact;
  if (mesh) {
    std::lock_guard<std::mutex> lock(meshLock());
    return dCollide(ray_, target, 1, &contact, sizeof(dContactGeom)) > 0;
  }
  return dCollide(ray_, target, 1, &contact, sizeof(dContactGeom)) > 0;
}

bool OdeWorld::segmentTouches(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  OdeThread::ensure();
  Probe probe;
  probe.a = a_W;
  probe.b = b_W;
  for (int o : candidates(probe, kPad_mm)) {
    const ObstacleModel& ob = model_->obstacles[o];
    if (ob.type != ShapeType::kMesh) {
      if (pointInPrimitive(a_W, o) || pointInPrimitive(b_W, o) || rayHits(a_W, b_W, obstacleGeom(o), false)) {
        return true;
      }
      continue;
    }
    if (rayHits(a_W, b_W, obstacleGeom(o), true)) return true;
    for (const Vec3& p : {a_W, b_W}) {
      ShapeDistance d;
      if (roundGeom(p, p, 0.0, obstacleGeom(o), true, kTouch_mm, &d)) return true;
    }
    if (model_->options.solid_meshes && ob.mesh->closed() && insideMesh(a_W, o)) return true;
  }
  return false;
}

OdeWorld::Probe OdeWorld::sphereProbe(const Vec3& center_W, double radius_mm) {
  Probe probe;
  probe.a = probe.b = center_W;
  probe.radius_mm = radius_mm;
  return probe;
}

ShapeDistance OdeWorld::sphereNearest(const Eigen::Vector3d& center_W, double radius_mm) {
  OdeThread::ensure();
  ShapeDistance d;
  if (!nearestToProbe(sphereProbe(center_W, radius_mm), std::numeric_limits<double>::infinity(), &d)) return {};
  return d;
}

bool OdeWorld::sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm) {
  OdeThread::ensure();
  ShapeDistance d;
  return !nearestToProbe(sphereProbe(center_W, radius_mm), 0.0, &d);
}

}  // namespace narrowgap::collision_ode
