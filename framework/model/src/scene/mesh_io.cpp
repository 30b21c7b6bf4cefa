#include "narrowgap/scene/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "mesh_readers.h"
#include "narrowgap/error.h"

namespace narrowgap {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string mib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g MiB", static_cast<double>(bytes) / (1u << 20));
  return text;
}

// Existence, type, extension, emptiness, size limit, permissions: the file's
// size in bytes.
std::uint64_t checkReadable(const std::filesystem::path& file, const std::string& name, const MeshLimits& limits) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status))
    throw InputError(name, 0, "", "expected an existing mesh file, got no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(name, 0, "", "expected a mesh file, got a directory or device");
  const std::string ext = lowerExtension(file);
  if (ext != ".stl" && ext != ".obj" && ext != ".ply") {
    throw InputError(name, 0, "", "expected an STL, OBJ or PLY mesh (.stl, .obj, .ply), got extension \"" + ext + "\"");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, 0, "", "expected a readable mesh file, got: " + ec.message());
  if (size == 0) throw InputError(name, 0, "", "expected a mesh, got an empty file");
  if (size > limits.file_size_bytes) {
    throw InputError(name, 0, "",
                     "expected a mesh file of at most " + mib(limits.file_size_bytes) +
                         " (limits.mesh_file_size), got " + mib(size));
  }
  std::ifstream probe(file, std::ios::binary);
  if (!probe) throw InputError(name, 0, "", "expected a readable mesh file, got one that cannot be opened");
  return size;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t positionHash(const Eigen::Vector3d& p) {
  std::uint64_t h = 0;
  for (int k = 0; k < 3; ++k) {
    const double c = p[k] + 0.0;  // -0 and +0 are the same position
    std::uint64_t bits = 0;
    std::memcpy(&bits, &c, sizeof(bits));
    h = mix(h ^ bits);
  }
  return h;
}

// Welds vertices at exactly the same position (STL repeats each vertex per
// facet; a file's objects share vertices) so that a closed surface is one
// connected mesh; vertices are numbered in the order they first appear, and
// triangles with a repeated vertex (they bound nothing) are dropped. The
// positions go into an open-addressing hash table (linear probing, at most
// half full): linear in the vertices, where a sort was n log n.
void weld(const mesh_detail::RawMesh& raw, TriangleMesh* out) {
  const std::size_t n = raw.vertices_mm.size();
  constexpr std::uint32_t kEmpty = 0xffffffffu;
  std::size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  const std::size_t mask = capacity - 1;
  std::vector<std::uint32_t> table(capacity, kEmpty);
  std::vector<std::uint32_t> first(n);  // the first raw vertex at the same position
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3d& p = raw.vertices_mm[v];
    std::size_t slot = positionHash(p) & mask;
    while (table[slot] != kEmpty && raw.vertices_mm[table[slot]] != p) slot = (slot + 1) & mask;
    if (table[slot] == kEmpty) table[slot] = static_cast<std::uint32_t>(v);
    first[v] = table[slot];
  }
  std::vector<int> index(n, -1);
  for (std::size_t v = 0; v < n; ++v) {
    if (index[first[v]] < 0) {
      index[first[v]] = static_cast<int>(out->vertices_mm.size());
      out->vertices_mm.push_back(raw.vertices_mm[first[v]]);
    }
    index[v] = index[first[v]];
  }
  out->triangles.reserve(raw.corners.size() / 3);
  for (std::size_t c = 0; c + 2 < raw.corners.size(); c += 3) {
    const Eigen::Vector3i t(index[raw.corners[c]], index[raw.corners[c + 1]], index[raw.corners[c + 2]]);
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out->triangles.push_back(t);
  }
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file, double scale,
                                             const MeshLimits& limits) {
  const std::string name = file.string();
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError(name, 0, "scale", "expected a scale > 0, got " + std::to_string(scale));
  }
  mesh_detail::ReadContext context;
  context.file = file;
  context.name = name;
  context.size = checkReadable(file, name, limits);
  context.scale = scale;
  context.limits = limits;

  const std::string ext = lowerExtension(file);
  const mesh_detail::RawMesh raw = ext == ".stl"   ? mesh_detail::readStl(context)
                                   : ext == ".ply" ? mesh_detail::readPly(context)
                                                   : mesh_detail::readObj(context);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = name;
  weld(raw, mesh.get());
  if (mesh->triangles.empty()) {
    throw InputError(name, 0, "", "expected a mesh with at least one (non-degenerate) triangle, got none");
  }
  return mesh;
}

void writeBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");

  // The header must not start with "solid", or readers take the file for ASCII STL.
  std::array<char, 80> header{};
  const char kHeader[] = "binary STL written by narrowgap, millimetres";
  std::memcpy(header.data(), kHeader, sizeof(kHeader) - 1);
  out.write(header.data(), header.size());

  auto put_u32 = [&](std::uint32_t v) {
    const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                                static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
    out.write(reinterpret_cast<const char*>(b), 4);
  };
  auto put_f32 = [&](double v) {
    const float f = static_cast<float>(v);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, 4);
    put_u32(bits);
  };
  auto put_vec = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put_f32(v[i]);
  };

  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_mm.at(t[0]);
    const Eigen::Vector3d& b = mesh.vertices_mm.at(t[1]);
    const Eigen::Vector3d& c = mesh.vertices_mm.at(t[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    put_vec(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
    put_vec(a);
    put_vec(b);
    put_vec(c);
    const char attribute[2] = {0, 0};
    out.write(attribute, 2);
  }
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace narrowgap
