// The options of the `fcl` collision backend (the `options:` map of its
// stack entry in a study), with their defaults.
#pragma once

#include "narrowgap/collision_backend.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_fcl {

// `broadphase` (default true: an obstacle box tree) and `solid_meshes`
// (default true), as CollisionBackendOptions documents, and:
struct Options : CollisionBackendOptions {
  // Meshes' bounding-volume trees cached on disk (bvh_cache.h: the folder is
  // $NARROWGAP_CACHE, else ~/.cache/narrowgap), for meshes of at least
  // bvh_cache_min_triangles triangles (smaller ones build faster than they read).
  bool bvh_cache = true;
  int bvh_cache_min_triangles = 20000;

  // Throws OptionsError naming the first field outside its range.
  void validate() const;
};

// The table of ranged options: visit(key, field, lo, hi) for each.
template <typename O, typename Visit>
void rangedOptions(O& o, Visit&& visit) {
  visit("bvh_cache_min_triangles", o.bvh_cache_min_triangles, 0, 2000000000);
}

// Reads every key once, validates, refuses keys it did not read.
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::collision_fcl
