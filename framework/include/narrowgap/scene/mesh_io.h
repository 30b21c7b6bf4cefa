// Reading triangle meshes (STL ASCII and binary, OBJ, PLY) through assimp.
#pragma once

#include <filesystem>
#include <memory>

#include "narrowgap/geometry.h"

namespace narrowgap {

// Loads every triangle of the file, in millimetres times `scale`, merged into
// one mesh in the file's own frame. A missing, unreadable, corrupt or empty
// file (no triangles) throws InputError naming the file and the reason.
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file, double scale = 1.0);

// Writes a mesh as binary STL (used to generate the shipped scenes' meshes and
// by tests).
void writeBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& file);

// Axis-aligned bounds of a shape placed at X_WS.
Aabb shapeBounds(const Shape& shape, const Eigen::Isometry3d& X_WS);

}  // namespace narrowgap
