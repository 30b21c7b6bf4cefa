#include "narrowgap/report/display_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "narrowgap/report/tessellation.h"

namespace narrowgap {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  return h;
}

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return mix(mix(mix(0, static_cast<std::uint64_t>(k.x)), static_cast<std::uint64_t>(k.y)),
               static_cast<std::uint64_t>(k.z));
  }
};

// A triangle by its vertices, turned so that the least comes first: the same
// triangle with the same orientation has one key.
struct TriangleKey {
  std::int32_t a, b, c;
  bool operator==(const TriangleKey&) const = default;
};

TriangleKey triangleKey(std::int32_t a, std::int32_t b, std::int32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

struct TriangleHash {
  std::size_t operator()(const TriangleKey& k) const {
    return mix(mix(mix(0, static_cast<std::uint64_t>(k.a)), static_cast<std::uint64_t>(k.b)),
               static_cast<std::uint64_t>(k.c));
  }
};

double meshArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_mm[t[0]];
    area += 0.5 * (mesh.vertices_mm[t[1]] - a).cross(mesh.vertices_mm[t[2]] - a).norm();
  }
  return area;
}

double meshExtent(const TriangleMesh& mesh) {
  if (mesh.vertices_mm.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.vertices_mm.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices_mm) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).maxCoeff();
}

// The scene's meshes clustered at one cell size, and their triangles.
struct Simplified {
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;  // per obstacle; null for primitives
  std::size_t triangles = 0;
};

Simplified simplifyAll(const SceneGeometry& scene, double cell_mm, const DisplayBudget& budget) {
  Simplified out;
  out.meshes.resize(scene.obstacles.size());
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    if (o.shape.type != ShapeType::kMesh || !o.shape.mesh) continue;
    auto mesh = std::make_shared<const TriangleMesh>(
        clusterVertices(*o.shape.mesh, o.X_WO, cell_mm, budget.keep_center_W, budget.keep_radius_mm));
    out.triangles += mesh->triangles.size();
    out.meshes[i] = std::move(mesh);
  }
  return out;
}

// Passes of the search for the cell size; each costs one pass over the meshes.
constexpr int kCellPasses = 6;
// A cell that leaves at least this share of the budget is fine enough.
constexpr double kEnoughOfTheBudget = 0.6;

}  // namespace

std::size_t drawnTriangles(const Shape& shape) {
  if (shape.type == ShapeType::kMesh) return shape.mesh ? shape.mesh->triangles.size() : 0;
  return tessellate(shape, kObstacleSegments).indices.size() / 3;
}

TriangleMesh clusterVertices(const TriangleMesh& mesh, const Eigen::Isometry3d& X_WO, double cell_mm,
                             const Eigen::Vector3d& keep_center_W, double keep_radius_mm) {
  if (!(cell_mm > 0.0)) return mesh;
  TriangleMesh out;
  out.source = mesh.source;
  // The frame is rigid: the ball has the same radius in the mesh's frame.
  const Eigen::Vector3d keep_O = X_WO.inverse() * keep_center_W;
  const double keep2 = keep_radius_mm > 0.0 ? keep_radius_mm * keep_radius_mm : -1.0;
  std::vector<std::int32_t> target(mesh.vertices_mm.size(), -1);
  std::unordered_map<CellKey, std::int32_t, CellHash> cells;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  const auto vertexOf = [&](int i) {
    if (target[i] >= 0) return target[i];
    const Eigen::Vector3d& v = mesh.vertices_mm[i];
    auto index = static_cast<std::int32_t>(sums.size());
    if ((v - keep_O).squaredNorm() > keep2) {
      const CellKey key{static_cast<std::int64_t>(std::floor(v.x() / cell_mm)),
                        static_cast<std::int64_t>(std::floor(v.y() / cell_mm)),
                        static_cast<std::int64_t>(std::floor(v.z() / cell_mm))};
      const auto [it, inserted] = cells.try_emplace(key, index);
      index = it->second;
      if (!inserted) {
        sums[index] += v;
        ++counts[index];
        return target[i] = index;
      }
    }
    sums.push_back(v);
    counts.push_back(1);
    return target[i] = index;
  };
  std::unordered_set<TriangleKey, TriangleHash> seen;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const std::int32_t a = vertexOf(t[0]), b = vertexOf(t[1]), c = vertexOf(t[2]);
    if (a == b || b == c || a == c) continue;  // collapsed by a merge
    if (!seen.insert(triangleKey(a, b, c)).second) continue;
    out.triangles.emplace_back(a, b, c);
  }
  out.vertices_mm.resize(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) out.vertices_mm[k] = sums[k] / counts[k];
  return out;
}

DisplayScene displayScene(const SceneGeometry& scene, const DisplayBudget& budget) {
  DisplayScene out;
  out.scene = scene;  // the meshes are shared, not copied
  std::size_t primitives = 0;
  double area = 0.0, extent = 0.0;
  for (const Obstacle& o : scene.obstacles) {
    const std::size_t n = drawnTriangles(o.shape);
    out.scene_triangles += n;
    if (o.shape.type == ShapeType::kMesh && o.shape.mesh) {
      area += meshArea(*o.shape.mesh);
      extent = std::max(extent, meshExtent(*o.shape.mesh));
    } else {
      primitives += n;
    }
  }
  out.drawn_triangles = out.scene_triangles;
  if (budget.triangles == 0 || out.scene_triangles <= budget.triangles || !(area > 0.0)) return out;

  // Clustering a surface of area A on cells of size c leaves about 2 A / c^2
  // triangles: the first guess; then bisection between a cell known to leave
  // too many (fine) and one known to fit (coarse), keeping the finest fit.
  const double wanted = static_cast<double>(budget.triangles > primitives ? budget.triangles - primitives : 1);
  double cell = std::sqrt(2.0 * area / wanted);
  double fine = 0.0, coarse = std::numeric_limits<double>::infinity();
  Simplified best;
  double best_cell = 0.0;
  for (int pass = 0; pass < kCellPasses; ++pass) {
    Simplified s = simplifyAll(scene, cell, budget);
    const auto count = static_cast<double>(s.triangles);
    if (count <= wanted) {
      coarse = cell;
      best = std::move(s);
      best_cell = cell;
      if (count >= kEnoughOfTheBudget * wanted) break;
    } else {
      fine = cell;
      if (cell >= extent) {  // every cell holds a whole mesh: the ball's triangles alone exceed the budget
        best = std::move(s);
        best_cell = cell;
        break;
      }
    }
    if (std::isfinite(coarse)) {
      cell = 0.5 * (fine + coarse);
    } else {
      cell = std::min(extent, cell * std::max(1.2, std::sqrt(count / wanted)));
    }
  }
  if (best.meshes.empty()) best = simplifyAll(scene, best_cell = std::max(cell, extent), budget);
  out.cell_mm = best_cell;
  out.drawn_triangles = primitives + best.triangles;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (best.meshes[i]) out.scene.obstacles[i].shape.mesh = best.meshes[i];
  }
  return out;
}

}  // namespace narrowgap
