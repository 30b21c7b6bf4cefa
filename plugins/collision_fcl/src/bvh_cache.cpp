#include "bvh_cache.h"

#include <fcl/config.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

namespace narrowgap::collision_fcl {

// What a cache file holds, in order, each as raw native values:
//   header; vertices (nv x 3 double); triangles (nt x 3 int32);
//   face normals (nt x 3); vertex normals (nv x 3, when oriented);
//   neighbours (nt x 3 int32, when oriented); nodes (nb x (15 double, 3 int32));
//   primitive order (nt x uint32); checksum (uint64) of everything before it.
class MeshObstacleFile {
 public:
  // The obstacle the file holds, or null when it holds no valid one of `mesh`.
  static std::shared_ptr<const MeshObstacle> read(const std::filesystem::path& file, const TriangleMesh& mesh,
                                                  std::uint64_t key);
  static void write(const std::filesystem::path& file, const MeshObstacle& obstacle, std::uint64_t key);

 private:
  static bool fill(const std::filesystem::path& file, const TriangleMesh& mesh, std::uint64_t key, MeshObstacle* out);
};

namespace {

constexpr char kMagic[8] = {'N', 'G', 'F', 'C', 'L', 'B', 'V', 'H'};
constexpr std::uint32_t kFormat = 5;  // 2: trees fitted by RssFitter; 3: drawn in, nodes hashed by blocks;
                                      // 4: built by buildRssTree, neighbours for edge normals;
                                      // 5: our own tree, pre-order, leaves of up to kLeafTriangles
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kNodeBytes = 15 * sizeof(double) + 3 * sizeof(std::int32_t);
constexpr int kNodesPerBlock = 4096;  // nodes read and written (and hashed) at a time

struct Header {
  char magic[8];
  std::uint32_t format;
  std::uint32_t byte_order;
  std::uint64_t key;
  std::uint64_t vertices, triangles, nodes;
  std::uint8_t closed, oriented, padding[6];
  double box_min[3], box_max[3];
};
static_assert(std::is_trivially_copyable_v<Header>);

// 64-bit FNV-1a over 8-byte words (and the tail bytes): a key and a checksum,
// not a defence against a crafted file (a file only ever comes from us).
class Hash {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h_ = (h_ ^ w) * 0x100000001B3ULL;
      h_ ^= h_ >> 29;
    }
    for (; i < bytes; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ULL;
  }
  template <typename T>
  void addVector(const std::vector<T>& v) {
    add(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

std::uint64_t meshKey(const TriangleMesh& mesh) {
  Hash h;
  const std::string version = std::string("narrowgap fcl bvh ") + std::to_string(kFormat) + " fcl " + FCL_VERSION +
                              " node " + std::to_string(sizeof(RssNode));
  h.add(version.data(), version.size());
  const std::uint64_t counts[2] = {mesh.vertices_mm.size(), mesh.triangles.size()};
  h.add(counts, sizeof(counts));
  h.addVector(mesh.vertices_mm);
  h.addVector(mesh.triangles);
  return h.value();
}

std::string hex(std::uint64_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[i] = kDigits[v & 0xF];
  return s;
}

// Reads and writes through one checksum.
class Reader {
 public:
  explicit Reader(std::ifstream& in) : in_(in) {}
  template <typename T>
  bool get(T* data, std::size_t count) {
    const std::size_t bytes = count * sizeof(T);
    if (!in_.read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(bytes))) return false;
    hash_.add(data, bytes);
    return true;
  }
  std::uint64_t checksum() const { return hash_.value(); }

 private:
  std::ifstream& in_;
  Hash hash_;
};

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <typename T>
  void put(const T* data, std::size_t count) {
    const std::size_t bytes = count * sizeof(T);
    out_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    hash_.add(data, bytes);
  }
  std::uint64_t checksum() const { return hash_.value(); }

 private:
  std::ofstream& out_;
  Hash hash_;
};

// A node as 15 doubles (the axes column by column, To, l, r) and three
// int32 (first child, first primitive, primitive count), unaligned.
void packNode(const RssNode& n, unsigned char* bytes) {
  double d[15];
  std::int32_t k[3];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d[3 * c + r] = n.bv.axis(r, c);
  for (int i = 0; i < 3; ++i) d[9 + i] = n.bv.To[i];
  d[12] = n.bv.l[0];
  d[13] = n.bv.l[1];
  d[14] = n.bv.r;
  k[0] = n.first_child;
  k[1] = n.first_primitive;
  k[2] = n.num_primitives;
  std::memcpy(bytes, d, sizeof(d));
  std::memcpy(bytes + sizeof(d), k, sizeof(k));
}

void unpackNode(const unsigned char* bytes, RssNode& n) {
  double d[15];
  std::int32_t k[3];
  std::memcpy(d, bytes, sizeof(d));
  std::memcpy(k, bytes + sizeof(d), sizeof(k));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) n.bv.axis(r, c) = d[3 * c + r];
  for (int i = 0; i < 3; ++i) n.bv.To[i] = d[9 + i];
  n.bv.l[0] = d[12];
  n.bv.l[1] = d[13];
  n.bv.r = d[14];
  n.first_child = k[0];
  n.first_primitive = k[1];
  n.num_primitives = k[2];
}

std::uintmax_t expectedSize(const Header& h) {
  const std::uintmax_t nv = h.vertices, nt = h.triangles;
  std::uintmax_t size = sizeof(Header) + nv * sizeof(Vec3) + nt * sizeof(Eigen::Vector3i) + nt * sizeof(Vec3);
  if (h.oriented) size += nv * sizeof(Vec3) + nt * sizeof(Eigen::Vector3i);
  return size + h.nodes * kNodeBytes + nt * sizeof(std::uint32_t) + sizeof(std::uint64_t);
}

// A tree's node links must stay inside the arrays, or a query would read
// past them, and point forward, or it would loop: an inner node's children
// (i + 1 and first_child, after it), a leaf's triangles (first_child = -1, at
// most kLeafTriangles), every node's range of the primitive order.
bool nodesInRange(const std::vector<RssNode>& nodes, int nt) {
  const int nb = static_cast<int>(nodes.size());
  for (int i = 0; i < nb; ++i) {
    const RssNode& n = nodes[i];
    if (n.first_primitive < 0 || n.num_primitives < 1 || n.first_primitive > nt - n.num_primitives) return false;
    if (n.first_child < 0 ? n.first_child != -1 || n.num_primitives > kLeafTriangles
                          : i + 1 >= nb || n.first_child <= i + 1 || n.first_child >= nb) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::shared_ptr<const MeshObstacle> MeshObstacleFile::read(const std::filesystem::path& file, const TriangleMesh& mesh,
                                                           std::uint64_t key) {
  std::shared_ptr<MeshObstacle> out(new MeshObstacle());
  if (!fill(file, mesh, key, out.get())) return nullptr;
  return out;
}

bool MeshObstacleFile::fill(const std::filesystem::path& file, const TriangleMesh& mesh, std::uint64_t key,
                            MeshObstacle* out) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return false;
  std::ifstream in(file, std::ios::binary);
  Header h{};
  Reader r(in);
  if (!in || !r.get(&h, 1)) return false;
  const std::size_t nv = mesh.vertices_mm.size(), nt = mesh.triangles.size();
  if (std::memcmp(h.magic, kMagic, 8) != 0 || h.format != kFormat || h.byte_order != kByteOrder || h.key != key ||
      h.vertices != nv || h.triangles != nt || h.nodes < 1 || h.nodes > 2 * nt - 1 || h.closed > 1 ||
      h.oriented > h.closed || size != expectedSize(h)) {
    return false;
  }
  out->vertices_.resize(nv);
  out->triangles_.resize(nt);
  out->face_normals_.resize(nt);
  if (!r.get(out->vertices_.data(), nv) || !r.get(out->triangles_.data(), nt)) return false;
  // The key is a hash: the mesh itself must be the one stored.
  if (out->vertices_ != mesh.vertices_mm || out->triangles_ != mesh.triangles) return false;
  if (!r.get(out->face_normals_.data(), nt)) return false;
  if (h.oriented) {
    out->vertex_normals_.resize(nv);
    out->neighbours_.resize(nt);
    if (!r.get(out->vertex_normals_.data(), nv) || !r.get(out->neighbours_.data(), nt)) return false;
  }
  const int nb = static_cast<int>(h.nodes);
  out->tree_.nodes.resize(static_cast<std::size_t>(nb));
  out->tree_.order.resize(nt);
  std::vector<unsigned char> block(kNodesPerBlock * kNodeBytes);
  for (int first = 0; first < nb; first += kNodesPerBlock) {
    const int count = std::min(kNodesPerBlock, nb - first);
    if (!r.get(block.data(), static_cast<std::size_t>(count) * kNodeBytes)) return false;
    for (int i = 0; i < count; ++i) unpackNode(&block[i * kNodeBytes], out->tree_.nodes[first + i]);
  }
  if (!r.get(out->tree_.order.data(), nt)) return false;
  const std::uint64_t checksum = r.checksum();
  std::uint64_t stored = 0;
  if (!in.read(reinterpret_cast<char*>(&stored), sizeof(stored)) || stored != checksum) return false;
  if (!nodesInRange(out->tree_.nodes, static_cast<int>(nt))) return false;
  for (const unsigned t : out->tree_.order) {
    if (t >= nt) return false;
  }
  for (const Eigen::Vector3i& n : out->neighbours_) {
    if ((n.array() < 0).any() || (n.array() >= static_cast<int>(nt)).any()) return false;
  }
  out->closed_ = h.closed != 0;
  out->oriented_ = h.oriented != 0;
  out->box_min_ = Vec3(h.box_min[0], h.box_min[1], h.box_min[2]);
  out->box_max_ = Vec3(h.box_max[0], h.box_max[1], h.box_max[2]);
  return true;
}

void MeshObstacleFile::write(const std::filesystem::path& file, const MeshObstacle& o, std::uint64_t key) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return;
  std::random_device device;
  const std::filesystem::path scratch =
      file.parent_path() / (file.filename().string() + "." + std::to_string(::getpid()) + "." + hex(device()) + ".tmp");
  {
    std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
    if (!out) return;
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.format = kFormat;
    h.byte_order = kByteOrder;
    h.key = key;
    h.vertices = o.vertices_.size();
    h.triangles = o.triangles_.size();
    h.nodes = o.tree_.nodes.size();
    h.closed = o.closed_ ? 1 : 0;
    h.oriented = o.oriented_ ? 1 : 0;
    for (int i = 0; i < 3; ++i) {
      h.box_min[i] = o.box_min_[i];
      h.box_max[i] = o.box_max_[i];
    }
    Writer w(out);
    w.put(&h, 1);
    w.put(o.vertices_.data(), o.vertices_.size());
    w.put(o.triangles_.data(), o.triangles_.size());
    w.put(o.face_normals_.data(), o.face_normals_.size());
    if (o.oriented_) {
      w.put(o.vertex_normals_.data(), o.vertex_normals_.size());
      w.put(o.neighbours_.data(), o.neighbours_.size());
    }
    const std::vector<RssNode>& nodes = o.tree_.nodes;
    std::vector<unsigned char> block(kNodesPerBlock * kNodeBytes);
    const int nb = static_cast<int>(h.nodes);
    for (int first = 0; first < nb; first += kNodesPerBlock) {
      const int count = std::min(kNodesPerBlock, nb - first);
      for (int i = 0; i < count; ++i) packNode(nodes[first + i], &block[i * kNodeBytes]);
      w.put(block.data(), static_cast<std::size_t>(count) * kNodeBytes);
    }
    w.put(o.tree_.order.data(), o.tree_.order.size());
    const std::uint64_t checksum = w.checksum();
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
    out.close();
    if (!out) {
      std::filesystem::remove(scratch, ec);
      return;
    }
  }
  std::filesystem::rename(scratch, file, ec);
  if (ec) std::filesystem::remove(scratch, ec);
}

BvhCacheSettings bvhCacheSettings(bool enabled, std::size_t min_triangles) {
  BvhCacheSettings s;
  s.min_triangles = min_triangles;
  if (!enabled) return s;
  const char* cache = std::getenv("NARROWGAP_CACHE");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (cache && *cache) {
    if (std::string(cache) == "off") return s;
    s.folder = cache;
  } else if (xdg && *xdg) {
    s.folder = std::filesystem::path(xdg) / "narrowgap";
  } else if (home && *home) {
    s.folder = std::filesystem::path(home) / ".cache" / "narrowgap";
  } else {
    return s;
  }
  s.enabled = true;
  return s;
}

CacheWriter::~CacheWriter() {
  if (thread_.joinable()) thread_.join();
}

void CacheWriter::write(std::filesystem::path file, std::shared_ptr<const MeshObstacle> obstacle, std::uint64_t key) {
  std::lock_guard<std::mutex> lock(mutex_);
  jobs_.push_back({std::move(file), std::move(obstacle), key});
}

void CacheWriter::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable() || jobs_.empty()) return;
  try {
    thread_ = std::thread([jobs = std::move(jobs_)] {
      for (const Job& job : jobs) {
        try {
          MeshObstacleFile::write(job.file, *job.obstacle, job.key);
        } catch (...) {
          // A cache that cannot be written means no caching, never an error (write removes its scratch file).
        }
      }
    });
  } catch (const std::system_error&) {
    // No thread to be had: the files are skipped, as when the folder cannot be written.
  }
  jobs_.clear();
}

std::shared_ptr<const MeshObstacle> loadOrBuildMeshObstacle(const TriangleMesh& mesh, const BvhCacheSettings& cache,
                                                            CacheWriter& writer) {
  if (!cache.enabled || mesh.triangles.size() < std::max<std::size_t>(cache.min_triangles, 1)) {
    return std::make_shared<const MeshObstacle>(mesh);
  }
  const std::uint64_t key = meshKey(mesh);
  const std::filesystem::path file = cache.folder / (hex(key) + ".fcl-bvh");
  if (auto cached = MeshObstacleFile::read(file, mesh, key)) return cached;
  auto built = std::make_shared<const MeshObstacle>(mesh);
  writer.write(file, built, key);
  return built;
}

}  // namespace narrowgap::collision_fcl
