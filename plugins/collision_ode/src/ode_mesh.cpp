#include "ode_mesh.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "ode_runtime.h"

namespace narrowgap::collision_ode {

OdeMesh::OdeMesh(const TriangleMesh& mesh) {
  const std::string what = mesh.source.empty() ? std::string("mesh") : "mesh " + mesh.source;
  if (mesh.vertices_mm.empty() || mesh.triangles.empty()) throw std::invalid_argument("ode: " + what + " is empty");
  const int n = static_cast<int>(mesh.vertices_mm.size());
  box_min_ = box_max_ = mesh.vertices_mm.front();
  vertices_.reserve(3 * mesh.vertices_mm.size());
  two_sided_indices_.reserve(6 * mesh.triangles.size());
  for (const auto& v : mesh.vertices_mm) {
    if (!v.allFinite()) throw std::invalid_argument("ode: " + what + " has a vertex that is not finite");
    for (int k = 0; k < 3; ++k) vertices_.push_back(static_cast<dReal>(v[k]));
    box_min_ = box_min_.cwiseMin(v);
    box_max_ = box_max_.cwiseMax(v);
  }
  any_vertex_ = mesh.vertices_mm.front();
  diagonal_ = (box_max_ - box_min_).norm();
  std::vector<std::pair<int, int>> edges;  // undirected, one per triangle side
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        throw std::invalid_argument("ode: " + what + " has a triangle index " + std::to_string(t[k]) + " out of range");
      }
    }
    for (int k = 0; k < 3; ++k) {
      two_sided_indices_.push_back(static_cast<dTriIndex>(t[k]));
      const int u = t[k];
      const int v = t[(k + 1) % 3];
      edges.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  for (const auto& t : mesh.triangles) {
    for (int k : {0, 2, 1}) two_sided_indices_.push_back(static_cast<dTriIndex>(t[k]));
  }
  tree_ = MeshTree(mesh);  // the indices and vertices are checked
  // Closed: every undirected edge is a side of exactly two triangles.
  std::sort(edges.begin(), edges.end());
  closed_ = edges.size() % 2 == 0;
  for (std::size_t i = 0; closed_ && i < edges.size(); i += 2) {
    closed_ = edges[i] == edges[i + 1] && (i + 2 == edges.size() || edges[i + 2] != edges[i]);
  }
}

dTriMeshDataID OdeMesh::twoSided() const {
  std::call_once(built_, [this] {
    OdeThread::ensure();
    std::lock_guard<std::mutex> lock(meshLock());
    dTriMeshDataID data = dGeomTriMeshDataCreate();
    try {
      dGeomTriMeshDataBuildDouble(data, vertices_.data(), 3 * sizeof(dReal), static_cast<int>(vertices_.size() / 3),
                                  two_sided_indices_.data(), static_cast<int>(two_sided_indices_.size()),
                                  3 * sizeof(dTriIndex));
    } catch (...) {  // ODE's error handler throws (ode_runtime.h); the next call tries again
      dGeomTriMeshDataDestroy(data);
      throw;
    }
    two_sided_ = data;
  });
  return two_sided_;
}

OdeMesh::~OdeMesh() {
  std::lock_guard<std::mutex> lock(meshLock());
  if (two_sided_) dGeomTriMeshDataDestroy(two_sided_);
}

}  // namespace narrowgap::collision_ode
