// Readers of our own (stl_reader.cpp, ply_reader.cpp, obj_reader.cpp) for STL (ASCII and binary), PLY (ASCII and
// binary, both byte orders) and OBJ. assimp 5.2 hangs on a PLY without end_header and crashes on a face list longer
// than its data; these readers check every count against the bytes left in the file before they allocate, every index
// against the vertex count, every coordinate for finiteness and extent, and
// read at most a bounded line or header, so no file can make them hang,
// crash or allocate past what its size allows.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap::mesh_detail {

// What a reader gives back: vertex positions in mm (scale applied) and
// triangles indexing them, before welding.
struct RawMesh {
  std::vector<Eigen::Vector3d> vertices_mm;
  std::vector<std::uint32_t> corners;  // three per triangle
};

struct ReadContext {
  std::filesystem::path file;
  std::string name;  // the file as named in messages
  std::uint64_t size = 0;
  double scale = 1.0;
  MeshLimits limits;
};

RawMesh readStl(const ReadContext& context);
RawMesh readPly(const ReadContext& context);
RawMesh readObj(const ReadContext& context);

}  // namespace narrowgap::mesh_detail
