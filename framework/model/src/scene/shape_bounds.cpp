#include <cmath>

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {

namespace {

Aabb around(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extent) {
  return Aabb{center - half_extent, center + half_extent};
}

}  // namespace

Aabb shapeBounds(const Shape& shape, const Eigen::Isometry3d& X_WS) {
  const Eigen::Matrix3d& R = X_WS.linear();
  const Eigen::Vector3d p = X_WS.translation();
  switch (shape.type) {
    case ShapeType::kBox:
      return around(p, R.cwiseAbs() * (0.5 * shape.size_mm));
    case ShapeType::kSphere:
      return around(p, Eigen::Vector3d::Constant(shape.radius_mm));
    case ShapeType::kCylinder: {
      // A disc of radius r with unit normal a spans r * sqrt(1 - a_i^2) along world axis i.
      const Eigen::Vector3d a = R.col(2);
      const Eigen::Vector3d disc =
          (Eigen::Vector3d::Ones() - a.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt() * shape.radius_mm;
      return around(p, a.cwiseAbs() * (0.5 * shape.length_mm) + disc);
    }
    case ShapeType::kCapsule:
      return around(p, R.col(2).cwiseAbs() * (0.5 * shape.length_mm) + Eigen::Vector3d::Constant(shape.radius_mm));
    case ShapeType::kMesh: {
      if (!shape.mesh || shape.mesh->vertices_mm.empty()) return Aabb{p, p};
      Aabb box{Eigen::Vector3d::Constant(INFINITY), Eigen::Vector3d::Constant(-INFINITY)};
      for (const auto& v : shape.mesh->vertices_mm) {
        const Eigen::Vector3d v_W = X_WS * v;
        box.min_mm = box.min_mm.cwiseMin(v_W);
        box.max_mm = box.max_mm.cwiseMax(v_W);
      }
      return box;
    }
  }
  return Aabb{p, p};
}

}  // namespace narrowgap
