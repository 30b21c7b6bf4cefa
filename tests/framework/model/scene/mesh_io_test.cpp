// loadMesh and writeBinaryStl on the fixture meshes of tests/data/meshes.
#include "narrowgap/scene/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "narrowgap/error.h"

namespace narrowgap {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes";

// Volume enclosed by a closed mesh; positive when its triangles wind counter-clockwise seen from outside.
double signedVolume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices_mm[t[0]].dot(mesh.vertices_mm[t[1]].cross(mesh.vertices_mm[t[2]]));
  }
  return six_v / 6.0;
}

Aabb vertexBounds(const TriangleMesh& mesh) {
  return shapeBounds(Shape::triangleMesh(std::make_shared<TriangleMesh>(mesh)), Eigen::Isometry3d::Identity());
}

void expectCube(const TriangleMesh& mesh, double half_edge_mm) {
  EXPECT_EQ(mesh.triangles.size(), 12u);
  const Aabb box = vertexBounds(mesh);
  EXPECT_TRUE(box.min_mm.isApprox(Eigen::Vector3d::Constant(-half_edge_mm), 1e-9)) << box.min_mm.transpose();
  EXPECT_TRUE(box.max_mm.isApprox(Eigen::Vector3d::Constant(half_edge_mm), 1e-9)) << box.max_mm.transpose();
  EXPECT_NEAR(signedVolume(mesh), std::pow(2.0 * half_edge_mm, 3), 1e-6);
}

TEST(MeshIo, ReadsAsciiStlAndJoinsVertices) {
  const auto mesh = loadMesh(kMeshes / "cube_ascii.stl");
  expectCube(*mesh, 10.0);
  EXPECT_EQ(mesh->vertices_mm.size(), 8u);
  EXPECT_EQ(mesh->source, (kMeshes / "cube_ascii.stl").string());
}

TEST(MeshIo, ReadsBinaryStl) {
  const auto mesh = loadMesh(kMeshes / "octahedron_binary.stl");
  EXPECT_EQ(mesh->triangles.size(), 8u);
  EXPECT_EQ(mesh->vertices_mm.size(), 6u);
  // Octahedron of vertex radius r: volume 4 r^3 / 3.
  EXPECT_NEAR(signedVolume(*mesh), 4.0 * 1000.0 / 3.0, 1e-6);
}

TEST(MeshIo, TriangulatesAndMergesObjObjects) { expectCube(*loadMesh(kMeshes / "cube_two_objects.obj"), 10.0); }

TEST(MeshIo, TriangulatesPly) { expectCube(*loadMesh(kMeshes / "cube.ply"), 10.0); }

TEST(MeshIo, AppliesScale) {
  expectCube(*loadMesh(kMeshes / "cube_ascii.stl", 2.5), 25.0);
  expectCube(*loadMesh(kMeshes / "cube.ply", 0.1), 1.0);
}

// The message of loading `file` must name it and contain `reason`.
void expectLoadError(const std::filesystem::path& file, const std::string& reason, double scale = 1.0) {
  try {
    loadMesh(file, scale);
    FAIL() << "no error for " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
    EXPECT_NE(what.find("expected"), std::string::npos) << what;
  }
}

TEST(MeshIo, RejectsMissingFile) { expectLoadError(kMeshes / "no_such_mesh.stl", "no such file"); }
TEST(MeshIo, RejectsEmptyFile) { expectLoadError(kMeshes / "empty.stl", "empty file"); }
TEST(MeshIo, RejectsTruncatedBinaryStl) {
  expectLoadError(kMeshes / "corrupt.stl",
                  "expected a binary STL of 84 + 50 x 100 = 5084 bytes (its header says 100 triangles), got 187 bytes");
}
// A truncated ASCII PLY: its counts do not fit in what is left of the file.
TEST(MeshIo, RejectsTruncatedPly) {
  expectLoadError(kMeshes / "corrupt.ply", "expected a count the file can hold (12 bytes left for vertex elements");
}
TEST(MeshIo, RejectsVertexIndexOutOfRange) {
  expectLoadError(kMeshes / "bad_index.ply", "expected vertex indices below 3, got 7");
}
TEST(MeshIo, RejectsMeshWithoutTriangles) {
  expectLoadError(kMeshes / "no_triangles.stl", "at least one (non-degenerate) triangle, got none");
}
TEST(MeshIo, RejectsGarbageObj) { expectLoadError(kMeshes / "garbage.obj", "garbage.obj"); }
TEST(MeshIo, RejectsDirectory) { expectLoadError(kMeshes, "directory"); }
TEST(MeshIo, RejectsNonPositiveScale) { expectLoadError(kMeshes / "cube_ascii.stl", "scale > 0", 0.0); }

TEST(MeshIo, RejectsOtherFormats) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "narrowgap_mesh_io_cube.dae";
  std::filesystem::copy_file(kMeshes / "cube_ascii.stl", file, std::filesystem::copy_options::overwrite_existing);
  expectLoadError(file, ".dae");
  std::filesystem::remove(file);
}

TEST(MeshIo, BinaryStlRoundTrip) {
  const auto cube = loadMesh(kMeshes / "cube_two_objects.obj", 3.0);
  const auto file = std::filesystem::path(::testing::TempDir()) / "narrowgap_mesh_io_roundtrip.stl";
  writeBinaryStl(*cube, file);
  EXPECT_EQ(std::filesystem::file_size(file), 84u + 50u * cube->triangles.size());
  const auto back = loadMesh(file);
  expectCube(*back, 30.0);
  ASSERT_EQ(back->triangles.size(), cube->triangles.size());
  for (std::size_t i = 0; i < cube->triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(back->vertices_mm[back->triangles[i][k]].isApprox(cube->vertices_mm[cube->triangles[i][k]], 1e-6));
    }
  }
  std::filesystem::remove(file);
}

// Welding: equal positions (-0 and +0 too) become one vertex, numbered in
// the order they first appear; a triangle left with a repeated vertex is
// dropped; positions that differ at all stay apart.
TEST(MeshIo, WeldsEqualPositionsInTheOrderTheyFirstAppear) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "narrowgap_mesh_io_weld.obj";
  {
    std::ofstream out(file);
    out << "v 1 0 0\nv 0 0 0\nv 0 1 0\nv -0 0 0\nv 1 0 0\nv 0 0 1\nv 1e-300 0 0\n"
           "f 1 2 3\nf 5 4 6\nf 2 4 3\nf 7 3 6\n";
  }
  const auto mesh = loadMesh(file);
  std::filesystem::remove(file);
  ASSERT_EQ(mesh->vertices_mm.size(), 5u);
  EXPECT_EQ(mesh->vertices_mm[0], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh->vertices_mm[1], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(mesh->vertices_mm[2], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(mesh->vertices_mm[3], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(mesh->vertices_mm[4], Eigen::Vector3d(1e-300, 0, 0));
  ASSERT_EQ(mesh->triangles.size(), 3u);
  EXPECT_EQ(mesh->triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh->triangles[1], Eigen::Vector3i(0, 1, 3));
  EXPECT_EQ(mesh->triangles[2], Eigen::Vector3i(4, 2, 3));
}

TEST(MeshIo, WriteToMissingFolderThrows) {
  const auto cube = loadMesh(kMeshes / "cube_ascii.stl");
  EXPECT_THROW(writeBinaryStl(*cube, kMeshes / "no_such_folder" / "x.stl"), std::runtime_error);
}

}  // namespace
}  // namespace narrowgap
