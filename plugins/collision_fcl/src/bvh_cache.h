// The meshes' bounding-volume trees cached on disk, so that the second run of
// a big scene loads in a fraction of the build time (a tree takes about
// 1 us a triangle to build; reading one back is a copy, 0.2 us).
//
// A cache file holds everything a MeshObstacle derives from its mesh: the
// vertices and triangles, the tree (its nodes and primitive order), the
// normals and the topology flags. It is named by a 64-bit hash of the mesh's
// vertices and triangles (after the study's scale, so scale is in the key),
// this file format's version, FCL's version and the node layout; a file
// holds that key, its counts and a checksum of its contents, and one that
// does not match in every respect is built again and written over. Files are
// written to a temporary name in the folder and renamed into place, so
// concurrent runs never read half a file; they are written by a thread of
// their own while the run goes on (CacheWriter).
//
// The folder: $NARROWGAP_CACHE if set ("off" turns the cache off), else
// $XDG_CACHE_HOME/narrowgap, else $HOME/.cache/narrowgap. narrowgap writes
// only `<key>.fcl-bvh` files there (and their temporaries) and deletes
// nothing; a folder that cannot be written means no caching, never an error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "mesh_obstacle.h"

namespace narrowgap::collision_fcl {

struct BvhCacheSettings {
  bool enabled = false;
  std::size_t min_triangles = 0;  // smaller meshes build faster than they read
  std::filesystem::path folder;
};

// The folder from the environment as above; disabled when `enabled` is false,
// NARROWGAP_CACHE is "off", or no folder can be named.
BvhCacheSettings bvhCacheSettings(bool enabled, std::size_t min_triangles);

// Writes cache files on a thread of its own, in the order asked, so that a
// cold run plans while its trees go to disk (a 1,000,000-triangle tree is a
// file of about 160 MB). Destroying the writer waits for every file; the
// world model owns it, so the files are complete when the world is gone.
class CacheWriter {
 public:
  CacheWriter() = default;
  ~CacheWriter();
  CacheWriter(const CacheWriter&) = delete;
  CacheWriter& operator=(const CacheWriter&) = delete;

  // Queues a file (thread-safe); the obstacle is immutable and kept alive until written.
  void write(std::filesystem::path file, std::shared_ptr<const MeshObstacle> obstacle, std::uint64_t key);
  // Writes the queued files, on the writer's thread, in the order queued;
  // called once, when every tree is built, so that the writing overlaps the
  // planning, not the other meshes' build. Files queued after it, or still
  // queued when the writer is destroyed unstarted, are dropped.
  void start();

 private:
  struct Job {
    std::filesystem::path file;
    std::shared_ptr<const MeshObstacle> obstacle;
    std::uint64_t key = 0;
  };

  std::mutex mutex_;  // guards jobs_ (the builds queue from several threads) and thread_
  std::vector<Job> jobs_;
  std::thread thread_;  // started by start()
};

// The mesh's obstacle from the cache when a valid file holds it, else built
// (and written to the cache, by `writer`, when enabled and the mesh is big
// enough).
std::shared_ptr<const MeshObstacle> loadOrBuildMeshObstacle(const TriangleMesh& mesh, const BvhCacheSettings& cache,
                                                            CacheWriter& writer);

}  // namespace narrowgap::collision_fcl
