// Geometry exchanged between the framework and the backends.
//
// Units and frames: lengths in millimetres, angles in radians (degrees exist
// only in study files and results). World frame W is right-handed, z up, the
// floor at z = 0. A pose X_AB maps coordinates in frame B to frame A
// (p_A = X_AB * p_B), following Drake's monogram notation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace narrowgap {

enum class ShapeType { kBox, kSphere, kCylinder, kCapsule, kMesh };

// A triangle surface, vertices in the shape's own frame, already scaled to mm.
// A mesh is a surface, not a solid: backends say in their capabilities how they
// treat a shape wholly inside a closed mesh.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_mm;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices_mm, counter-clockwise outward
  std::string source;                      // file it came from, for messages
};

// A primitive or a mesh in its own frame S. Cylinders and capsules lie along
// the local z axis, centred on the origin. For a capsule, length_mm is the
// distance between the centres of its two end spheres (FCL's convention), so
// its overall extent along z is length_mm + 2 * radius_mm.
struct Shape {
  ShapeType type = ShapeType::kSphere;
  double radius_mm = 0.0;                             // sphere, cylinder, capsule
  double length_mm = 0.0;                             // cylinder, capsule
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();  // box: full edge lengths
  std::shared_ptr<const TriangleMesh> mesh;           // mesh only

  static Shape box(const Eigen::Vector3d& size_mm);
  static Shape sphere(double radius_mm);
  static Shape cylinder(double radius_mm, double length_mm);
  static Shape capsule(double radius_mm, double length_mm);
  static Shape triangleMesh(std::shared_ptr<const TriangleMesh> mesh);
};

inline Shape Shape::box(const Eigen::Vector3d& size_mm) {
  Shape s;
  s.type = ShapeType::kBox;
  s.size_mm = size_mm;
  return s;
}
inline Shape Shape::sphere(double radius_mm) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius_mm = radius_mm;
  return s;
}
inline Shape Shape::cylinder(double radius_mm, double length_mm) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.radius_mm = radius_mm;
  s.length_mm = length_mm;
  return s;
}
inline Shape Shape::capsule(double radius_mm, double length_mm) {
  Shape s;
  s.type = ShapeType::kCapsule;
  s.radius_mm = radius_mm;
  s.length_mm = length_mm;
  return s;
}
inline Shape Shape::triangleMesh(std::shared_ptr<const TriangleMesh> mesh) {
  Shape s;
  s.type = ShapeType::kMesh;
  s.mesh = std::move(mesh);
  return s;
}

inline const char* shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kCapsule:
      return "capsule";
    case ShapeType::kMesh:
      return "mesh";
  }
  return "unknown";
}

// Axis-aligned box in world coordinates, mm.
struct Aabb {
  Eigen::Vector3d min_mm = Eigen::Vector3d::Constant(0.0);
  Eigen::Vector3d max_mm = Eigen::Vector3d::Constant(0.0);
  bool contains(const Eigen::Vector3d& p_W) const {
    return (p_W.array() >= min_mm.array()).all() && (p_W.array() <= max_mm.array()).all();
  }
};

// One obstacle of the product assembly, placed in the world.
struct Obstacle {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

// The static scene: every obstacle, and a box enclosing the region where the
// sphere planner may search (the framework computes it from the obstacles,
// the manikin and the task points, with a margin).
struct SceneGeometry {
  std::vector<Obstacle> obstacles;
  Aabb workspace;
};

// One collision shape of the manikin, rigidly attached to a link L.
struct BodyShape {
  std::string link_name;
  int link = -1;  // link index in the manikin model
  Shape shape;    // sphere, capsule or box
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
};

// The manikin's collision model as the collision backends see it: shapes, and
// the pairs of shapes (indices into shapes, first < second) that self-collision
// queries test (shapes on non-adjacent links).
struct BodyGeometry {
  std::vector<BodyShape> shapes;
  std::vector<std::pair<int, int>> self_pairs;
};

}  // namespace narrowgap
