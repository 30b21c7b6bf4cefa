#include "narrowgap/scene/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

#include "narrowgap/error.h"

namespace narrowgap {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Checks what assimp reports badly or not at all: existence, type, emptiness, permissions.
void checkReadable(const std::filesystem::path& file, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(name, 0, "", "expected an existing mesh file, got no such file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(name, 0, "", "expected a mesh file, got a directory or device");
  const std::string ext = lowerExtension(file);
  if (ext != ".stl" && ext != ".obj" && ext != ".ply") {
    throw InputError(name, 0, "", "expected an STL, OBJ or PLY mesh (.stl, .obj, .ply), got extension \"" + ext + "\"");
  }
  if (std::filesystem::file_size(file, ec) == 0) throw InputError(name, 0, "", "expected a mesh, got an empty file");
  std::ifstream probe(file, std::ios::binary);
  if (!probe) throw InputError(name, 0, "", "expected a readable mesh file, got one that cannot be opened");
}

// Welds vertices at exactly the same position (STL repeats each vertex per
// facet; a file's objects share vertices) so that a closed surface is one
// connected mesh.
class MeshBuilder {
 public:
  MeshBuilder(TriangleMesh* out, const std::string& name) : out_(out), name_(name) {}

  // Appends the triangles of `node` and its children, placed by their transforms and scaled.
  void add(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) addMesh(*scene.mMeshes[node.mMeshes[m]], transform, scale);
    for (unsigned c = 0; c < node.mNumChildren; ++c) add(scene, *node.mChildren[c], transform, scale);
  }

 private:
  void addMesh(const aiMesh& mesh, const aiMatrix4x4& transform, double scale) {
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      const std::array<double, 3> key = {scale * p.x, scale * p.y, scale * p.z};
      const auto [it, inserted] = welded_.emplace(key, static_cast<int>(out_->vertices_mm.size()));
      if (inserted) out_->vertices_mm.emplace_back(key[0], key[1], key[2]);
      index[v] = it->second;
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the importer
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices) {
          throw InputError(name_, 0, "",
                           "expected vertex indices below " + std::to_string(mesh.mNumVertices) + ", got " +
                               std::to_string(face.mIndices[k]));
        }
        t[k] = index[face.mIndices[k]];
      }
      // A triangle with a repeated vertex bounds nothing (truncated files produce them).
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out_->triangles.push_back(t);
    }
  }

  TriangleMesh* out_;
  const std::string& name_;
  std::map<std::array<double, 3>, int> welded_;
};

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file, double scale) {
  const std::string name = file.string();
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError(name, 0, "scale", "expected a scale > 0, got " + std::to_string(scale));
  }
  checkReadable(file, name);

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string format = lowerExtension(file).substr(1);
    std::transform(format.begin(), format.end(), format.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    const std::string reason = importer.GetErrorString();
    throw InputError(name, 0, "",
                     "expected a valid " + format + " mesh, got a corrupt file" +
                         (reason.empty() ? std::string() : " (assimp: " + reason + ")"));
  }

  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = name;
  MeshBuilder(mesh.get(), name).add(*scene, *scene->mRootNode, aiMatrix4x4(), scale);
  if (mesh->triangles.empty()) {
    throw InputError(name, 0, "", "expected a mesh with at least one (non-degenerate) triangle, got none");
  }
  for (const auto& v : mesh->vertices_mm) {
    if (!v.allFinite()) throw InputError(name, 0, "", "expected finite vertex coordinates, got inf or nan");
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
