#include "fcl_world.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace narrowgap::fcl_backend {
namespace {

constexpr double kTouch_mm = 1e-9;  // shapes this close count as touching

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

Vec3 anyPerpendicular(const Vec3& v) {
  const Vec3 helper = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 p = v.cross(helper);
  const double n = p.norm();
  return n > 0.0 ? Vec3(p / n) : Vec3(Vec3::UnitZ());
}

// A direction to separate two axes that meet: across both, else across one.
Vec3 separatingDirection(const Vec3& a1, const Vec3& b1, const Vec3& a2, const Vec3& b2) {
  const Vec3 d1 = b1 - a1;
  const Vec3 d2 = b2 - a2;
  const Vec3 c = d1.cross(d2);
  if (c.norm() > 1e-12 * (d1.norm() * d2.norm() + 1e-300)) return c.normalized();
  if (d1.squaredNorm() > 0.0) return anyPerpendicular(d1);
  if (d2.squaredNorm() > 0.0) return anyPerpendicular(d2);
  return Vec3::UnitZ();
}

// The same pair seen from the other shape.
ShapeDistance flipped(const ShapeDistance& d) {
  ShapeDistance f = d;
  std::swap(f.p_W_shape, f.p_W_obstacle);
  f.normal_W = -d.normal_W;
  return f;
}

// Distance from an axis (segment [a, b], radius r) to what has signed
// distance phi at p_axis with surface point q and outward direction n there.
ShapeDistance fromAxis(double phi, const Vec3& p_axis, const Vec3& q, const Vec3& n, double r) {
  ShapeDistance d;
  d.distance_mm = phi - r;
  d.p_W_shape = p_axis - r * n;
  d.p_W_obstacle = q;
  d.normal_W = n;
  return d;
}

ShapeDistance axisVsAxis(const Vec3& a1, const Vec3& b1, double r1, const Vec3& a2, const Vec3& b2, double r2) {
  const SegmentClosestPoints sp = closestPointsOfSegments(a1, b1, a2, b2);
  const Vec3 diff = sp.on_a - sp.on_b;
  const double d = diff.norm();
  const Vec3 n = d > 0.0 ? Vec3(diff / d) : separatingDirection(a1, b1, a2, b2);
  return fromAxis(d - r2, sp.on_a, sp.on_b + r2 * n, n, r1);
}

// Axis against a solid convex primitive given by its signed distance in its
// frame P: phi alone for the search, sdf with the closest point at its end.
template <typename Phi, typename Sdf>
ShapeDistance axisVsConvex(const Vec3& a, const Vec3& b, double r, const Eigen::Isometry3d& X_WP, const Phi& phi,
                           const Sdf& sdf) {
  const Eigen::Isometry3d X_PW = X_WP.inverse();
  const Vec3 a_P = X_PW * a;
  const Vec3 b_P = X_PW * b;
  const double t = a_P == b_P ? 0.0 : minimizeAlongSegment(a_P, b_P, phi);
  const Vec3 p_P = a_P + t * (b_P - a_P);
  const SurfacePoint s = sdf(p_P);
  return fromAxis(s.phi, X_WP * p_P, X_WP * s.q, X_WP.linear() * s.n, r);
}

ShapeDistance axisVsBox(const Vec3& a, const Vec3& b, double r, const Eigen::Isometry3d& X_WB, const Vec3& half) {
  return axisVsConvex(
      a, b, r, X_WB, [&](const Vec3& p) { return boxPhi(p, half); }, [&](const Vec3& p) { return boxSdf(p, half); });
}

ShapeDistance axisVsCylinder(const Vec3& a, const Vec3& b, double r, const ObstacleModel& ob) {
  return axisVsConvex(
      a, b, r, ob.X_WO, [&](const Vec3& p) { return cylinderPhi(p, ob.radius_mm, ob.half_length_mm); },
      [&](const Vec3& p) { return cylinderSdf(p, ob.radius_mm, ob.half_length_mm); });
}

// A lower bound of the distance from axis [a, b] (radius r) to a box or a
// cylinder obstacle, a few operations against the search's forty: the box
// against the segment's bounding box in the box's frame; the cylinder as the
// capsule around it. Exact where the closest point lies on a box face or on
// the cylinder's side, which is where most near misses are. Callers skip the
// search when the bound exceeds their limit by more than kBoundSlack_mm, so
// that rounding in the bound never drops a pair at the limit.
constexpr double kBoundSlack_mm = 1e-9;
double convexLowerBound(const Vec3& a, const Vec3& b, double r, const ObstacleModel& ob) {
  if (ob.type == ShapeType::kBox) {
    const Vec3 a_O = ob.X_OW * a;
    const Vec3 b_O = ob.X_OW * b;
    const Vec3 gap = (a_O.cwiseMin(b_O) - ob.half_mm).cwiseMax(-ob.half_mm - a_O.cwiseMax(b_O)).cwiseMax(0.0);
    return gap.norm() - r;
  }
  return std::sqrt(closestPointsOfSegments(a, b, ob.p_W_a, ob.p_W_b).distance_sq) - ob.radius_mm - r;
}

bool segmentHitsBox(const Vec3& a, const Vec3& b, const Vec3& half) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    const double h = half[k] + kTouch_mm;
    if (std::abs(d[k]) < 1e-300) {
      if (std::abs(a[k]) > h) return false;
      continue;
    }
    double ta = (-h - a[k]) / d[k];
    double tb = (h - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The index of the unordered shape pair {a, b} in WorldModel::pair_begin, n shapes.
std::size_t shapePairKey(int a, int b, std::size_t n) {
  return static_cast<std::size_t>(std::min(a, b)) * n + static_cast<std::size_t>(std::max(a, b));
}

Aabb boxAround(const Vec3& a, const Vec3& b, double r) {
  Aabb box;
  box.min_mm = a.cwiseMin(b).array() - r;
  box.max_mm = a.cwiseMax(b).array() + r;
  return box;
}

Aabb orientedBoxAabb(const Eigen::Isometry3d& X_WB, const Vec3& half) {
  const Vec3 extent = X_WB.linear().cwiseAbs() * half;
  Aabb box;
  box.min_mm = X_WB.translation() - extent;
  box.max_mm = X_WB.translation() + extent;
  return box;
}

fcl::Transform3d toFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = X.linear();
  tf.translation() = X.translation();
  return tf;
}

std::string describe(const char* what, std::size_t index, const std::string& name) {
  return std::string(what) + " " + std::to_string(index) + (name.empty() ? "" : " (" + name + ")");
}

}  // namespace

FclWorld::FclWorld(const CollisionSetup& setup, const PluginOptions& options) {
  auto model = std::make_shared<WorldModel>();
  model->broadphase = options.get<bool>("broadphase", true);
  model->solid_meshes = options.get<bool>("solid_meshes", true);
  options.rejectUnknown({"broadphase", "solid_meshes"});
  if (!setup.scene || !setup.body) throw std::invalid_argument("fcl: the collision setup has no scene or no body");

  std::map<const TriangleMesh*, std::shared_ptr<const MeshObstacle>> meshes;  // shared meshes built once
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < setup.scene->obstacles.size(); ++i) {
    const Obstacle& obstacle = setup.scene->obstacles[i];
    const Shape& shape = obstacle.shape;
    ObstacleModel m;
    m.type = shape.type;
    m.X_WO = obstacle.X_WO;
    m.X_OW = obstacle.X_WO.inverse();
    const std::string what = describe("obstacle", i, obstacle.name);
    const Vec3 axis = m.X_WO.linear().col(2);
    switch (shape.type) {
      case ShapeType::kBox:
        if (!(shape.size_mm.array() > 0.0).all() || !shape.size_mm.allFinite()) {
          throw std::invalid_argument("fcl: " + what + ": box sizes must be positive");
        }
        m.half_mm = 0.5 * shape.size_mm;
        m.geometry = std::make_shared<fcl::Boxd>(shape.size_mm);
        m.box_W = orientedBoxAabb(m.X_WO, m.half_mm);
        break;
      case ShapeType::kSphere:
        if (!positiveFinite(shape.radius_mm)) throw std::invalid_argument("fcl: " + what + ": radius must be positive");
        m.radius_mm = shape.radius_mm;
        m.p_W_a = m.p_W_b = m.X_WO.translation();
        m.geometry = std::make_shared<fcl::Sphered>(shape.radius_mm);
        m.box_W = boxAround(m.p_W_a, m.p_W_b, m.radius_mm);
        break;
      case ShapeType::kCylinder:
      case ShapeType::kCapsule: {
        if (!positiveFinite(shape.radius_mm) || !positiveFinite(shape.length_mm)) {
          throw std::invalid_argument("fcl: " + what + ": radius and length must be positive");
        }
        m.radius_mm = shape.radius_mm;
        m.half_length_mm = 0.5 * shape.length_mm;
        m.p_W_a = m.X_WO * Vec3(0.0, 0.0, -m.half_length_mm);
        m.p_W_b = m.X_WO * Vec3(0.0, 0.0, m.half_length_mm);
        if (shape.type == ShapeType::kCapsule) {
          m.geometry = std::make_shared<fcl::Capsuled>(shape.radius_mm, shape.length_mm);
          m.box_W = boxAround(m.p_W_a, m.p_W_b, m.radius_mm);
        } else {
          m.geometry = std::make_shared<fcl::Cylinderd>(shape.radius_mm, shape.length_mm);
          // A disc of radius r across the axis reaches r * sqrt(1 - axis_k^2) along world axis k.
          const Vec3 reach = m.radius_mm * (Vec3::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
          m.box_W.min_mm = m.p_W_a.cwiseMin(m.p_W_b) - reach;
          m.box_W.max_mm = m.p_W_a.cwiseMax(m.p_W_b) + reach;
        }
        break;
      }
      case ShapeType::kMesh: {
        if (!shape.mesh) throw std::invalid_argument("fcl: " + what + ": mesh has no data");
        auto& shared = meshes[shape.mesh.get()];
        if (!shared) shared = std::make_shared<MeshObstacle>(*shape.mesh);
        m.mesh = shared;
        m.geometry = shared->model();
        m.box_W.min_mm = m.box_W.max_mm = m.X_WO * shape.mesh->vertices_mm.front();
        for (const auto& v : shape.mesh->vertices_mm) {
          const Vec3 p = m.X_WO * v;
          m.box_W.min_mm = m.box_W.min_mm.cwiseMin(p);
          m.box_W.max_mm = m.box_W.max_mm.cwiseMax(p);
        }
        break;
      }
    }
    boxes.push_back(m.box_W);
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
        if (!positiveFinite(shape.radius_mm)) throw std::invalid_argument("fcl: " + what + ": radius must be positive");
        m.radius_mm = shape.radius_mm;
        m.geometry = std::make_shared<fcl::Sphered>(shape.radius_mm);
        break;
      case ShapeType::kCapsule:
        if (!positiveFinite(shape.radius_mm) || !(shape.length_mm >= 0.0)) {
          throw std::invalid_argument("fcl: " + what + ": capsule radius must be positive, length not negative");
        }
        m.radius_mm = shape.radius_mm;
        m.half_length_mm = 0.5 * shape.length_mm;
        m.geometry = std::make_shared<fcl::Capsuled>(shape.radius_mm, shape.length_mm);
        break;
      case ShapeType::kBox:
        if (!(shape.size_mm.array() > 0.0).all() || !shape.size_mm.allFinite()) {
          throw std::invalid_argument("fcl: " + what + ": box sizes must be positive");
        }
        m.half_mm = 0.5 * shape.size_mm;
        m.geometry = std::make_shared<fcl::Boxd>(shape.size_mm);
        break;
      default:
        throw std::invalid_argument("fcl: " + what + ": body shapes must be spheres, capsules or boxes, got " +
                                    shapeTypeName(shape.type));
    }
    model->shapes.push_back(std::move(m));
  }
  const int n = static_cast<int>(model->shapes.size());
  for (const auto& [i, j] : setup.body->self_pairs) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
      throw std::invalid_argument("fcl: self pair (" + std::to_string(i) + ", " + std::to_string(j) +
                                  ") does not name two body shapes");
    }
  }
  model->self_pairs = setup.body->self_pairs;
  model->pair_begin.assign(static_cast<std::size_t>(n) * n + 1, 0);
  for (const auto& [i, j] : model->self_pairs) ++model->pair_begin[shapePairKey(i, j, n) + 1];
  for (std::size_t k = 1; k < model->pair_begin.size(); ++k) model->pair_begin[k] += model->pair_begin[k - 1];
  model->self_pair_ids.resize(model->self_pairs.size());
  std::vector<int> fill(model->pair_begin.begin(), model->pair_begin.end() - 1);
  for (int p = 0; p < static_cast<int>(model->self_pairs.size()); ++p) {
    const auto& [i, j] = model->self_pairs[p];
    model->self_pair_ids[fill[shapePairKey(i, j, n)]++] = p;
  }
  model->tree = ObstacleTree(boxes);
  model_ = std::move(model);
  makeObjects();
}

FclWorld::FclWorld(std::shared_ptr<const WorldModel> model) : model_(std::move(model)) { makeObjects(); }

void FclWorld::makeObjects() {
  body_.assign(model_->shapes.size(), BodyState{});
  body_objects_.clear();
  for (const auto& s : model_->shapes) body_objects_.push_back(std::make_unique<fcl::CollisionObjectd>(s.geometry));
  body_object_stale_.assign(model_->shapes.size(), 1);
  sweep_order_.resize(model_->shapes.size());
  std::iota(sweep_order_.begin(), sweep_order_.end(), 0);
  obstacle_objects_.clear();
  for (const auto& o : model_->obstacles) {
    obstacle_objects_.push_back(std::make_unique<fcl::CollisionObjectd>(o.geometry, toFcl(o.X_WO)));
  }
  std::vector<Eigen::Isometry3d> identity(model_->shapes.size(), Eigen::Isometry3d::Identity());
  setBodyPoses(identity);
}

CollisionCapabilities FclWorld::capabilities() const {
  CollisionCapabilities c;
  // Measured by the conformance suite: closed forms agree to rounding, GJK
  // (box against box, cylinder or mesh) to 1e-6 mm and below.
  c.distance_tolerance_mm = 1e-6;
  // On the conformance poses (an axis end or a box corner poking in); see the
  // header comment for the cases where the depth is only a lower bound.
  c.penetration_tolerance_mm = 1e-6;
  c.meshes = true;
  c.self_collision = true;
  c.mesh_interior_is_solid = model_->solid_meshes;
  return c;
}

std::unique_ptr<CollisionWorld> FclWorld::clone() const {
  std::unique_ptr<FclWorld> copy(new FclWorld(model_));
  copy->body_ = body_;  // its FCL objects are stale and take these poses on first use
  return copy;
}

fcl::CollisionObjectd& FclWorld::bodyObject(int shape) {
  fcl::CollisionObjectd& object = *body_objects_[shape];
  if (body_object_stale_[shape]) {
    object.setTransform(toFcl(body_[shape].X_WS));
    body_object_stale_[shape] = 0;
  }
  return object;
}

void FclWorld::setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != model_->shapes.size()) {
    throw std::invalid_argument("fcl: setBodyPoses got " + std::to_string(X_WS.size()) + " poses for " +
                                std::to_string(model_->shapes.size()) + " shapes");
  }
  for (std::size_t i = 0; i < X_WS.size(); ++i) {
    const BodyShapeModel& m = model_->shapes[i];
    BodyState& s = body_[i];
    s.X_WS = X_WS[i];
    if (m.type == ShapeType::kBox) {
      s.p_W_a = s.p_W_b = s.X_WS.translation();
      s.box_W = orientedBoxAabb(s.X_WS, m.half_mm);
    } else {
      s.p_W_a = s.X_WS * Vec3(0.0, 0.0, -m.half_length_mm);
      s.p_W_b = s.X_WS * Vec3(0.0, 0.0, m.half_length_mm);
      s.box_W = boxAround(s.p_W_a, s.p_W_b, m.radius_mm);
    }
    body_object_stale_[i] = 1;
  }
  body_boxes_finite_ = std::all_of(body_.begin(), body_.end(), [](const BodyState& s) {
    return s.box_W.min_mm.allFinite() && s.box_W.max_mm.allFinite();
  });
}

template <typename Visit>
void FclWorld::forObstacles(const Aabb& box, double& limit, const Visit& visit) const {
  if (model_->broadphase) {
    model_->tree.visit(box, limit, visit);
    return;
  }
  for (int o = 0; o < static_cast<int>(model_->obstacles.size()); ++o) {
    if (visit(o, limit)) return;
  }
}

bool FclWorld::axisObstacle(const Vec3& a, const Vec3& b, double r, int obstacle, double limit,
                            ShapeDistance* out) const {
  const ObstacleModel& ob = model_->obstacles[obstacle];
  ShapeDistance d;
  switch (ob.type) {
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      d = axisVsAxis(a, b, r, ob.p_W_a, ob.p_W_b, ob.radius_mm);
      break;
    case ShapeType::kBox:
      if (convexLowerBound(a, b, r, ob) > limit + kBoundSlack_mm) return false;
      d = axisVsBox(a, b, r, ob.X_WO, ob.half_mm);
      break;
    case ShapeType::kCylinder:
      if (convexLowerBound(a, b, r, ob) > limit + kBoundSlack_mm) return false;
      d = axisVsCylinder(a, b, r, ob);
      break;
    case ShapeType::kMesh: {
      AxisDistance ad;
      if (!ob.mesh->axisDistance(ob.X_OW * a, ob.X_OW * b, limit + r, model_->solid_meshes, &ad)) return false;
      d = fromAxis(ad.phi, ob.X_WO * ad.p_axis, ob.X_WO * ad.q, ob.X_WO.linear() * ad.n, r);
      break;
    }
  }
  if (d.distance_mm > limit) return false;
  d.obstacle = obstacle;
  *out = d;
  return true;
}

bool FclWorld::fclConvexPair(const fcl::CollisionObjectd& body, const fcl::CollisionObjectd& other,
                             ShapeDistance* out) const {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;  // the signed path can abort (NOTES.md)
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&body, &other, request, result);
  const Vec3 centres = body.getTranslation() - other.getTranslation();
  const Vec3 fallback = centres.norm() > 0.0 ? Vec3(centres.normalized()) : Vec3(Vec3::UnitZ());
  if (result.min_distance > 0.0) {
    out->distance_mm = result.min_distance;
    out->p_W_shape = result.nearest_points[0];
    out->p_W_obstacle = result.nearest_points[1];
    const Vec3 diff = out->p_W_shape - out->p_W_obstacle;
    out->normal_W = diff.norm() > 0.0 ? Vec3(diff.normalized()) : fallback;
    return true;
  }
  fcl::CollisionRequestd request_c(1, true);
  request_c.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result_c;
  fcl::collide(&body, &other, request_c, result_c);
  if (result_c.numContacts() > 0) {
    const auto& contact = result_c.getContact(0);
    const double depth = std::max(0.0, contact.penetration_depth);
    // FCL's contact normal points from the first object to the second; the
    // body separates by moving against it.
    Vec3 n = contact.normal;
    if (!(n.norm() > 0.0)) n = -fallback;
    n.normalize();
    if (contact.o1 != body.collisionGeometry().get()) n = -n;
    out->distance_mm = -depth;
    out->p_W_shape = contact.pos + 0.5 * depth * n;
    out->p_W_obstacle = contact.pos - 0.5 * depth * n;
    out->normal_W = -n;
    return true;
  }
  // Touching: no contact with depth was reported.
  out->distance_mm = 0.0;
  out->p_W_shape = out->p_W_obstacle = result.nearest_points[0];
  out->normal_W = fallback;
  return true;
}

bool FclWorld::boxMesh(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  const BodyState& s = body_[shape];
  const ObstacleModel& ob = model_->obstacles[obstacle];
  // The box's bounding sphere first: FCL's mesh distance has no cut-off.
  const Vec3 c_M = ob.X_OW * s.X_WS.translation();
  const double bound = m.half_mm.norm();
  MeshNearest near;
  const bool near_surface = ob.mesh->nearest(c_M, c_M, limit + bound, &near);
  const bool centre_inside = model_->solid_meshes && ob.mesh->contains(c_M);
  if (!near_surface && !centre_inside) return false;

  if (!centre_inside) {
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    request.enable_signed_distance = false;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    // Mesh first: FCL has no (shape, mesh) entry and would abort.
    fcl::distance(obstacle_objects_[obstacle].get(), &bodyObject(shape), request, result);
    if (result.min_distance > 0.0) {
      if (result.min_distance > limit) return false;
      out->distance_mm = result.min_distance;
      out->p_W_obstacle = result.nearest_points[0];
      out->p_W_shape = result.nearest_points[1];
      const Vec3 diff = out->p_W_shape - out->p_W_obstacle;
      out->normal_W = diff.norm() > 0.0 ? Vec3(diff.normalized()) : ob.X_WO.linear() * ob.mesh->faceNormal(near.triangle);
      out->obstacle = obstacle;
      return true;
    }
  }
  // Overlapping: the deepest box corner inside a solid mesh, or mesh vertex inside the box.
  double best = 0.0;
  const Eigen::Isometry3d X_SW = s.X_WS.inverse();
  out->p_W_shape = out->p_W_obstacle = s.X_WS.translation();
  out->normal_W = Vec3::UnitZ();
  if (near_surface) {
    out->p_W_obstacle = out->p_W_shape = ob.X_WO * near.p_surface;
    out->normal_W = ob.X_WO.linear() * ob.mesh->pseudoNormal(near.triangle, near.p_query);
  }
  if (model_->solid_meshes && ob.mesh->closed()) {
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner_S((k & 1 ? 1 : -1) * m.half_mm.x(), (k & 2 ? 1 : -1) * m.half_mm.y(),
                          (k & 4 ? 1 : -1) * m.half_mm.z());
      const Vec3 corner_W = s.X_WS * corner_S;
      const Vec3 corner_M = ob.X_OW * corner_W;
      if (!ob.mesh->contains(corner_M)) continue;
      MeshNearest n;
      ob.mesh->nearest(corner_M, corner_M, std::numeric_limits<double>::infinity(), &n);
      if (n.distance > best && n.distance > kTouch_mm) {  // corners on the surface are touching, not inside
        best = n.distance;
        out->p_W_shape = corner_W;
        out->p_W_obstacle = ob.X_WO * n.p_surface;
        out->normal_W = ob.X_WO.linear() * (n.p_surface - corner_M).normalized();
      }
    }
  }
  const Eigen::Isometry3d X_SM = X_SW * ob.X_WO;
  for (const auto& v : ob.mesh->vertices()) {
    const SurfacePoint sp = boxSdf(X_SM * v, m.half_mm);
    if (-sp.phi > best && -sp.phi > kTouch_mm) {
      best = -sp.phi;
      out->p_W_obstacle = ob.X_WO * v;
      out->p_W_shape = s.X_WS * sp.q;
      out->normal_W = -(s.X_WS.linear() * sp.n);
    }
  }
  out->distance_mm = -best;
  out->obstacle = obstacle;
  return true;
}

bool FclWorld::boxObstacle(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  const BodyState& s = body_[shape];
  const ObstacleModel& ob = model_->obstacles[obstacle];
  ShapeDistance d;
  switch (ob.type) {
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      d = flipped(axisVsBox(ob.p_W_a, ob.p_W_b, ob.radius_mm, s.X_WS, m.half_mm));
      break;
    case ShapeType::kBox:
    case ShapeType::kCylinder:
      fclConvexPair(bodyObject(shape), *obstacle_objects_[obstacle], &d);
      break;
    case ShapeType::kMesh:
      return boxMesh(shape, obstacle, limit, out);
  }
  if (d.distance_mm > limit) return false;
  d.obstacle = obstacle;
  *out = d;
  return true;
}

bool FclWorld::shapeObstacle(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  if (m.type == ShapeType::kBox) return boxObstacle(shape, obstacle, limit, out);
  const BodyState& s = body_[shape];
  return axisObstacle(s.p_W_a, s.p_W_b, m.radius_mm, obstacle, limit, out);
}

bool FclWorld::nearestObstacle(int shape, double& limit, ShapeDistance* out) {
  bool found = false;
  // Box distances bound only separations from below, so the search limit stays
  // at 0 or above: a deeper overlap elsewhere must still be found.
  forObstacles(body_[shape].box_W, limit, [&](int obstacle, double& lim) {
    ShapeDistance d;
    if (shapeObstacle(shape, obstacle, lim, &d) && (!found || d.distance_mm < out->distance_mm)) {
      *out = d;
      found = true;
      lim = std::max(d.distance_mm, 0.0);
    }
    return false;
  });
  if (found) out->shape = shape;
  return found;
}

void FclWorld::bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) {
  out.clear();
  const int n = static_cast<int>(model_->shapes.size());
  auto one = [&](int shape) {
    if (shape < 0 || shape >= n) throw std::out_of_range("fcl: body shape index " + std::to_string(shape));
    double limit = query.max_distance_mm;
    ShapeDistance d;
    if (nearestObstacle(shape, limit, &d)) out.push_back(d);
  };
  if (query.all) {
    for (int i = 0; i < n; ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
}

ShapeDistance FclWorld::minBodyDistance(const DistanceQuery& query) {
  ShapeDistance best;
  const int n = static_cast<int>(model_->shapes.size());
  auto one = [&](int shape) {
    if (shape < 0 || shape >= n) throw std::out_of_range("fcl: body shape index " + std::to_string(shape));
    // Early culling: only obstacles nearer than the best so far matter.
    double limit = std::min(query.max_distance_mm, std::max(best.distance_mm, 0.0));
    ShapeDistance d;
    if (nearestObstacle(shape, limit, &d) && d.distance_mm < best.distance_mm) best = d;
  };
  if (query.all) {
    for (int i = 0; i < n; ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
  return best;
}

bool FclWorld::selfPair(int pair, double max_distance_mm, ShapeDistance* out) {
  const auto [i, j] = model_->self_pairs[pair];
  const BodyShapeModel& mi = model_->shapes[i];
  const BodyShapeModel& mj = model_->shapes[j];
  const BodyState& si = body_[i];
  const BodyState& sj = body_[j];
  const bool box_i = mi.type == ShapeType::kBox;
  const bool box_j = mj.type == ShapeType::kBox;
  ShapeDistance d;
  if (!box_i && !box_j) {
    d = axisVsAxis(si.p_W_a, si.p_W_b, mi.radius_mm, sj.p_W_a, sj.p_W_b, mj.radius_mm);
  } else if (!box_i) {
    d = axisVsBox(si.p_W_a, si.p_W_b, mi.radius_mm, sj.X_WS, mj.half_mm);
  } else if (!box_j) {
    d = flipped(axisVsBox(sj.p_W_a, sj.p_W_b, mj.radius_mm, si.X_WS, mi.half_mm));
  } else {
    fclConvexPair(bodyObject(i), bodyObject(j), &d);
  }
  if (d.distance_mm > max_distance_mm) return false;
  d.shape = i;
  d.obstacle = j;
  *out = d;
  return true;
}

void FclWorld::selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) {
  out.clear();
  // Boxes apart by more than the bound hold no pair within it; a negative
  // bound keeps only pairs whose boxes overlap.
  const double reach = std::max(max_distance_mm, 0.0);
  near_pairs_.clear();
  if (body_boxes_finite_) {
    // Sweep and prune along the axis the shapes spread most along (z for a
    // standing manikin): the shapes by their boxes' least coordinate
    // (insertion sort from the last call's order, nearly sorted already),
    // each against those that start before its box ends plus the bound. A
    // manikin has hundreds of self pairs, of which a few percent come near.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = -lo;
    for (const BodyState& s : body_) {
      lo = lo.cwiseMin(s.box_W.min_mm);
      hi = hi.cwiseMax(s.box_W.max_mm);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const auto start = [&](int s) { return body_[s].box_W.min_mm[axis]; };
    for (std::size_t a = 1; a < sweep_order_.size(); ++a) {
      const int s = sweep_order_[a];
      std::size_t b = a;
      for (; b > 0 && start(sweep_order_[b - 1]) > start(s); --b) sweep_order_[b] = sweep_order_[b - 1];
      sweep_order_[b] = s;
    }
    const std::size_t n = sweep_order_.size();
    for (std::size_t a = 0; a < n; ++a) {
      const int sa = sweep_order_[a];
      const double end = body_[sa].box_W.max_mm[axis] + reach;
      for (std::size_t b = a + 1; b < n && start(sweep_order_[b]) <= end; ++b) {
        const int sb = sweep_order_[b];
        const std::size_t key = shapePairKey(sa, sb, n);
        const int first = model_->pair_begin[key];
        const int last = model_->pair_begin[key + 1];
        if (first == last || aabbDistanceSq(body_[sa].box_W, body_[sb].box_W) > reach * reach) continue;
        near_pairs_.insert(near_pairs_.end(), model_->self_pair_ids.begin() + first,
                           model_->self_pair_ids.begin() + last);
      }
    }
    // In the order of self_pairs, as documented.
    std::sort(near_pairs_.begin(), near_pairs_.end());
  } else {
    // A non-finite pose, which cannot be sorted: every pair by its boxes.
    for (int p = 0; p < static_cast<int>(model_->self_pairs.size()); ++p) {
      const auto [i, j] = model_->self_pairs[p];
      if (!(aabbDistanceSq(body_[i].box_W, body_[j].box_W) > reach * reach)) near_pairs_.push_back(p);
    }
  }
  for (int pair : near_pairs_) {
    ShapeDistance d;
    if (selfPair(pair, max_distance_mm, &d)) out.push_back(d);
  }
}

bool FclWorld::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  bool hit = false;
  double limit = kTouch_mm;
  forObstacles(boxAround(a_W, b_W, 0.0), limit, [&](int obstacle, double&) {
    const ObstacleModel& ob = model_->obstacles[obstacle];
    switch (ob.type) {
      case ShapeType::kSphere:
      case ShapeType::kCapsule:
        hit = closestPointsOfSegments(a_W, b_W, ob.p_W_a, ob.p_W_b).distance_sq <=
              (ob.radius_mm + kTouch_mm) * (ob.radius_mm + kTouch_mm);
        break;
      case ShapeType::kBox:
        hit = segmentHitsBox(ob.X_OW * a_W, ob.X_OW * b_W, ob.half_mm);
        break;
      case ShapeType::kCylinder:
        hit = convexLowerBound(a_W, b_W, 0.0, ob) <= kTouch_mm + kBoundSlack_mm &&
              axisVsCylinder(a_W, b_W, 0.0, ob).distance_mm <= kTouch_mm;
        break;
      case ShapeType::kMesh: {
        const Vec3 a_M = ob.X_OW * a_W;
        hit = ob.mesh->touches(a_M, ob.X_OW * b_W) || (model_->solid_meshes && ob.mesh->contains(a_M));
        break;
      }
    }
    return hit;
  });
  return hit;
}

double FclWorld::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  double limit = std::numeric_limits<double>::infinity();
  ShapeDistance best;
  forObstacles(boxAround(center_W, center_W, radius_mm), limit, [&](int o, double& lim) {
    ShapeDistance d;
    if (axisObstacle(center_W, center_W, radius_mm, o, lim, &d) && d.distance_mm < best.distance_mm) {
      best = d;
      lim = std::max(d.distance_mm, 0.0);
    }
    return false;
  });
  if (obstacle) *obstacle = best.obstacle;
  return best.distance_mm;
}

bool FclWorld::sphereFree(const Eigen::Vector3d& center_W, double radius_mm) {
  bool touching = false;
  double limit = 0.0;
  forObstacles(boxAround(center_W, center_W, radius_mm), limit, [&](int o, double&) {
    ShapeDistance d;
    touching = axisObstacle(center_W, center_W, radius_mm, o, 0.0, &d);
    return touching;
  });
  return !touching;
}

}  // namespace narrowgap::fcl_backend
