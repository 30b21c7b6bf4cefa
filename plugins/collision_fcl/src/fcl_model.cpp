#include "fcl_model.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <thread>

#include "axis_distances.h"
#include "bvh_cache.h"

namespace narrowgap::collision_fcl {
namespace {

// Meshes shared by several obstacles are built once.
using MeshCache = std::map<const TriangleMesh*, std::shared_ptr<const MeshObstacle>>;

void placeAxisObstacle(const Shape& shape, ObstacleModel& m) {
  m.radius_mm = shape.radius_mm;
  m.half_length_mm = 0.5 * shape.length_mm;
  m.p_W_a = m.X_WO * Vec3(0.0, 0.0, -m.half_length_mm);
  m.p_W_b = m.X_WO * Vec3(0.0, 0.0, m.half_length_mm);
  if (shape.type == ShapeType::kCapsule) {
    m.geometry = std::make_shared<fcl::Capsuled>(shape.radius_mm, shape.length_mm);
    m.box_W = boxAround(m.p_W_a, m.p_W_b, m.radius_mm);
    return;
  }
  m.geometry = std::make_shared<fcl::Cylinderd>(shape.radius_mm, shape.length_mm);
  // A disc of radius r across the axis reaches r * sqrt(1 - axis_k^2) along world axis k.
  const Vec3 axis = m.X_WO.linear().col(2);
  const Vec3 reach = m.radius_mm * (Vec3::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  m.box_W.min_mm = m.p_W_a.cwiseMin(m.p_W_b) - reach;
  m.box_W.max_mm = m.p_W_a.cwiseMax(m.p_W_b) + reach;
}

// The scene's distinct meshes built at once, the largest first, on up to
// `threads` threads (0: the machine's cores): a tree takes about 1 us a
// triangle. A failure is rethrown as a serial build would meet it: the
// first mesh in the scene's order that fails. `disk`: the cache of trees,
// whose new files `writer` writes.
MeshCache buildMeshes(const SceneGeometry& scene, unsigned threads, const BvhCacheSettings& disk, CacheWriter& writer) {
  std::vector<const TriangleMesh*> meshes;
  MeshCache cache;
  for (const Obstacle& o : scene.obstacles) {
    if (o.shape.type == ShapeType::kMesh && o.shape.mesh && cache.emplace(o.shape.mesh.get(), nullptr).second) {
      meshes.push_back(o.shape.mesh.get());
    }
  }
  std::vector<std::size_t> order(meshes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return meshes[a]->triangles.size() > meshes[b]->triangles.size();
  });
  std::vector<std::shared_ptr<const MeshObstacle>> built(meshes.size());
  std::vector<std::exception_ptr> failures(meshes.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
      const std::size_t i = order[k];
      try {
        built[i] = loadOrBuildMeshObstacle(*meshes[i], disk, writer);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  const unsigned cores = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  const auto workers = static_cast<unsigned>(std::min<std::size_t>(cores, meshes.size()));
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
  }
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (failures[i]) std::rethrow_exception(failures[i]);
    cache[meshes[i]] = built[i];
  }
  return cache;
}

// `meshes` holds every mesh of the scene (buildMeshes).
void placeMeshObstacle(const Shape& shape, const MeshCache& meshes, ObstacleModel& m) {
  const std::shared_ptr<const MeshObstacle>& shared = meshes.at(shape.mesh.get());
  m.mesh = shared;
  m.box_W.min_mm = m.box_W.max_mm = m.X_WO * shape.mesh->vertices_mm.front();
  for (const auto& v : shape.mesh->vertices_mm) {
    const Vec3 p = m.X_WO * v;
    m.box_W.min_mm = m.box_W.min_mm.cwiseMin(p);
    m.box_W.max_mm = m.box_W.max_mm.cwiseMax(p);
  }
}

ObstacleModel obstacleModel(const Obstacle& obstacle, const MeshCache& meshes) {
  const Shape& shape = obstacle.shape;
  ObstacleModel m;
  m.type = shape.type;
  m.X_WO = obstacle.X_WO;
  m.X_OW = obstacle.X_WO.inverse();
  switch (shape.type) {
    case ShapeType::kBox:
      m.half_mm = 0.5 * shape.size_mm;
      m.geometry = std::make_shared<fcl::Boxd>(shape.size_mm);
      m.box_W = orientedBoxAabb(m.X_WO, m.half_mm);
      break;
    case ShapeType::kSphere:
      m.radius_mm = shape.radius_mm;
      m.p_W_a = m.p_W_b = m.X_WO.translation();
      m.geometry = std::make_shared<fcl::Sphered>(shape.radius_mm);
      m.box_W = boxAround(m.p_W_a, m.p_W_b, m.radius_mm);
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      placeAxisObstacle(shape, m);
      break;
    case ShapeType::kMesh:
      placeMeshObstacle(shape, meshes, m);
      break;
  }
  return m;
}

BodyShapeModel bodyShapeModel(const Shape& shape) {
  BodyShapeModel m;
  m.type = shape.type;
  switch (shape.type) {
    case ShapeType::kSphere:
      m.radius_mm = shape.radius_mm;
      m.geometry = std::make_shared<fcl::Sphered>(shape.radius_mm);
      break;
    case ShapeType::kCapsule:
      m.radius_mm = shape.radius_mm;
      m.half_length_mm = 0.5 * shape.length_mm;
      m.geometry = std::make_shared<fcl::Capsuled>(shape.radius_mm, shape.length_mm);
      break;
    default:  // a box: CollisionBackend admits no other body shape
      m.half_mm = 0.5 * shape.size_mm;
      m.geometry = std::make_shared<fcl::Boxd>(shape.size_mm);
      break;
  }
  return m;
}

// WorldModel::pair_begin and self_pair_ids: the self pairs bucketed by shape pair.
void indexSelfPairs(WorldModel& model) {
  const int n = static_cast<int>(model.shapes.size());
  model.pair_begin.assign(static_cast<std::size_t>(n) * n + 1, 0);
  for (const auto& [i, j] : model.self_pairs) ++model.pair_begin[shapePairKey(i, j, n) + 1];
  for (std::size_t k = 1; k < model.pair_begin.size(); ++k) model.pair_begin[k] += model.pair_begin[k - 1];
  model.self_pair_ids.resize(model.self_pairs.size());
  std::vector<int> fill(model.pair_begin.begin(), model.pair_begin.end() - 1);
  for (int p = 0; p < static_cast<int>(model.self_pairs.size()); ++p) {
    const auto& [i, j] = model.self_pairs[p];
    model.self_pair_ids[fill[shapePairKey(i, j, n)]++] = p;
  }
}

}  // namespace

std::shared_ptr<const WorldModel> buildModel(const CollisionSetup& setup, const Options& options) {
  auto model = std::make_shared<WorldModel>();
  model->broadphase = options.broadphase;
  model->solid_meshes = options.solid_meshes;
  const BvhCacheSettings cache =
      bvhCacheSettings(options.bvh_cache, static_cast<std::size_t>(options.bvh_cache_min_triangles));
  model->cache_writer = std::make_shared<CacheWriter>();
  const MeshCache meshes = buildMeshes(*setup.scene, setup.threads, cache, *model->cache_writer);
  std::vector<Aabb> boxes;
  for (const Obstacle& obstacle : setup.scene->obstacles) {
    model->obstacles.push_back(obstacleModel(obstacle, meshes));
    boxes.push_back(model->obstacles.back().box_W);
  }
  for (const BodyShape& shape : setup.body->shapes) model->shapes.push_back(bodyShapeModel(shape.shape));
  model->self_pairs = setup.body->self_pairs;
  indexSelfPairs(*model);
  model->tree = ObstacleTree(boxes);
  model->cache_writer->start();  // the trees are built: their files go to disk while the run plans
  return model;
}

}  // namespace narrowgap::collision_fcl
