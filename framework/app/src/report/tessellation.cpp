#include "narrowgap/report/tessellation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace narrowgap {
namespace {

using Eigen::Vector3f;

void addVertex(SurfaceMesh& m, const Vector3f& p, const Vector3f& n) {
  m.positions_mm.push_back(p);
  m.normals.push_back(n);
}

void addTriangle(SurfaceMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

SurfaceMesh box(const Eigen::Vector3d& size) {
  SurfaceMesh m;
  const Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = sign;
      // u, v span the face so that u x v = n.
      Vector3f u = Vector3f::Zero(), v = Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = sign;
      const auto first = static_cast<std::uint32_t>(m.positions_mm.size());
      for (auto [a, b] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
        const Vector3f corner = n + a * u + b * v;
        addVertex(m, corner.cwiseProduct(h), n);
      }
      addTriangle(m, first, first + 1, first + 2);
      addTriangle(m, first, first + 2, first + 3);
    }
  }
  return m;
}

// A surface of revolution about z: rings of (radius, z, normal in the r-z plane),
// bottom to top, joined by quads; a ring of radius 0 is a pole.
struct Ring {
  float radius, z, n_r, n_z;
};

SurfaceMesh revolve(const std::vector<Ring>& rings, int segments) {
  SurfaceMesh m;
  const int columns = segments + 1;  // the seam is duplicated
  for (const Ring& ring : rings) {
    for (int i = 0; i < columns; ++i) {
      const double phi = 2.0 * std::numbers::pi * (i % segments) / segments;
      const auto c = static_cast<float>(std::cos(phi)), s = static_cast<float>(std::sin(phi));
      addVertex(m, Vector3f(ring.radius * c, ring.radius * s, ring.z), Vector3f(ring.n_r * c, ring.n_r * s, ring.n_z));
    }
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    for (int i = 0; i < segments; ++i) {
      const auto a = static_cast<std::uint32_t>(r * columns + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(columns), d = c + 1;
      if (rings[r].radius > 0.0f) addTriangle(m, a, b, d);
      if (rings[r + 1].radius > 0.0f) addTriangle(m, a, d, c);
    }
  }
  return m;
}

// Hemispherical caps of radius r centred at z = -half and z = +half, with a
// straight part between them when half > 0 (sphere: half = 0).
std::vector<Ring> capsuleRings(double r, double half, int segments) {
  std::vector<Ring> rings;
  const int quarter = std::max(2, segments / 4);
  for (int k = 0; k <= quarter; ++k) {  // bottom cap, from the pole up to the equator
    const double a = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * k / quarter;
    rings.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(-half + r * std::sin(a)),
                     static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))});
  }
  if (half <= 0.0) rings.pop_back();  // the sphere's equator is the top cap's first ring
  for (int k = 0; k <= quarter; ++k) {
    const double a = 0.5 * std::numbers::pi * k / quarter;
    rings.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(half + r * std::sin(a)),
                     static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))});
  }
  rings.front().radius = rings.back().radius = 0.0f;
  return rings;
}

SurfaceMesh cylinder(double r, double length, int segments) {
  const auto rf = static_cast<float>(r), h = static_cast<float>(0.5 * length);
  SurfaceMesh m = revolve({{rf, -h, 1.0f, 0.0f}, {rf, h, 1.0f, 0.0f}}, segments);
  // Flat end discs with their own vertices.
  for (float sign : {-1.0f, 1.0f}) {
    const auto centre = static_cast<std::uint32_t>(m.positions_mm.size());
    const Vector3f n(0.0f, 0.0f, sign);
    addVertex(m, Vector3f(0.0f, 0.0f, sign * h), n);
    for (int i = 0; i < segments; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / segments;
      addVertex(m, Vector3f(rf * static_cast<float>(std::cos(phi)), rf * static_cast<float>(std::sin(phi)), sign * h),
                n);
    }
    for (int i = 0; i < segments; ++i) {
      const auto a = centre + 1 + static_cast<std::uint32_t>(i);
      const auto b = centre + 1 + static_cast<std::uint32_t>((i + 1) % segments);
      if (sign > 0.0f)
        addTriangle(m, centre, a, b);
      else
        addTriangle(m, centre, b, a);
    }
  }
  return m;
}

SurfaceMesh triangleMesh(const TriangleMesh& mesh) {
  SurfaceMesh m;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3f a = mesh.vertices_mm[t[0]].cast<float>(), b = mesh.vertices_mm[t[1]].cast<float>(),
                   c = mesh.vertices_mm[t[2]].cast<float>();
    Vector3f n = (b - a).cross(c - a);
    if (n.norm() <= 0.0f) continue;  // degenerate triangle: nothing to draw
    n.normalize();
    const auto first = static_cast<std::uint32_t>(m.positions_mm.size());
    addVertex(m, a, n);
    addVertex(m, b, n);
    addVertex(m, c, n);
    addTriangle(m, first, first + 1, first + 2);
  }
  return m;
}

}  // namespace

SurfaceMesh tessellate(const Shape& shape, int segments) {
  segments = std::max(6, segments);
  switch (shape.type) {
    case ShapeType::kBox:
      return box(shape.size_mm);
    case ShapeType::kSphere:
      return revolve(capsuleRings(shape.radius_mm, 0.0, segments), segments);
    case ShapeType::kCapsule:
      return revolve(capsuleRings(shape.radius_mm, 0.5 * shape.length_mm, segments), segments);
    case ShapeType::kCylinder:
      return cylinder(shape.radius_mm, shape.length_mm, segments);
    case ShapeType::kMesh:
      return shape.mesh ? triangleMesh(*shape.mesh) : SurfaceMesh{};
  }
  return {};
}

}  // namespace narrowgap
