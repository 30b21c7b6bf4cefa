#include "narrowgap/conformance/collision_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace narrowgap::conformance {
namespace {

using Eigen::Vector3d;

void addQuad(TriangleMesh& m, int a, int b, int c, int d) {  // a b c d counter-clockwise seen from outside
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
}

}  // namespace

std::shared_ptr<TriangleMesh> makeBoxMesh(const Vector3d& size_mm, int n) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "conformance box mesh";
  const Vector3d h = 0.5 * size_mm;
  // Each face: a grid of (n + 1)^2 vertices; shared edges get duplicate
  // vertices, welded below so that the mesh is closed.
  auto vertexIndex = [&](const Vector3d& p) {
    for (int i = 0; i < static_cast<int>(mesh->vertices_mm.size()); ++i) {
      if ((mesh->vertices_mm[i] - p).norm() < 1e-9) return i;
    }
    mesh->vertices_mm.push_back(p);
    return static_cast<int>(mesh->vertices_mm.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      std::vector<int> ids((n + 1) * (n + 1));
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Vector3d p;
          p[axis] = side * h[axis];
          p[u] = -h[u] + 2.0 * h[u] * i / n;
          p[v] = -h[v] + 2.0 * h[v] * j / n;
          ids[i * (n + 1) + j] = vertexIndex(p);
        }
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const int a = ids[i * (n + 1) + j];
          const int b = ids[(i + 1) * (n + 1) + j];
          const int c = ids[(i + 1) * (n + 1) + j + 1];
          const int d = ids[i * (n + 1) + j + 1];
          // (u, v, axis) is right-handed: u x v = axis, so a b c d is
          // counter-clockwise seen from +axis.
          if (side > 0) {
            addQuad(*mesh, a, b, c, d);
          } else {
            addQuad(*mesh, a, d, c, b);
          }
        }
      }
    }
  }
  return mesh;
}

std::shared_ptr<TriangleMesh> makeSphereMesh(double radius_mm, int slices, int stacks) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "conformance sphere mesh";
  mesh->vertices_mm.emplace_back(0.0, 0.0, radius_mm);
  for (int i = 1; i < stacks; ++i) {
    const double polar = std::numbers::pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double az = 2.0 * std::numbers::pi * j / slices;
      mesh->vertices_mm.emplace_back(radius_mm * std::sin(polar) * std::cos(az),
                                     radius_mm * std::sin(polar) * std::sin(az), radius_mm * std::cos(polar));
    }
  }
  mesh->vertices_mm.emplace_back(0.0, 0.0, -radius_mm);
  const int south = static_cast<int>(mesh->vertices_mm.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) mesh->triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) addQuad(*mesh, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  }
  for (int j = 0; j < slices; ++j) mesh->triangles.emplace_back(south, ring(stacks - 1, j + 1), ring(stacks - 1, j));
  return mesh;
}

std::shared_ptr<TriangleMesh> makeTorusMesh(double major_mm, double minor_mm, int segments, int sides) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "conformance torus mesh";
  for (int i = 0; i < segments; ++i) {
    const double u = 2.0 * std::numbers::pi * i / segments;
    for (int j = 0; j < sides; ++j) {
      const double v = 2.0 * std::numbers::pi * j / sides;
      const double rho = major_mm + minor_mm * std::cos(v);
      mesh->vertices_mm.emplace_back(rho * std::cos(u), rho * std::sin(u), minor_mm * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return (i % segments) * sides + (j % sides); };
  for (int i = 0; i < segments; ++i) {
    for (int j = 0; j < sides; ++j) addQuad(*mesh, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  }
  return mesh;
}

double pointSegmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double segmentSegmentDistance(const Vector3d& a0, const Vector3d& a1, const Vector3d& b0, const Vector3d& b1) {
  // The minimum lies at an end of one segment or at the interior critical
  // point of the two lines when that falls inside both.
  double best = std::min({pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                          pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
  const Vector3d u = a1 - a0;
  const Vector3d v = b1 - b0;
  const Vector3d w = a0 - b0;
  const double a = u.dot(u);
  const double b = u.dot(v);
  const double c = v.dot(v);
  const double d = u.dot(w);
  const double e = v.dot(w);
  const double den = a * c - b * b;
  if (den > 1e-12 * a * c) {
    const double s = (b * e - c * d) / den;
    const double t = (a * e - b * d) / den;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) best = std::min(best, (a0 + s * u - b0 - t * v).norm());
  }
  return best;
}

double pointTriangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  // Projection into the plane if it falls inside, else the nearest edge.
  const Vector3d n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  if (nn > 0.0) {
    const Vector3d q = p - n * (n.dot(p - a) / nn);
    const bool inside =
        n.dot((b - a).cross(q - a)) >= 0.0 && n.dot((c - b).cross(q - b)) >= 0.0 && n.dot((a - c).cross(q - c)) >= 0.0;
    if (inside) return (p - q).norm();
  }
  return std::min({pointSegmentDistance(p, a, b), pointSegmentDistance(p, b, c), pointSegmentDistance(p, c, a)});
}

double segmentTriangleDistance(const Vector3d& s0, const Vector3d& s1, const Vector3d& a, const Vector3d& b,
                               const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  const double h0 = n.dot(s0 - a);
  const double h1 = n.dot(s1 - a);
  if (h0 * h1 <= 0.0 && h0 != h1) {
    const Vector3d x = s0 + (h0 / (h0 - h1)) * (s1 - s0);
    if (pointTriangleDistance(x, a, b, c) <= 1e-12 * (1.0 + (b - a).norm() + (c - a).norm())) return 0.0;
  }
  return std::min({pointTriangleDistance(s0, a, b, c), pointTriangleDistance(s1, a, b, c),
                   segmentSegmentDistance(s0, s1, a, b), segmentSegmentDistance(s0, s1, b, c),
                   segmentSegmentDistance(s0, s1, c, a)});
}

double segmentMeshDistance(const Vector3d& s0, const Vector3d& s1, const TriangleMesh& mesh,
                           const Eigen::Isometry3d& X_WM) {
  const Eigen::Isometry3d X_MW = X_WM.inverse();
  const Vector3d a = X_MW * s0;
  const Vector3d b = X_MW * s1;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const auto& v = mesh.vertices_mm;
    best = std::min(best, a == b ? pointTriangleDistance(a, v[t[0]], v[t[1]], v[t[2]])
                                 : segmentTriangleDistance(a, b, v[t[0]], v[t[1]], v[t[2]]));
  }
  return best;
}

bool insideConvexMesh(const Vector3d& p_W, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WM) {
  const Vector3d p = X_WM.inverse() * p_W;
  for (const auto& t : mesh.triangles) {
    const auto& v = mesh.vertices_mm;
    const Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.squaredNorm() > 0.0 && n.dot(p - v[t[0]]) >= 0.0) return false;
  }
  return true;
}

double segmentBoxDistance(const Vector3d& s0_W, const Vector3d& s1_W, const Vector3d& size_mm,
                          const Eigen::Isometry3d& X_WB) {
  // Segment against a convex polytope: an end against the solid, or the
  // segment against one of the 12 edges; 0 when it crosses a face.
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  const Vector3d a = X_BW * s0_W;
  const Vector3d b = X_BW * s1_W;
  const Vector3d h = 0.5 * size_mm;
  auto pointBox = [&](const Vector3d& p) { return (p - p.cwiseMax(-h).cwiseMin(h)).norm(); };
  double best = std::min(pointBox(a), pointBox(b));
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = -1; side <= 1; side += 2) {
      const double da = a[axis] - side * h[axis];
      const double db = b[axis] - side * h[axis];
      if (da * db <= 0.0 && da != db) {
        const Vector3d x = a + (da / (da - db)) * (b - a);
        if (pointBox(x) <= 1e-12) return 0.0;
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int su = -1; su <= 1; su += 2) {
      for (int sv = -1; sv <= 1; sv += 2) {
        Vector3d e0;
        e0[axis] = -h[axis];
        e0[u] = su * h[u];
        e0[v] = sv * h[v];
        Vector3d e1 = e0;
        e1[axis] = h[axis];
        best = std::min(best, segmentSegmentDistance(a, b, e0, e1));
      }
    }
  }
  return best;
}

double pointBoxSurfaceDistance(const Vector3d& p_W, const Vector3d& size_mm, const Eigen::Isometry3d& X_WB) {
  const Vector3d p = X_WB.inverse() * p_W;
  const Vector3d h = 0.5 * size_mm;
  const Vector3d d = p.cwiseAbs() - h;
  if ((d.array() > 0.0).any()) return d.cwiseMax(0.0).norm();
  return -d.maxCoeff();
}

WorldAxis worldAxis(const Shape& shape, const Eigen::Isometry3d& X_WS) {
  WorldAxis axis;
  axis.radius_mm = shape.radius_mm;
  const double half = shape.type == ShapeType::kCapsule ? 0.5 * shape.length_mm : 0.0;
  axis.a = X_WS * Vector3d(0.0, 0.0, -half);
  axis.b = X_WS * Vector3d(0.0, 0.0, half);
  return axis;
}

double referenceDistance(const WorldAxis& axis, const Obstacle& obstacle, bool solid_meshes, bool* overlap) {
  const Shape& s = obstacle.shape;
  double d = std::numeric_limits<double>::infinity();
  switch (s.type) {
    case ShapeType::kSphere:
    case ShapeType::kCapsule: {
      const double half = s.type == ShapeType::kCapsule ? 0.5 * s.length_mm : 0.0;
      const Vector3d a = obstacle.X_WO * Vector3d(0.0, 0.0, -half);
      const Vector3d b = obstacle.X_WO * Vector3d(0.0, 0.0, half);
      d = segmentSegmentDistance(axis.a, axis.b, a, b) - s.radius_mm - axis.radius_mm;
      *overlap = d <= 0.0;
      return d;
    }
    case ShapeType::kBox:
      d = segmentBoxDistance(axis.a, axis.b, s.size_mm, obstacle.X_WO) - axis.radius_mm;
      *overlap = d <= 0.0;
      return d;
    case ShapeType::kMesh: {
      d = segmentMeshDistance(axis.a, axis.b, *s.mesh, obstacle.X_WO) - axis.radius_mm;
      *overlap = d <= 0.0 || (solid_meshes && insideConvexMesh(axis.a, *s.mesh, obstacle.X_WO));
      return d;
    }
    case ShapeType::kCylinder:
      break;  // not used in the reference scenes
  }
  *overlap = true;
  return d;
}

std::shared_ptr<BodyGeometry> makeTestBody() {
  // Five chains of eight shapes (forearm-, finger- and palm-sized), the
  // chain's shapes numbered consecutively; self pairs: shapes two or more
  // apart in a chain, and across chains.
  auto body = std::make_shared<BodyGeometry>();
  for (int chain = 0; chain < 5; ++chain) {
    for (int k = 0; k < 8; ++k) {
      BodyShape s;
      s.link = chain * 8 + k;
      s.link_name = "link" + std::to_string(s.link);
      if (k % 3 == 2) {
        s.shape = Shape::sphere(6.0 + k);
      } else {
        s.shape = Shape::capsule(5.0 + 2.0 * chain, 20.0 + 15.0 * k);
      }
      body->shapes.push_back(s);
    }
  }
  const int n = static_cast<int>(body->shapes.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) body->self_pairs.emplace_back(i, j);
  }
  return body;
}

std::vector<Eigen::Isometry3d> randomPoses(const BodyGeometry& body, const Aabb& region, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < body.shapes.size(); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Quaterniond q(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    X.linear() = q.normalized().toRotationMatrix();
    for (int k = 0; k < 3; ++k)
      X.translation()[k] = region.min_mm[k] + unit(rng) * (region.max_mm[k] - region.min_mm[k]);
    poses.push_back(X);
  }
  return poses;
}

std::shared_ptr<SceneGeometry> makeTestScene(int triangles) {
  auto scene = std::make_shared<SceneGeometry>();
  // Two thirds of the triangles in two box meshes, a third in two sphere meshes.
  const int n_box = std::max(1, static_cast<int>(std::sqrt(triangles / 3.0 / 12.0)));
  const int slices = std::max(6, static_cast<int>(std::sqrt(triangles / 6.0)));
  auto box = makeBoxMesh(Vector3d(300.0, 120.0, 80.0), n_box);
  auto ball = makeSphereMesh(60.0, slices, slices / 2 + 1);
  auto place = [](double x, double y, double z, double angle, const Vector3d& axis) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    X.translation() = Vector3d(x, y, z);
    return X;
  };
  scene->obstacles.push_back({"bracket", Shape::triangleMesh(box), place(0.0, 0.0, 0.0, 0.3, Vector3d(1, 2, 3))});
  scene->obstacles.push_back({"plate", Shape::triangleMesh(box), place(0.0, 0.0, 220.0, -0.2, Vector3d(0, 1, 0))});
  scene->obstacles.push_back({"dome", Shape::triangleMesh(ball), place(-250.0, 150.0, 100.0, 0.0, Vector3d::UnitZ())});
  scene->obstacles.push_back({"knob", Shape::triangleMesh(ball), place(250.0, -150.0, 120.0, 0.0, Vector3d::UnitZ())});
  scene->obstacles.push_back({"pipe_a", Shape::capsule(15.0, 400.0), place(0.0, 180.0, 100.0, 1.5, Vector3d(0, 1, 0))});
  scene->obstacles.push_back({"pipe_b", Shape::capsule(12.0, 300.0), place(0.0, -180.0, 60.0, 1.2, Vector3d(1, 0, 0))});
  scene->obstacles.push_back(
      {"block", Shape::box(Vector3d(80.0, 60.0, 40.0)), place(200.0, 100.0, 0.0, 0.7, Vector3d(1, 1, 0))});
  scene->obstacles.push_back({"bolt", Shape::sphere(20.0), place(-150.0, -120.0, 200.0, 0.0, Vector3d::UnitZ())});
  scene->workspace.min_mm = Vector3d(-400.0, -300.0, -150.0);
  scene->workspace.max_mm = Vector3d(400.0, 300.0, 350.0);
  return scene;
}

}  // namespace narrowgap::conformance
