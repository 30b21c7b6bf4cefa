// The ode collision backend; the method and its accuracy are described at the
// top of ode_world.h and in docs/collision_ode.md.
#include "ode_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "ode_runtime.h"

namespace narrowgap::ode_backend {
namespace {

// The twelve edges of a box of half extents h, in its frame: along each axis,
// the two other coordinates at their four sign combinations.
std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 12> boxEdges(const Eigen::Vector3d& h) {
  std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 12> edges;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d e0, e1;
      e0[axis] = -h[axis];
      e1[axis] = h[axis];
      e0[u] = e1[u] = (k & 1 ? 1 : -1) * h[u];
      e0[v] = e1[v] = (k & 2 ? 1 : -1) * h[v];
      edges[4 * axis + k] = {e0, e1};
    }
  }
  return edges;
}

constexpr double kPad_mm = 1.0;        // margin beyond a bounded query: touching shapes are in contact
constexpr double kTouch_mm = 1e-6;     // segment ends this close to a mesh touch it
constexpr int kMaxContacts = 4096;     // per dCollide; ODE stops at this many (a probe touching more triangles)
constexpr int kSamples = 9;            // axis samples of a capsule against a mesh
constexpr double kGrowth = 4.0;        // margin growth of unbounded queries

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

std::string describe(const char* what, std::size_t index, const std::string& name) {
  return std::string(what) + " " + std::to_string(index) + (name.empty() ? "" : " (" + name + ")");
}

void setPose(dGeomID g, const Eigen::Isometry3d& X) {
  const Vec3 p = X.translation();
  dGeomSetPosition(g, p.x(), p.y(), p.z());
  dMatrix3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[4 * i + j] = X.linear()(i, j);
    R[4 * i + 3] = 0.0;
  }
  dGeomSetRotation(g, R);
}

Vec3 toVec(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

// The deepest contact of `probe` against `target`, its normal turned to the
// direction in which the probe moves to separate.
struct Contact {
  double depth = -std::numeric_limits<double>::infinity();
  Vec3 pos = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
};

thread_local std::vector<dContactGeom> t_contacts(kMaxContacts);

int collide(dGeomID probe, dGeomID target, bool mesh) {
  if (mesh) {
    std::lock_guard<std::mutex> lock(meshLock());
    return dCollide(probe, target, kMaxContacts, t_contacts.data(), sizeof(dContactGeom));
  }
  return dCollide(probe, target, kMaxContacts, t_contacts.data(), sizeof(dContactGeom));
}

bool deepest(dGeomID probe, dGeomID target, bool mesh, Contact* best) {
  const int count = collide(probe, target, mesh);
  bool found = false;
  for (int i = 0; i < count; ++i) {
    const dContactGeom& c = t_contacts[i];
    if (!std::isfinite(c.depth) || c.depth <= best->depth) continue;
    Vec3 n = toVec(c.normal);
    if (c.g1 != probe) n = -n;
    const double norm = n.norm();
    if (!(norm > 0.5)) continue;  // ODE gives unit normals; anything else is not a contact
    best->depth = c.depth;
    best->pos = toVec(c.pos);
    best->n = n / norm;
    found = true;
  }
  return found;
}

// A sphere probe centred at c against a trimesh. ODE's sphere-triangle
// contact point is the triangle's closest point to c, but its depth is
// projected on the face normal (short near edges and vertices): the distance
// is taken from the point instead, |c - pos|, exact.
bool nearestOnMesh(dGeomID probe, const Vec3& c, dGeomID target, Contact* best) {
  const int count = collide(probe, target, true);
  bool found = false;
  double best_sq = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const Vec3 pos = toVec(t_contacts[i].pos);
    const double sq = (c - pos).squaredNorm();
    if (!std::isfinite(sq) || sq >= best_sq) continue;
    best_sq = sq;
    best->pos = pos;
    const double dist = std::sqrt(sq);
    Vec3 n = toVec(t_contacts[i].normal);
    if (t_contacts[i].g1 != probe) n = -n;
    best->n = dist > 1e-9 ? Vec3((c - pos) / dist) : Vec3(n.normalized());
    best->depth = dGeomSphereGetRadius(probe) - dist;
    found = true;
  }
  return found;
}

// The point of segment [a, b] on the line through p along n (the nearest to it).
Vec3 axisPointOnLine(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& n) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0.0) return a;
  // Minimise |(a + t d - p) x n|^2: the component of a + t d - p across n.
  const Vec3 d_perp = d - d.dot(n) * n;
  const double denom = d_perp.squaredNorm();
  if (denom <= 1e-12 * dd) return d.dot(n) <= 0.0 ? b : a;  // along n: the end deepest against n
  const Vec3 w = (a - p) - (a - p).dot(n) * n;
  const double t = std::clamp(-w.dot(d_perp) / denom, 0.0, 1.0);
  return a + t * d;
}

// A swept sphere's answer from the deepest contact of its inflated copy.
ShapeDistance fromContact(const Vec3& a, const Vec3& b, double r, double m, const Contact& c) {
  ShapeDistance d;
  d.distance_mm = m - c.depth;
  d.normal_W = c.n;
  const Vec3 axis = axisPointOnLine(a, b, c.pos, c.n);
  d.p_W_shape = axis - r * c.n;
  d.p_W_obstacle = d.p_W_shape - d.distance_mm * c.n;
  return d;
}

Eigen::Isometry3d segmentPose(const Vec3& a, const Vec3& b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Vec3 d = b - a;
  X.translation() = 0.5 * (a + b);
  if (d.norm() > 0.0) X.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  return X;
}

// Brent's minimiser of f on [lo, hi] (golden section with parabolic steps),
// to `tol` in the argument. f must be finite on [lo, hi].
template <typename F>
void brentMinimise(double lo, double hi, double tol, const F& f) {
  constexpr double kGolden = 0.3819660112501051;
  double a = lo;
  double b = hi;
  double x = a + kGolden * (b - a);
  double w = x;
  double v = x;
  double fx = f(x);
  double fw = fx;
  double fv = fx;
  double d = 0.0;
  double e = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double xm = 0.5 * (a + b);
    const double tol2 = 2.0 * tol;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) return;
    bool golden = true;
    if (std::abs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_before = e;
      e = d;
      if (std::isfinite(p) && std::isfinite(q) && std::abs(p) < std::abs(0.5 * q * e_before) && p > q * (a - x) &&
          p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = x >= xm ? a - x : b - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d >= 0.0 ? tol : -tol);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
}

}  // namespace

OdeWorld::OdeWorld(const CollisionSetup& setup, const PluginOptions& options) {
  auto model = std::make_shared<WorldModel>();
  model->broadphase = options.get<bool>("broadphase", true);
  model->solid_meshes = options.get<bool>("solid_meshes", true);
  model->margin_mm = options.getInRange<double>("margin_mm", 50.0, 1e-3, 1e6);
  options.rejectUnknown({"broadphase", "solid_meshes", "margin_mm"});
  if (!setup.scene || !setup.body) throw std::invalid_argument("ode: the collision setup has no scene or no body");

  std::map<const TriangleMesh*, std::shared_ptr<const OdeMesh>> meshes;  // shared meshes built once
  for (std::size_t i = 0; i < setup.scene->obstacles.size(); ++i) {
    const Obstacle& obstacle = setup.scene->obstacles[i];
    const Shape& shape = obstacle.shape;
    const std::string what = describe("obstacle", i, obstacle.name);
    if (!obstacle.X_WO.matrix().allFinite()) throw std::invalid_argument("ode: " + what + ": pose is not finite");
    ObstacleModel m;
    m.type = shape.type;
    m.X_WO = obstacle.X_WO;
    m.X_OW = obstacle.X_WO.inverse();
    m.p_W_inside = m.X_WO.translation();
    switch (shape.type) {
      case ShapeType::kBox:
        if (!(shape.size_mm.array() > 0.0).all() || !shape.size_mm.allFinite()) {
          throw std::invalid_argument("ode: " + what + ": box sizes must be positive");
        }
        m.size_mm = shape.size_mm;
        break;
      case ShapeType::kSphere:
        if (!positiveFinite(shape.radius_mm)) throw std::invalid_argument("ode: " + what + ": radius must be positive");
        m.radius_mm = shape.radius_mm;
        break;
      case ShapeType::kCylinder:
      case ShapeType::kCapsule:
        if (!positiveFinite(shape.radius_mm) || !positiveFinite(shape.length_mm)) {
          throw std::invalid_argument("ode: " + what + ": radius and length must be positive");
        }
        m.radius_mm = shape.radius_mm;
        m.length_mm = shape.length_mm;
        break;
      case ShapeType::kMesh: {
        if (!shape.mesh) throw std::invalid_argument("ode: " + what + ": mesh has no data");
        auto& shared = meshes[shape.mesh.get()];
        if (!shared) shared = std::make_shared<OdeMesh>(*shape.mesh);
        m.mesh = shared;
        m.p_W_inside = m.X_WO * shared->anyVertex();
        model->has_meshes = true;
        break;
      }
    }
    model->obstacles.push_back(std::move(m));
  }

  for (std::size_t i = 0; i < setup.body->shapes.size(); ++i) {
    const BodyShape& body_shape = setup.body->shapes[i];
    const Shape& shape = body_shape.shape;
    const std::string what = describe("body shape", i, body_shape.link_name);
    BodyShapeModel m;
    m.type = shape.type;
    switch (shape.type) {
      case ShapeType::kSphere:
        if (!positiveFinite(shape.radius_mm)) throw std::invalid_argument("ode: " + what + ": radius must be positive");
        m.radius_mm = shape.radius_mm;
        break;
      case ShapeType::kCapsule:
        if (!positiveFinite(shape.radius_mm) || !(shape.length_mm >= 0.0) || !std::isfinite(shape.length_mm)) {
          throw std::invalid_argument("ode: " + what + ": capsule radius must be positive, length not negative");
        }
        m.radius_mm = shape.radius_mm;
        m.half_length_mm = 0.5 * shape.length_mm;
        break;
      case ShapeType::kBox:
        if (!(shape.size_mm.array() > 0.0).all() || !shape.size_mm.allFinite()) {
          throw std::invalid_argument("ode: " + what + ": box sizes must be positive");
        }
        m.half_mm = 0.5 * shape.size_mm;
        break;
      default:
        throw std::invalid_argument("ode: " + what + ": body shapes must be spheres, capsules or boxes, got " +
                                    shapeTypeName(shape.type));
    }
    model->shapes.push_back(std::move(m));
  }
  const int n = static_cast<int>(model->shapes.size());
  for (const auto& [i, j] : setup.body->self_pairs) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
      throw std::invalid_argument("ode: self pair (" + std::to_string(i) + ", " + std::to_string(j) +
                                  ") does not name two body shapes");
    }
  }
  model->self_pairs = setup.body->self_pairs;
  model_ = std::move(model);
  makeGeoms();
}

OdeWorld::OdeWorld(std::shared_ptr<const WorldModel> model) : model_(std::move(model)) { makeGeoms(); }

OdeWorld::~OdeWorld() {
  std::lock_guard<std::mutex> lock(meshLock());
  for (dGeomID g : body_geoms_) dGeomDestroy(g);
  for (dGeomID g : {probe_sphere_, probe_capsule_, bound_, ray_}) {
    if (g) dGeomDestroy(g);
  }
  for (dGeomID g : grown_boxes_) {
    if (g) dGeomDestroy(g);
  }
  if (space_) dSpaceDestroy(space_);  // destroys the obstacle geoms in it
}

void OdeWorld::makeGeoms() {
  OdeThread::ensure();
  std::lock_guard<std::mutex> lock(meshLock());
  space_ = dHashSpaceCreate(nullptr);
  dSpaceSetCleanup(space_, 1);
  for (std::size_t i = 0; i < model_->obstacles.size(); ++i) {
    const ObstacleModel& o = model_->obstacles[i];
    std::array<dGeomID, 2> g{nullptr, nullptr};
    switch (o.type) {
      case ShapeType::kBox: g[0] = dCreateBox(space_, o.size_mm.x(), o.size_mm.y(), o.size_mm.z()); break;
      case ShapeType::kSphere: g[0] = dCreateSphere(space_, o.radius_mm); break;
      case ShapeType::kCapsule: g[0] = dCreateCapsule(space_, o.radius_mm, o.length_mm); break;
      case ShapeType::kCylinder: g[0] = dCreateCylinder(space_, o.radius_mm, o.length_mm); break;
      case ShapeType::kMesh:
        g[0] = dCreateTriMesh(space_, o.mesh->twoSided(), nullptr, nullptr, nullptr);
        g[1] = dCreateTriMesh(space_, o.mesh->front(), nullptr, nullptr, nullptr);
        break;
    }
    for (dGeomID geom : g) {
      if (!geom) continue;
      setPose(geom, o.X_WO);
      dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    }
    obstacle_geoms_.push_back(g);
  }
  for (const BodyShapeModel& s : model_->shapes) {
    switch (s.type) {
      case ShapeType::kBox:
        body_geoms_.push_back(dCreateBox(nullptr, 2.0 * s.half_mm.x(), 2.0 * s.half_mm.y(), 2.0 * s.half_mm.z()));
        break;
      case ShapeType::kCapsule:
        body_geoms_.push_back(s.half_length_mm > 0.0 ? dCreateCapsule(nullptr, s.radius_mm, 2.0 * s.half_length_mm)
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
  body_.assign(model_->shapes.size(), Probe{});
  std::vector<Eigen::Isometry3d> identity(model_->shapes.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < identity.size(); ++i) {
    body_[i] = bodyProbe(static_cast<int>(i));
  }
}

CollisionCapabilities OdeWorld::capabilities() const {
  CollisionCapabilities c;
  // Measured by the conformance suite: ODE's primitive closed forms agree to
  // rounding; against meshes OPCODE keeps the vertices in single precision,
  // which costs up to about 2e-6 mm at 200 mm from the origin.
  c.distance_tolerance_mm = 1e-5;
  // On the conformance poses (an axis end or a box corner poking in); see the
  // header comment for the cases where the depth is only a lower bound.
  c.penetration_tolerance_mm = 1e-5;
  c.meshes = true;
  c.self_collision = true;
  c.mesh_interior_is_solid = model_->solid_meshes;
  return c;
}

std::unique_ptr<CollisionWorld> OdeWorld::clone() const {
  std::unique_ptr<OdeWorld> copy(new OdeWorld(model_));
  copy->body_ = body_;
  for (std::size_t i = 0; i < body_.size(); ++i) setPose(copy->body_geoms_[i], body_[i].X_WS);
  return copy;
}

OdeWorld::Probe OdeWorld::bodyProbe(int shape) const {
  const BodyShapeModel& m = model_->shapes[shape];
  Probe p = body_[shape];
  p.box = m.type == ShapeType::kBox;
  p.half_mm = m.half_mm;
  p.radius_mm = m.radius_mm;
  if (p.box) {
    p.a = p.b = p.X_WS.translation();
  } else {
    p.a = p.X_WS * Vec3(0.0, 0.0, -m.half_length_mm);
    p.b = p.X_WS * Vec3(0.0, 0.0, m.half_length_mm);
  }
  return p;
}

void OdeWorld::setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != model_->shapes.size()) {
    throw std::invalid_argument("ode: setBodyPoses got " + std::to_string(X_WS.size()) + " poses for " +
                                std::to_string(model_->shapes.size()) + " shapes");
  }
  for (std::size_t i = 0; i < X_WS.size(); ++i) {
    if (!X_WS[i].matrix().allFinite()) {
      throw std::invalid_argument("ode: setBodyPoses: pose " + std::to_string(i) + " is not finite");
    }
  }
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
  if (!model_->broadphase) {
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
    const int index = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(o2)));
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

bool OdeWorld::roundGeom(const Vec3& a, const Vec3& b, double r, dGeomID target, bool mesh, double m,
                         ShapeDistance* out) {
  const double length = (b - a).norm();
  dGeomID probe = probe_sphere_;
  if (length > 0.0) {
    probe = probe_capsule_;
    dGeomCapsuleSetParams(probe, r + m, length);
    setPose(probe, segmentPose(a, b));
  } else {
    dGeomSphereSetRadius(probe, r + m);
    dGeomSetPosition(probe, a.x(), a.y(), a.z());
  }
  Contact c;
  const bool found = mesh && length == 0.0 ? nearestOnMesh(probe, a, target, &c) : deepest(probe, target, mesh, &c);
  if (!found) return false;
  const ShapeDistance d = fromContact(a, b, r, m, c);
  if (!(d.distance_mm < m)) return false;
  *out = d;
  return true;
}

double OdeWorld::sphereAt(const Vec3& p, double r, int obstacle, double m, ShapeDistance* out) {
  const bool mesh = model_->obstacles[obstacle].type == ShapeType::kMesh;
  out->distance_mm = std::numeric_limits<double>::infinity();
  ShapeDistance d;
  if (roundGeom(p, p, r, obstacle_geoms_[obstacle][0], mesh, m, &d)) *out = d;
  return out->distance_mm;
}

bool OdeWorld::axisSearch(const Vec3& a, const Vec3& b, double r, int obstacle, bool convex, double m,
                          ShapeDistance* out) {
  // The least distance of the spheres along the axis, p(t) = a + t (b - a):
  // exact sphere distances from ODE, minimised over t. Spheres inflated by
  // m + L reach the obstacle from every t when the capsule is within m.
  // The spheres' inflation bounds the triangles each one touches, so it is
  // kept as small as the bound |f(t) - f(s)| <= |t - s| L allows.
  const double length = (b - a).norm();
  double reach = m + length;
  auto at = [&](double t, ShapeDistance* d) { return sphereAt(a + t * (b - a), r, obstacle, reach, d); };
  double lo = 0.0;
  double hi = 1.0;
  ShapeDistance best;
  if (!convex) {
    // A mesh: the distance along the axis is a minimum of convex functions.
    // Sample it, then refine around the best sample.
    ShapeDistance mid;
    const double f_mid = sphereAt(0.5 * (a + b), r, obstacle, m + 0.5 * length, &mid);
    if (!std::isfinite(f_mid)) return false;
    reach = std::max(f_mid, 0.0) + 0.5 * length + kPad_mm;
    int best_k = 0;
    for (int k = 0; k < kSamples; ++k) {
      ShapeDistance d;
      if (at(double(k) / (kSamples - 1), &d) < best.distance_mm) {
        best = d;
        best_k = k;
      }
    }
    lo = std::max(0.0, double(best_k - 1) / (kSamples - 1));
    hi = std::min(1.0, double(best_k + 1) / (kSamples - 1));
    reach = std::max(best.distance_mm, 0.0) + length / (kSamples - 1) + kPad_mm;
  } else {
    for (double t : {0.0, 1.0}) {  // the minimum may sit at an end, where golden section only converges
      ShapeDistance e;
      if (at(t, &e) < best.distance_mm) best = e;
    }
  }
  // Every evaluation is a true sphere distance: keep the least seen.
  brentMinimise(lo, hi, 1e-9 / std::max(1.0, length), [&](double t) {
    ShapeDistance d;
    const double f = at(t, &d);
    if (f < best.distance_mm) best = d;
    return std::isfinite(f) ? f : 1e300;
  });
  if (!(best.distance_mm < m)) return false;
  *out = best;
  return true;
}

bool OdeWorld::insideMesh(const Vec3& p_W, int obstacle) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const Vec3 p_M = o.X_OW * p_W;
  if ((p_M.array() < o.mesh->boxMin().array()).any() || (p_M.array() > o.mesh->boxMax().array()).any()) return false;
  // Parity of the crossings of three oblique rays; the majority decides (a ray
  // through an edge or a vertex may count a crossing twice).
  static const Vec3 kDirs[3] = {Vec3(0.5773, 0.6234, 0.5274).normalized(), Vec3(-0.4142, 0.2718, -0.8689).normalized(),
                                Vec3(0.1234, -0.9123, 0.3910).normalized()};
  const double length = (p_M - 0.5 * (o.mesh->boxMin() + o.mesh->boxMax())).norm() + o.mesh->diagonal() + 1.0;
  int odd = 0;
  dContactGeom contacts[kMaxContacts];
  for (const Vec3& dir_M : kDirs) {
    const Vec3 dir = o.X_WO.linear() * dir_M;
    dGeomRaySetLength(ray_, length);
    dGeomRaySet(ray_, p_W.x(), p_W.y(), p_W.z(), dir.x(), dir.y(), dir.z());
    int count = 0;
    {
      std::lock_guard<std::mutex> lock(meshLock());
      count = dCollide(ray_, obstacle_geoms_[obstacle][1], kMaxContacts, contacts, sizeof(dContactGeom));
    }
    // Crossings at the same distance along the ray are one crossing.
    std::vector<double> t;
    for (int i = 0; i < count; ++i) t.push_back(contacts[i].depth);
    std::sort(t.begin(), t.end());
    int crossings = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i == 0 || t[i] - t[i - 1] > 1e-9) ++crossings;
    }
    odd += crossings % 2;
  }
  return odd >= 2;
}

void OdeWorld::interiorEnds(std::initializer_list<Vec3> ends, double r, int obstacle, ShapeDistance* best,
                            bool* found) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  for (const Vec3& p : ends) {
    if (!insideMesh(p, obstacle)) continue;
    // The distance from p to the surface: a sphere grown until it touches.
    ShapeDistance s;
    bool hit = false;
    for (double rho = kPad_mm; !hit && rho < 4.0 * o.mesh->diagonal() + 4.0 * kPad_mm; rho *= kGrowth) {
      hit = roundGeom(p, p, 0.0, obstacle_geoms_[obstacle][0], true, rho, &s);
    }
    if (!hit) continue;
    const double dist = std::max(s.distance_mm, 0.0);
    // s.normal_W points away from the surface, into the solid.
    ShapeDistance d;
    d.distance_mm = -(dist + r);
    d.normal_W = -s.normal_W;
    d.p_W_obstacle = p + dist * d.normal_W;
    d.p_W_shape = p - r * d.normal_W;
    if (!*found || d.distance_mm < best->distance_mm) {
      *best = d;
      *found = true;
    }
  }
}

bool OdeWorld::roundObstacle(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out) {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const bool segment = (b - a).norm() > 0.0;
  const bool mesh = o.type == ShapeType::kMesh;
  bool found = false;
  ShapeDistance best;
  if (!segment || o.type == ShapeType::kSphere || o.type == ShapeType::kCapsule) {
    // ODE's closed forms (sphere against anything, capsule against sphere and capsule).
    found = std::isfinite(sphereOrCapsule(a, b, r, obstacle, m, &best));
  } else if (o.type == ShapeType::kBox) {
    // ODE's capsule-box is exact when separated; overlapping, its depth is
    // that of one axis point, not the deepest.
    found = roundGeom(a, b, r, obstacle_geoms_[obstacle][0], false, m, &best);
    if (found && best.distance_mm <= 0.0) found = axisSearch(a, b, r, obstacle, true, m, &best);
  } else {
    // Cylinders (no capsule-cylinder collider in ODE without libccd) and
    // meshes (ODE's capsule-trimesh depths are approximate).
    found = axisSearch(a, b, r, obstacle, !mesh, m, &best);
  }
  if (mesh && model_->solid_meshes && o.mesh->closed()) interiorEnds({a, b}, r, obstacle, &best, &found);
  if (found) *out = best;
  return found;
}

double OdeWorld::sphereOrCapsule(const Vec3& a, const Vec3& b, double r, int obstacle, double m, ShapeDistance* out) {
  const bool mesh = model_->obstacles[obstacle].type == ShapeType::kMesh;
  out->distance_mm = std::numeric_limits<double>::infinity();
  ShapeDistance d;
  if (roundGeom(a, b, r, obstacle_geoms_[obstacle][0], mesh, m, &d)) *out = d;
  return out->distance_mm;
}

bool OdeWorld::boxTarget(const Probe& probe, dGeomID target, bool mesh, double m, ShapeDistance* out) {
  // The box grown by a ball of radius m: the union of the box grown by m
  // along each axis and the twelve edges inflated by m.
  bool found = false;
  for (int k = 0; k < 3; ++k) {
    Vec3 size = 2.0 * probe.half_mm;
    size[k] += 2.0 * m;
    dGeomBoxSetLengths(grown_boxes_[k], size.x(), size.y(), size.z());
    setPose(grown_boxes_[k], probe.X_WS);
    Contact c;
    if (!deepest(grown_boxes_[k], target, mesh, &c)) continue;
    const double d = m - c.depth;
    if (!(d < m) || (found && d >= out->distance_mm)) continue;
    out->distance_mm = d;
    out->normal_W = c.n;
    out->p_W_obstacle = c.pos;
    out->p_W_shape = c.pos + d * c.n;
    found = true;
  }
  return found;
}

bool OdeWorld::probeObstacle(const Probe& probe, int obstacle, double m, ShapeDistance* out) {
  if (!probe.box) return roundObstacle(probe.a, probe.b, probe.radius_mm, obstacle, m, out);
  const ObstacleModel& o = model_->obstacles[obstacle];
  bool found = false;
  ShapeDistance best;
  found = boxTarget(probe, obstacle_geoms_[obstacle][0], o.type == ShapeType::kMesh, m, &best);
  for (const auto& [e0, e1] : boxEdges(probe.half_mm)) {
    ShapeDistance d;
    if (roundObstacle(probe.X_WS * e0, probe.X_WS * e1, 0.0, obstacle, m, &d) &&
        (!found || d.distance_mm < best.distance_mm)) {
      best = d;
      found = true;
    }
  }
  if (found) *out = best;
  return found;
}

bool OdeWorld::nearestObstacle(const Probe& probe, double limit, ShapeDistance* out) {
  if (model_->obstacles.empty()) return false;
  const bool bounded = std::isfinite(limit);
  double m = bounded ? std::max(limit, 0.0) + kPad_mm : model_->margin_mm;
  const double cap = bounded ? m : upperBound(probe) + kPad_mm;
  m = std::min(m, cap);
  for (;;) {
    bool found = false;
    ShapeDistance best;
    for (int o : candidates(probe, m)) {
      ShapeDistance d;
      if (probeObstacle(probe, o, m, &d) && (!found || d.distance_mm < best.distance_mm)) {
        best = d;
        best.obstacle = o;
        found = true;
      }
    }
    if (found) {
      if (best.distance_mm > limit) return false;
      *out = best;
      return true;
    }
    if (m >= cap) return false;
    m = std::min(m * kGrowth, cap);
  }
}

void OdeWorld::bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) {
  OdeThread::ensure();
  out.clear();
  const int n = static_cast<int>(model_->shapes.size());
  auto one = [&](int shape) {
    if (shape < 0 || shape >= n) throw std::out_of_range("ode: body shape index " + std::to_string(shape));
    ShapeDistance d;
    if (nearestObstacle(body_[shape], query.max_distance_mm, &d)) {
      d.shape = shape;
      out.push_back(d);
    }
  };
  if (query.all) {
    for (int i = 0; i < n; ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
}

ShapeDistance OdeWorld::minBodyDistance(const DistanceQuery& query) {
  OdeThread::ensure();
  ShapeDistance best;
  const int n = static_cast<int>(model_->shapes.size());
  auto one = [&](int shape) {
    if (shape < 0 || shape >= n) throw std::out_of_range("ode: body shape index " + std::to_string(shape));
    // Only obstacles nearer than the best so far matter.
    const double limit = std::min(query.max_distance_mm, best.distance_mm);
    ShapeDistance d;
    if (nearestObstacle(body_[shape], limit, &d) && d.distance_mm < best.distance_mm) {
      best = d;
      best.shape = shape;
    }
  };
  if (query.all) {
    for (int i = 0; i < n; ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
  return best;
}

void OdeWorld::selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) {
  OdeThread::ensure();
  out.clear();
  for (const auto& [i, j] : model_->self_pairs) {
    const Probe& pi = body_[i];
    const Probe& pj = body_[j];
    auto reach = [](const Probe& p) { return p.box ? p.half_mm.norm() : 0.5 * (p.b - p.a).norm() + p.radius_mm; };
    auto centre = [](const Probe& p) { return Vec3(0.5 * (p.a + p.b)); };
    const double centres = (centre(pi) - centre(pj)).norm();
    if (centres - reach(pi) - reach(pj) > max_distance_mm) continue;
    // The centres lie in both shapes, so their distance bounds the answer.
    const double m = std::min(std::isfinite(max_distance_mm) ? std::max(max_distance_mm, 0.0) : centres, centres) + kPad_mm;
    ShapeDistance d;
    bool found = false;
    if (!pi.box) {
      found = roundGeom(pi.a, pi.b, pi.radius_mm, body_geoms_[j], false, m, &d);
    } else if (!pj.box) {
      found = roundGeom(pj.a, pj.b, pj.radius_mm, body_geoms_[i], false, m, &d);
      if (found) {
        std::swap(d.p_W_shape, d.p_W_obstacle);
        d.normal_W = -d.normal_W;
      }
    } else {
      found = boxTarget(pi, body_geoms_[j], false, m, &d);
      for (const auto& [e0, e1] : boxEdges(pi.half_mm)) {
        ShapeDistance e;
        if (roundGeom(pi.X_WS * e0, pi.X_WS * e1, 0.0, body_geoms_[j], false, m, &e) &&
            (!found || e.distance_mm < d.distance_mm)) {
          d = e;
          found = true;
        }
      }
    }
    if (!found || d.distance_mm > max_distance_mm) continue;
    d.shape = i;
    d.obstacle = j;
    out.push_back(d);
  }
}

bool OdeWorld::pointInPrimitive(const Vec3& p_W, int obstacle) const {
  const ObstacleModel& o = model_->obstacles[obstacle];
  const dGeomID g = obstacle_geoms_[obstacle][0];
  switch (o.type) {
    case ShapeType::kBox: {
      // dGeomBoxPointDepth returns -(distance to the far face) just outside a face: useless for touching.
      const Vec3 p = o.X_OW * p_W;
      return (p.cwiseAbs().array() <= 0.5 * o.size_mm.array() + kTouch_mm).all();
    }
    case ShapeType::kSphere: return dGeomSpherePointDepth(g, p_W.x(), p_W.y(), p_W.z()) >= -kTouch_mm;
    case ShapeType::kCapsule: return dGeomCapsulePointDepth(g, p_W.x(), p_W.y(), p_W.z()) >= -kTouch_mm;
    case ShapeType::kCylinder: {
      // ODE 0.16 has no cylinder point depth.
      const Vec3 p = o.X_OW * p_W;
      return std::hypot(p.x(), p.y()) <= o.radius_mm + kTouch_mm && std::abs(p.z()) <= 0.5 * o.length_mm + kTouch_mm;
    }
    case ShapeType::kMesh: break;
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

bool OdeWorld::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  OdeThread::ensure();
  if (!a_W.allFinite() || !b_W.allFinite()) throw std::invalid_argument("ode: segmentHits: an end is not finite");
  Probe probe;
  probe.a = a_W;
  probe.b = b_W;
  for (int o : candidates(probe, kPad_mm)) {
    const ObstacleModel& ob = model_->obstacles[o];
    if (ob.type != ShapeType::kMesh) {
      if (pointInPrimitive(a_W, o) || pointInPrimitive(b_W, o) || rayHits(a_W, b_W, obstacle_geoms_[o][0], false)) {
        return true;
      }
      continue;
    }
    if (rayHits(a_W, b_W, obstacle_geoms_[o][1], true)) return true;
    for (const Vec3& p : {a_W, b_W}) {
      ShapeDistance d;
      if (roundGeom(p, p, 0.0, obstacle_geoms_[o][0], true, kTouch_mm, &d)) return true;
    }
    if (model_->solid_meshes && ob.mesh->closed() && insideMesh(a_W, o)) return true;
  }
  return false;
}

double OdeWorld::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  OdeThread::ensure();
  if (!center_W.allFinite() || !(radius_mm >= 0.0) || !std::isfinite(radius_mm)) {
    throw std::invalid_argument("ode: sphereDistance: the centre must be finite and the radius not negative");
  }
  Probe probe;
  probe.a = probe.b = center_W;
  probe.radius_mm = radius_mm;
  ShapeDistance d;
  const bool found = nearestObstacle(probe, std::numeric_limits<double>::infinity(), &d);
  if (obstacle) *obstacle = found ? d.obstacle : -1;
  return found ? d.distance_mm : std::numeric_limits<double>::infinity();
}

bool OdeWorld::sphereFree(const Eigen::Vector3d& center_W, double radius_mm) {
  OdeThread::ensure();
  if (!center_W.allFinite() || !(radius_mm >= 0.0) || !std::isfinite(radius_mm)) {
    throw std::invalid_argument("ode: sphereFree: the centre must be finite and the radius not negative");
  }
  Probe probe;
  probe.a = probe.b = center_W;
  probe.radius_mm = radius_mm;
  ShapeDistance d;
  return !nearestObstacle(probe, 0.0, &d);
}

}  // namespace narrowgap::ode_backend
