// The collision conformance suite: one value-parameterised GoogleTest suite
// that every CollisionWorld backend runs with one line,
//
//   INSTANTIATE_COLLISION_CONFORMANCE(Fcl, narrowgap::conformance::CollisionBackend{"fcl", factory, 1e-6});
//
// in a test linked with narrowgap::conformance_collision (and GTest::gtest_main).
// The cases have closed-form answers (sphere-sphere, capsule-box,
// capsule-cylinder, capsule/box/sphere against a closed box mesh, at separated,
// touching and overlapping poses), plus segment tests, sphere queries, shapes
// inside closed meshes (checked against the backend's declared
// mesh_interior_is_solid), clone(), self distances, max_distance culling and a
// 40-shape body against a mesh and primitive scene compared with a brute-force
// reference. The suite knows nothing of any backend: tolerances travel in the
// parameter, as FCL's own tests do per solver.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "narrowgap/collision_world.h"
#include "narrowgap/options.h"

namespace narrowgap::conformance {

using CollisionWorldFactory = std::function<std::unique_ptr<CollisionWorld>(const CollisionSetup&)>;

struct CollisionBackend {
  std::string name;               // for test names and messages
  CollisionWorldFactory factory;  // builds a world for a scene and a body
  double tolerance_mm = 1e-6;     // |reported - exact| allowed for separated shapes
  // |reported - exact| allowed for penetration depths; negative: tolerance_mm.
  double penetration_tolerance_mm = -1.0;

  double penetrationTolerance() const {
    return penetration_tolerance_mm < 0.0 ? tolerance_mm : penetration_tolerance_mm;
  }
};

inline std::ostream& operator<<(std::ostream& os, const CollisionBackend& backend) { return os << backend.name; }

// A factory that dlopens a plugin library file on its first call, checks its
// descriptor (API major version, collision kind) and calls its
// create_collision with `options`. The library stays loaded for the life of
// the process. A call throws std::runtime_error naming the file when the
// library cannot be used (call_once retries after a throw).
CollisionWorldFactory loadCollisionFactory(const std::string& plugin_file, const PluginOptions& options = {});

// The fixture of every conformance test.
class CollisionConformance : public ::testing::TestWithParam<CollisionBackend> {
 protected:
  const CollisionBackend& backend() const { return GetParam(); }
  std::unique_ptr<CollisionWorld> make(const CollisionSetup& setup) const;
};

// Referenced by INSTANTIATE_COLLISION_CONFORMANCE so that the linker keeps
// the suite's test objects from the static library.
int linkCollisionConformance();

}  // namespace narrowgap::conformance

#define INSTANTIATE_COLLISION_CONFORMANCE(PREFIX, ...)                                    \
  [[maybe_unused]] static const int narrowgap_collision_conformance_link_##PREFIX =       \
      ::narrowgap::conformance::linkCollisionConformance();                               \
  namespace narrowgap::conformance {                                                      \
  INSTANTIATE_TEST_SUITE_P(PREFIX, CollisionConformance, ::testing::Values(__VA_ARGS__)); \
  }                                                                                       \
  static_assert(true, "")
