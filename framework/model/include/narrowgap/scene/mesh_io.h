// Reading triangle meshes (STL ASCII and binary, OBJ, PLY) with readers of
// our own that check every count, index and coordinate as they read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "narrowgap/geometry.h"

namespace narrowgap {

// What one mesh file may hold (the study's limits.mesh_file_size,
// limits.mesh_triangles and limits.extent; narrowgap/study/limits.h).
struct MeshLimits {
  std::uint64_t file_size_bytes = 512ull << 20;  // checked before the file is read
  std::uint64_t triangles = 2'000'000;           // after triangulation; vertices at most 3x this
  double extent_mm = 1e6;                        // |coordinate| times the scale
};

// Loads every triangle of the file, in millimetres times `scale`, merged into
// one mesh in the file's own frame. A missing, unreadable, corrupt or empty
// file (no triangles), one past `limits`, a count the file's size cannot
// hold, an index out of range or a coordinate that is not finite throws
// InputError naming the file (and the line, in a text format) and the reason.
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file, double scale = 1.0,
                                             const MeshLimits& limits = {});

// Writes a mesh as binary STL (used to generate the shipped scenes' meshes and
// by tests).
void writeBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& file);

// Axis-aligned bounds of a shape placed at X_WS.
Aabb shapeBounds(const Shape& shape, const Eigen::Isometry3d& X_WS);

}  // namespace narrowgap
