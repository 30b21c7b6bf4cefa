// Triangle surfaces of the scene's and the manikin's shapes, for drawing them
// (result.glb and report.html); collision queries never use these.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap {

// Vertices in the shape's own frame S, mm; normals unit; triangles
// counter-clockwise seen from outside. Flat faces (boxes, meshes) have their
// own vertices, so a renderer's vertex normals stay flat.
struct SurfaceMesh {
  std::vector<Eigen::Vector3f> positions_mm;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;  // three per triangle
};

// Segments around the axis of the scene's round shapes as drawn.
inline constexpr int kObstacleSegments = 32;

// `segments` around the axis of round shapes (at least 6).
SurfaceMesh tessellate(const Shape& shape, int segments = 24);

}  // namespace narrowgap
