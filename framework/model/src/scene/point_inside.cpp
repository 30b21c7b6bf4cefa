#include "narrowgap/scene/point_inside.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {

namespace {

// Möller-Trumbore: does the ray o + t d, t > 0, cross triangle (a, b, c)?
bool rayHitsTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14 * e1.norm() * e2.norm()) return false;  // ray parallel to the triangle
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = inv * s.dot(h);
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = inv * d.dot(q);
  if (v < 0.0 || u + v > 1.0) return false;
  return inv * e2.dot(q) > 0.0;
}

bool insideMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p_S) {
  // Directions away from the axes and from each other, so that a ray through
  // an edge or a vertex of a regular mesh is unlikely; the majority of three
  // parities outvotes one ray that does.
  static const std::array<Eigen::Vector3d, 3> kDirections = {Eigen::Vector3d(0.5773, 0.5783, 0.5763).normalized(),
                                                             Eigen::Vector3d(-0.3141, 0.8126, 0.4911).normalized(),
                                                             Eigen::Vector3d(0.7071, -0.2879, -0.6459).normalized()};
  int inside_votes = 0;
  for (const auto& d : kDirections) {
    int crossings = 0;
    for (const auto& t : mesh.triangles) {
      if (rayHitsTriangle(p_S, d, mesh.vertices_mm[t[0]], mesh.vertices_mm[t[1]], mesh.vertices_mm[t[2]])) ++crossings;
    }
    if (crossings % 2 == 1) ++inside_votes;
  }
  return inside_votes >= 2;
}

}  // namespace

bool pointInsideShape(const Shape& shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& p_W) {
  if (!shapeBounds(shape, X_WS).contains(p_W)) return false;
  const Eigen::Vector3d p_S = X_WS.inverse() * p_W;
  switch (shape.type) {
    case ShapeType::kBox:
      return (p_S.cwiseAbs().array() <= 0.5 * shape.size_mm.array()).all();
    case ShapeType::kSphere:
      return p_S.norm() <= shape.radius_mm;
    case ShapeType::kCylinder:
      return std::abs(p_S.z()) <= 0.5 * shape.length_mm && std::hypot(p_S.x(), p_S.y()) <= shape.radius_mm;
    case ShapeType::kCapsule: {
      const double z = std::clamp(p_S.z(), -0.5 * shape.length_mm, 0.5 * shape.length_mm);
      return (p_S - Eigen::Vector3d(0.0, 0.0, z)).norm() <= shape.radius_mm;
    }
    case ShapeType::kMesh:
      return shape.mesh && insideMesh(*shape.mesh, p_S);
  }
  return false;
}

std::optional<std::size_t> obstacleContaining(const SceneGeometry& scene, const Eigen::Vector3d& p_W) {
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (pointInsideShape(scene.obstacles[i].shape, scene.obstacles[i].X_WO, p_W)) return i;
  }
  return std::nullopt;
}

}  // namespace narrowgap
