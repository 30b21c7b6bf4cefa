// The scene as report.html and result.glb draw it: within a budget of
// triangles, so that the result folder does not grow with the scene (a
// product mesh of a million triangles would make each file about 85 MB).
//
// Mesh obstacles are simplified by vertex clustering (Rossignac and Borrel):
// the vertices outside a ball around the gap are merged per cell of a grid,
// each cell's vertices into their mean, and the triangles that collapse are
// dropped. One cell size serves the whole scene, the smallest that brings it
// within the budget; vertices inside the ball keep their place, so the gap
// and what surrounds it are drawn at full resolution. Primitives are drawn
// as they always are. Planning and every clearance never see this copy.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

#include "narrowgap/geometry.h"

namespace narrowgap {

struct DisplayBudget {
  // Triangles of the whole scene as drawn; 0 draws every triangle. (A
  // study's default: SceneDisplay in narrowgap/study/study.h.)
  std::size_t triangles = 0;
  // Mesh vertices within keep_radius_mm of keep_center_W are never moved.
  Eigen::Vector3d keep_center_W = Eigen::Vector3d::Zero();
  double keep_radius_mm = 0.0;
};

struct DisplayScene {
  SceneGeometry scene;              // what to draw: meshes simplified where the budget asks
  std::size_t scene_triangles = 0;  // of the scene as planned, primitives counted as drawn
  std::size_t drawn_triangles = 0;  // of `scene`
  double cell_mm = 0.0;             // the clustering's cell; 0 when nothing was simplified
};

// Triangles drawn for `shape` (a primitive's tessellation, a mesh's own).
std::size_t drawnTriangles(const Shape& shape);

// `scene` within `budget`. When the primitives alone exceed it, the meshes
// are simplified as far as the coarsest cell allows (the scene's extent) and
// the result may stay above the budget.
DisplayScene displayScene(const SceneGeometry& scene, const DisplayBudget& budget);

// One mesh with its vertices clustered on a grid of cell `cell_mm` in its
// own frame (X_WO places it, for the ball around `keep_center_W`). Triangles
// that lose a vertex to a merge, and repeats of a triangle, are dropped.
TriangleMesh clusterVertices(const TriangleMesh& mesh, const Eigen::Isometry3d& X_WO, double cell_mm,
                             const Eigen::Vector3d& keep_center_W, double keep_radius_mm);

}  // namespace narrowgap
