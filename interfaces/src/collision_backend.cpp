#include "narrowgap/collision_backend.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace narrowgap {
namespace {

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
bool positiveFinite(const Eigen::Vector3d& v) { return v.allFinite() && (v.array() > 0.0).all(); }

std::string describe(const char* what, std::size_t index, const std::string& name) {
  return std::string(what) + " " + std::to_string(index) + (name.empty() ? "" : " (" + name + ")");
}

// What is wrong with a mesh, or empty when nothing is.
std::string meshProblem(const TriangleMesh* mesh) {
  if (!mesh) return "mesh has no data";
  if (mesh->vertices_mm.empty() || mesh->triangles.empty()) return "mesh has no triangles";
  const int n = static_cast<int>(mesh->vertices_mm.size());
  for (const auto& t : mesh->triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) return "mesh has a triangle index " + std::to_string(t[k]) + " out of range";
    }
  }
  return {};
}

// What is wrong with an obstacle's shape, or empty when nothing is.
std::string obstacleProblem(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kBox:
      return positiveFinite(shape.size_mm) ? "" : "box sizes must be positive";
    case ShapeType::kSphere:
      return positiveFinite(shape.radius_mm) ? "" : "radius must be positive";
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      return positiveFinite(shape.radius_mm) && positiveFinite(shape.length_mm) ? ""
                                                                                : "radius and length must be positive";
    case ShapeType::kMesh:
      return meshProblem(shape.mesh.get());
  }
  return "unknown shape type";
}

// What is wrong with a body shape, or empty when nothing is.
std::string bodyShapeProblem(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kSphere:
      return positiveFinite(shape.radius_mm) ? "" : "radius must be positive";
    case ShapeType::kCapsule:
      return positiveFinite(shape.radius_mm) && shape.length_mm >= 0.0 && std::isfinite(shape.length_mm)
                 ? ""
                 : "capsule radius must be positive, length not negative";
    case ShapeType::kBox:
      return positiveFinite(shape.size_mm) ? "" : "box sizes must be positive";
    default:
      return std::string("body shapes must be spheres, capsules or boxes, got ") + shapeTypeName(shape.type);
  }
}

}  // namespace

void CollisionBackendOptions::read(const PluginOptions& options) {
  broadphase = options.get<bool>("broadphase", broadphase);
  solid_meshes = options.get<bool>("solid_meshes", solid_meshes);
}

CollisionCapabilities CollisionBackendOptions::capabilities(double distance_tolerance_mm,
                                                            double penetration_tolerance_mm) const {
  return {.distance_tolerance_mm = distance_tolerance_mm,
          .penetration_tolerance_mm = penetration_tolerance_mm,
          .meshes = true,
          .self_collision = true,
          .mesh_interior_is_solid = solid_meshes};
}

void CollisionBackend::validate(const CollisionSetup& setup, const std::string& name, bool finite_inputs) {
  const auto fail = [&](const std::string& message) { throw std::invalid_argument(name + ": " + message); };
  if (!setup.scene || !setup.body) fail("the collision setup has no scene or no body");
  for (std::size_t i = 0; i < setup.scene->obstacles.size(); ++i) {
    const Obstacle& obstacle = setup.scene->obstacles[i];
    const std::string what = describe("obstacle", i, obstacle.name);
    if (finite_inputs && !obstacle.X_WO.matrix().allFinite()) fail(what + ": pose is not finite");
    const std::string problem = obstacleProblem(obstacle.shape);
    if (!problem.empty()) fail(what + ": " + problem);
  }
  const auto& shapes = setup.body->shapes;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::string problem = bodyShapeProblem(shapes[i].shape);
    if (!problem.empty()) fail(describe("body shape", i, shapes[i].link_name) + ": " + problem);
  }
  const int n = static_cast<int>(shapes.size());
  for (const auto& [i, j] : setup.body->self_pairs) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
      fail("self pair (" + std::to_string(i) + ", " + std::to_string(j) + ") does not name two body shapes");
    }
  }
}

CollisionBackend::CollisionBackend(CollisionBackendInfo info, const CollisionSetup& setup) {
  validate(setup, info.name, info.finite_inputs);
  auto shared = std::make_shared<Shared>();
  shared->info = std::move(info);
  shared->setup = setup;
  shared->shape_count = static_cast<int>(setup.body->shapes.size());
  shared_ = std::move(shared);
}

CollisionBackend::CollisionBackend(const CollisionBackend& other) : CollisionWorld(), shared_(other.shared_) {}

CollisionCapabilities CollisionBackend::capabilities() const { return shared_->info.capabilities; }

std::unique_ptr<CollisionWorld> CollisionBackend::clone() const { return cloneBackend(); }

void CollisionBackend::setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != static_cast<std::size_t>(shapeCount())) {
    throw std::invalid_argument(name() + ": setBodyPoses got " + std::to_string(X_WS.size()) + " poses for " +
                                std::to_string(shapeCount()) + " shapes");
  }
  if (shared_->info.finite_inputs) {
    for (std::size_t i = 0; i < X_WS.size(); ++i) {
      if (!X_WS[i].matrix().allFinite()) {
        throw std::invalid_argument(name() + ": setBodyPoses: pose " + std::to_string(i) + " is not finite");
      }
    }
  }
  moveBodyShapes(X_WS);
}

void CollisionBackend::checkShapes(const DistanceQuery& query) const {
  if (query.all) return;
  for (int shape : query.shapes) {
    if (shape < 0 || shape >= shapeCount()) {
      throw std::out_of_range(name() + ": body shape index " + std::to_string(shape));
    }
  }
}

void CollisionBackend::bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) {
  out.clear();
  checkShapes(query);
  const auto one = [&](int shape) {
    ShapeDistance d;
    if (nearestObstacle(shape, query.max_distance_mm, &d)) {
      d.shape = shape;
      out.push_back(d);
    }
  };
  if (query.all) {
    for (int i = 0; i < shapeCount(); ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
}

ShapeDistance CollisionBackend::minBodyDistance(const DistanceQuery& query) {
  checkShapes(query);
  ShapeDistance best;
  const auto one = [&](int shape) {
    // Only obstacles nearer than the best so far matter. The limit stays at 0
    // or above: searches bounded by a separation (a broad phase of boxes,
    // an inflated margin) bound overlaps only by 0.
    const double limit = std::min(query.max_distance_mm, std::max(best.distance_mm, 0.0));
    ShapeDistance d;
    if (nearestObstacle(shape, limit, &d) && d.distance_mm < best.distance_mm) {
      best = d;
      best.shape = shape;
    }
  };
  if (query.all) {
    for (int i = 0; i < shapeCount(); ++i) one(i);
  } else {
    for (int i : query.shapes) one(i);
  }
  return best;
}

void CollisionBackend::selfPairCandidates(double, std::vector<int>& pairs) {
  pairs.resize(body().self_pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) pairs[p] = static_cast<int>(p);
}

void CollisionBackend::selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) {
  out.clear();
  pairs_.clear();
  selfPairCandidates(max_distance_mm, pairs_);
  const auto& self_pairs = body().self_pairs;
  for (int pair : pairs_) {
    ShapeDistance d;
    if (!selfPairDistance(pair, max_distance_mm, &d) || d.distance_mm > max_distance_mm) continue;
    d.shape = self_pairs[pair].first;
    d.obstacle = self_pairs[pair].second;
    out.push_back(d);
  }
}

void CollisionBackend::checkPoint(const char* method, const Eigen::Vector3d& p_W) const {
  if (shared_->info.finite_inputs && !p_W.allFinite()) {
    throw std::invalid_argument(name() + ": " + method + ": an end is not finite");
  }
}

void CollisionBackend::checkSphere(const char* method, const Eigen::Vector3d& center_W, double radius_mm) const {
  if (shared_->info.finite_inputs && (!center_W.allFinite() || !(radius_mm >= 0.0) || !std::isfinite(radius_mm))) {
    throw std::invalid_argument(name() + ": " + method + ": the centre must be finite and the radius not negative");
  }
}

bool CollisionBackend::segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  checkPoint("segmentHits", a_W);
  checkPoint("segmentHits", b_W);
  return segmentTouches(a_W, b_W);
}

double CollisionBackend::sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) {
  checkSphere("sphereDistance", center_W, radius_mm);
  const ShapeDistance d = sphereNearest(center_W, radius_mm);
  if (obstacle) *obstacle = d.obstacle;
  return d.distance_mm;
}

bool CollisionBackend::sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm) {
  return sphereNearest(center_W, radius_mm).distance_mm > 0.0;
}

bool CollisionBackend::sphereFree(const Eigen::Vector3d& center_W, double radius_mm) {
  checkSphere("sphereFree", center_W, radius_mm);
  return sphereTouchesNothing(center_W, radius_mm);
}

}  // namespace narrowgap
