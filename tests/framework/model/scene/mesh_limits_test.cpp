// The mesh readers on files that lie: counts the file cannot hold, headers
// that never end, indices out of range, coordinates that are not finite or
// past the extent, and files past their limits. Each once hung or crashed
// assimp (issue 13) or would allocate what the file's size cannot justify.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "narrowgap/error.h"
#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::path(::testing::TempDir()) / "narrowgap_mesh_limits";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

// The InputError of loading `file`, which must name it (and `line` when > 0) and contain `text`.
void expectRefused(const fs::path& file, const std::string& text, int line = -1, double scale = 1.0,
                   const MeshLimits& limits = {}) {
  try {
    loadMesh(file, scale, limits);
    ADD_FAILURE() << "no error for " << file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string()) << e.what();
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

std::string le32(std::uint32_t v) {
  std::string out(4, '\0');
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>(v >> (8 * i));
  return out;
}

std::string f32(float f, bool big = false) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, 4);
  std::string out = le32(bits);
  if (big) std::reverse(out.begin(), out.end());
  return out;
}

std::string i32(std::int32_t v, bool big = false) {
  std::string out = le32(static_cast<std::uint32_t>(v));
  if (big) std::reverse(out.begin(), out.end());
  return out;
}

// A binary STL of `triangles` facets, its header claiming `count`.
std::string binaryStl(std::uint32_t count, std::uint32_t triangles, const std::string& header = "narrowgap test",
                      float x = 1.0f) {
  std::string out = header;
  out.resize(80, ' ');
  out += le32(count);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    out += f32(0) + f32(0) + f32(1);
    out += f32(0) + f32(0) + f32(0);
    out += f32(x) + f32(0) + f32(0);
    out += f32(0) + f32(1) + f32(static_cast<float>(t));
    out += std::string(2, '\0');
  }
  return out;
}

const char* kPlyHeader =
    "ply\nformat %s 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string plyHeader(const std::string& format) {
  char text[512];
  std::snprintf(text, sizeof(text), kPlyHeader, format.c_str());
  return text;
}

std::string binaryTriangleVertices(bool big) {
  return f32(0, big) + f32(0, big) + f32(0, big) + f32(1, big) + f32(0, big) + f32(0, big) + f32(0, big) + f32(1, big) +
         f32(0, big);
}

TEST(PlyLimits, FaceListLongerThanTheFile) {
  // Binary: a face list count of 255 with three indices written (assimp: segmentation fault).
  const std::string body = binaryTriangleVertices(false) + std::string(1, '\xff') + i32(0) + i32(1) + i32(2);
  expectRefused(write("list255.ply", plyHeader("binary_little_endian") + body), "got the end of the file");
  // ASCII: the same.
  expectRefused(write("list255_ascii.ply", plyHeader("ascii") + "0 0 0\n1 0 0\n0 1 0\n255 0 1 2\n"),
                "got the end of the file");
}

TEST(PlyLimits, HeaderWithoutEndHeader) {
  // assimp: hangs.
  expectRefused(write("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"),
                "expected end_header to end the PLY header, got the end of the file");
  std::string many = "ply\nformat ascii 1.0\n";
  for (int i = 0; i < 20000; ++i) many += "comment more\n";
  expectRefused(write("endless_header.ply", many), "expected end_header within 10000 lines");
  expectRefused(write("not_ply.ply", "solid x\n"), "expected a PLY file starting with the line \"ply\"", 1);
  std::string long_line = "ply\ncomment " + std::string(100000, 'x') + "\n";
  expectRefused(write("long_line.ply", long_line), "expected lines of at most 65536 bytes", 2);
}

TEST(PlyLimits, CountsTheFileCannotHold) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 5000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expectRefused(write("lying_vertices.ply", header + binaryTriangleVertices(false)),
                "expected a count the file can hold", 3);
  const std::string faces =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 99999999\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expectRefused(write("lying_faces.ply", faces), "got face 99999999", 7);
  // An element without properties takes no bytes: its count is not walked.
  const std::string empty_element =
      "ply\nformat ascii 1.0\nelement nothing 18446744073709551\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(loadMesh(write("empty_element.ply", empty_element))->triangles.size(), 1u);
}

TEST(PlyLimits, IndicesAndCoordinates) {
  const std::string header = plyHeader("binary_little_endian");
  expectRefused(
      write("index_negative.ply", header + binaryTriangleVertices(false) + "\x03" + i32(0) + i32(-1) + i32(2)),
      "expected vertex indices below 3, got -1");
  expectRefused(write("index_big.ply", header + binaryTriangleVertices(false) + "\x03" + i32(0) + i32(1) + i32(3)),
                "expected vertex indices below 3, got 3");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expectRefused(
      write("nan.ply", header + f32(nan) + binaryTriangleVertices(false).substr(4) + "\x03" + i32(0) + i32(1) + i32(2)),
      "expected finite vertex coordinates, got [nan, 0, 0] at vertex 0");
  expectRefused(write("inf_ascii.ply", plyHeader("ascii") + "0 0 inf\n1 0 0\n0 1 0\n3 0 1 2\n"),
                "expected finite vertex coordinates", 10);
  expectRefused(write("far.ply", plyHeader("ascii") + "0 0 2e6\n1 0 0\n0 1 0\n3 0 1 2\n"),
                "in [-1e+06, 1e+06] mm (limits.extent), got [0, 0, 2e+06] at vertex 0", 10);
  expectRefused(write("bad_number.ply", plyHeader("ascii") + "0 0 zero\n1 0 0\n0 1 0\n3 0 1 2\n"),
                "expected a number for vertex 0 of 3", 10);
}

TEST(PlyLimits, ReadsBothByteOrdersAndOtherElements) {
  for (bool big : {false, true}) {
    const std::string header =
        std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
        " 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nelement edge 1\n"
        "property list ushort uint pair\nend_header\n";
    std::string body;
    const float p[4][3] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
    for (const auto& v : p) body += f32(v[0], big) + f32(v[1], big) + f32(v[2], big) + "\x07";
    body += std::string("\x04") + i32(0, big) + i32(1, big) + i32(2, big) + i32(3, big);
    body += (big ? std::string("\x00\x02", 2) : std::string("\x02\x00", 2)) + i32(0, big) + i32(1, big);
    const auto mesh = loadMesh(write(big ? "quad_big.ply" : "quad_little.ply", header + body));
    EXPECT_EQ(mesh->triangles.size(), 2u) << big;
    EXPECT_EQ(mesh->vertices_mm.size(), 4u) << big;
    EXPECT_EQ(mesh->vertices_mm[2], Eigen::Vector3d(10, 10, 0)) << big;
  }
}

TEST(StlLimits, BinaryCountsAreCheckedAgainstTheSize) {
  expectRefused(write("lying.stl", binaryStl(1000, 2)),
                "expected a binary STL of 84 + 50 x 1000 = 50084 bytes (its header says 1000 triangles), got 184 bytes",
                0);
  expectRefused(write("lying_max.stl", binaryStl(0xffffffffu, 1)), "its header says 4294967295 triangles");
  // A header that starts with "solid" but a size that fits its count: binary.
  const auto mesh = loadMesh(write("solid_binary.stl", binaryStl(3, 3, "solid but binary")));
  EXPECT_EQ(mesh->triangles.size(), 3u);
  // Trailing bytes after the facets a count promises are ignored.
  EXPECT_EQ(loadMesh(write("trailing.stl", binaryStl(2, 2) + "padding"))->triangles.size(), 2u);
  expectRefused(write("nan.stl", binaryStl(1, 1, "x", std::numeric_limits<float>::infinity())),
                "expected finite vertex coordinates");
  expectRefused(write("tiny.stl", "abc"), "got 3 bytes of neither");
}

TEST(StlLimits, AsciiStructure) {
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
      " endloop\nendfacet\n";
  EXPECT_EQ(loadMesh(write("one.stl", "solid one\n" + facet + "endsolid one\n"))->triangles.size(), 1u);
  expectRefused(write("open.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"),
                "expected endloop for this outer loop, got the end of the file", 3);
  expectRefused(write("outside.stl", "solid x\nvertex 0 0 0\n"), "expected vertex inside outer loop", 2);
  expectRefused(write("two.stl", "solid x\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
                "expected at least 3 vertices in a facet, got 2", 5);
  expectRefused(write("nan_ascii.stl", "solid x\nouter loop\nvertex 0 0 nan\n"), "expected finite vertex coordinates",
                3);
  expectRefused(write("word.stl", "solid x\nfacett normal 0 0 1\n"), "expected an ASCII STL keyword", 2);
}

TEST(ObjLimits, ReferencesAndCoordinates) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  EXPECT_EQ(loadMesh(write("quad.obj", v + "f 1/1/1 2/2/2 3//3 4\n"))->triangles.size(), 2u);
  EXPECT_EQ(loadMesh(write("relative.obj", v + "f -4 -3 -2 -1\n"))->triangles.size(), 2u);
  expectRefused(write("index_big.obj", v + "f 1 2 5\n"), "expected vertex indices below 4, got 4 (reference 5)", 5);
  expectRefused(write("index_zero.obj", v + "f 0 1 2\n"), "expected vertex references", 5);
  expectRefused(write("relative_far.obj", v + "f -5 1 2\n"), "within the 4 vertices read so far", 5);
  expectRefused(write("nan.obj", "v 0 nan 0\n"), "expected finite vertex coordinates", 1);
  expectRefused(write("far.obj", "v 0 0 1e300\n"), "(limits.extent)", 1);
  expectRefused(write("huge_index.obj", v + "f 1 2 99999999999999999999\n"), "expected vertex references", 5);
}

TEST(MeshLimits, TrianglesFileSizeAndExtent) {
  const fs::path cube = fs::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes/cube_ascii.stl";
  const fs::path ply = fs::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes/cube.ply";
  const fs::path obj = fs::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes/cube_two_objects.obj";
  MeshLimits few;
  few.triangles = 11;
  for (const auto& file : {cube, ply, obj}) {
    expectRefused(file, "expected at most 11 triangles (limits.mesh_triangles), got more", -1, 1.0, few);
  }
  expectRefused(write("binary_many.stl", binaryStl(12, 12)), "got a binary STL of 12", 0, 1.0, few);
  MeshLimits small;
  small.file_size_bytes = 100;
  expectRefused(cube, "expected a mesh file of at most 9.537e-05 MiB (limits.mesh_file_size)", 0, 1.0, small);
  // The extent applies to coordinates times the scale.
  expectRefused(cube, "(limits.extent)", -1, 1e6);
  MeshLimits wide;
  wide.extent_mm = 1e8;
  EXPECT_EQ(loadMesh(cube, 1e6, wide)->triangles.size(), 12u);
  expectRefused("/dev/zero", "expected a mesh file, got a directory or device");
}

TEST(MeshLimits, EveryFuzzFindingIsRefusedOrReadNeverACrash) {
  // The inputs the fuzz campaign saved (fuzz/regressions/TARGET/, where
  // assimp hung, crashed or aborted on them; docs/reliability.md): each is
  // now either read as a valid mesh or refused with an InputError naming
  // the file. A crash, a hang or another exception fails the test.
  const fs::path root = fs::path(NARROWGAP_SOURCE_DIR) / "fuzz/regressions";
  int tried = 0;
  for (const auto& target : fs::directory_iterator(root)) {
    if (!target.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(target.path())) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".ply" && ext != ".stl" && ext != ".obj") continue;
      ++tried;
      try {
        const auto mesh = loadMesh(entry.path());
        EXPECT_TRUE(mesh != nullptr) << entry.path();
      } catch (const InputError& e) {
        EXPECT_EQ(e.file(), entry.path().string()) << e.what();
      }
    }
  }
  EXPECT_GE(tried, 7) << "the saved findings are missing from " << root;
}

}  // namespace
}  // namespace narrowgap
