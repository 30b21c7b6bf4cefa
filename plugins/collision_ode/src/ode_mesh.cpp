#include "ode_mesh.h"

#include <map>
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
  for (const auto& v : mesh.vertices_mm) {
    if (!v.allFinite()) throw std::invalid_argument("ode: " + what + " has a vertex that is not finite");
    for (int k = 0; k < 3; ++k) vertices_.push_back(static_cast<dReal>(v[k]));
    box_min_ = box_min_.cwiseMin(v);
    box_max_ = box_max_.cwiseMax(v);
  }
  any_vertex_ = mesh.vertices_mm.front();
  diagonal_ = (box_max_ - box_min_).norm();
  std::map<std::pair<int, int>, int> edges;  // undirected edge -> number of triangles
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        throw std::invalid_argument("ode: " + what + " has a triangle index " + std::to_string(t[k]) + " out of range");
      }
    }
    for (int k = 0; k < 3; ++k) {
      front_indices_.push_back(static_cast<dTriIndex>(t[k]));
      const int u = t[k];
      const int v = t[(k + 1) % 3];
      ++edges[{std::min(u, v), std::max(u, v)}];
    }
  }
  two_sided_indices_ = front_indices_;
  for (const auto& t : mesh.triangles) {
    for (int k : {0, 2, 1}) two_sided_indices_.push_back(static_cast<dTriIndex>(t[k]));
  }
  closed_ = true;
  for (const auto& [edge, count] : edges) closed_ = closed_ && count == 2;

  OdeThread::ensure();
  std::lock_guard<std::mutex> lock(meshLock());
  front_ = dGeomTriMeshDataCreate();
  two_sided_ = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(front_, vertices_.data(), 3 * sizeof(dReal), n, front_indices_.data(),
                              static_cast<int>(front_indices_.size()), 3 * sizeof(dTriIndex));
  dGeomTriMeshDataBuildDouble(two_sided_, vertices_.data(), 3 * sizeof(dReal), n, two_sided_indices_.data(),
                              static_cast<int>(two_sided_indices_.size()), 3 * sizeof(dTriIndex));
}

OdeMesh::~OdeMesh() {
  std::lock_guard<std::mutex> lock(meshLock());
  if (front_) dGeomTriMeshDataDestroy(front_);
  if (two_sided_) dGeomTriMeshDataDestroy(two_sided_);
}

}  // namespace narrowgap::collision_ode
