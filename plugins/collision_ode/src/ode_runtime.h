// ODE's process and thread set-up, done inside the plugin so that the host
// never sees ODE.
//
// - dInitODE2 runs once per process (std::call_once), on the first world.
//   dCloseODE is never called: the plugin library is never unloaded and
//   worlds may be destroyed in any thread and any order.
// - Every thread that calls into ODE first calls OdeThread::ensure(), which
//   runs dAllocateODEDataForThread once for that thread and frees the data
//   (dCleanupODEAllDataForThread) when the thread ends.
// - ODE's error and debug handlers are replaced by ones that throw
//   std::runtime_error: an ODE assertion must not abort the host.
// - Debian's ODE is built without ODE_EXT_mt_collisions: the trimesh
//   colliders share one global cache, so colliding trimeshes from two
//   threads at once is a data race. Every dCollide that can involve a
//   trimesh, and every geom creation or destruction, holds meshLock().
//   Primitive pairs run unlocked (ODE's primitive colliders are pure
//   functions of their geoms, and each world has its own geoms).
#pragma once

#include <mutex>

namespace narrowgap::collision_ode {

class OdeThread {
 public:
  // Initialises ODE for the process (once) and for the calling thread (once).
  static void ensure();
};

// The lock around ODE's process-wide trimesh collider state.
std::mutex& meshLock();

}  // namespace narrowgap::collision_ode
