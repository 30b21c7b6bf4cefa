// fcl-specific tests: options, the FCL traps of NOTES.md (touching shapes
// under distance queries, shape-mesh order, meshes in the body), box pairs
// that go through FCL, open meshes, and the broad phase against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backend_cases.h"
#include "narrowgap/conformance/collision_builders.h"
#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_tests {
namespace {

const std::string kPlugin = NARROWGAP_FCL_PLUGIN_FILE;

TEST(FclOptions, UnknownAndMalformedOptionsAreRejected) {
  expectUnknownAndMalformedOptionsRejected(kPlugin, "broadphse", "broadphase");
}

TEST(FclOptions, SolidMeshesOffTreatsClosedMeshesAsSurfaces) {
  expectSolidMeshesOffTreatsClosedMeshesAsSurfaces(kPlugin, 1e-9);
}

TEST(FclMeshes, OpenMeshIsASurfaceEvenWhenSolidIsOn) {
  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 1);
  mesh->triangles.pop_back();  // a hole: no longer closed
  auto scene = sceneOf({{"open", Shape::triangleMesh(mesh), at(Vector3d::Zero())}});
  auto world = makeWorld(kPlugin, scene, bodyOf({Shape::sphere(5.0)}));
  const ShapeDistance d = only(*world, at(Vector3d(0, 0, 10)));
  EXPECT_GT(d.distance_mm, 0.0);
  EXPECT_NEAR(
      d.distance_mm,
      conformance::segmentMeshDistance(Vector3d(0, 0, 10), Vector3d(0, 0, 10), *mesh, Isometry3d::Identity()) - 5.0,
      1e-9);
}

TEST(FclMeshes, InwardWoundClosedMeshIsStillSolid) {
  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 2);
  for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
  auto scene = sceneOf({{"inverted", Shape::triangleMesh(mesh), at(Vector3d::Zero())}});
  auto world = makeWorld(kPlugin, scene, bodyOf({Shape::capsule(3.0, 20.0)}));
  EXPECT_NEAR(only(*world, at(Vector3d(0, 0, 80))).distance_mm, 80.0 - 50.0 - 10.0 - 3.0, 1e-9);
  EXPECT_LT(only(*world, at(Vector3d(0, 0, 10))).distance_mm, -3.0);
}

// NOTES.md: touching shapes abort FCL's signed distance (assert(index != -1)).
TEST(FclTraps, TouchingShapesDoNotAbort) {
  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 2);
  auto scene = sceneOf({{"shell", Shape::triangleMesh(mesh), at(Vector3d::Zero())},
                        {"block", Shape::box(Vector3d(50, 50, 50)), at(Vector3d(300, 0, 0))},
                        {"drum", Shape::cylinder(20, 60), at(Vector3d(-300, 0, 0))}});
  auto body = bodyOf({Shape::box(Vector3d(20, 20, 20))});
  auto world = makeWorld(kPlugin, scene, body);
  // Face to face on the mesh, on the box, on the cylinder's cap; a corner on a mesh vertex.
  EXPECT_NEAR(only(*world, at(Vector3d(0, 0, 60))).distance_mm, 0.0, 1e-6);
  EXPECT_NEAR(only(*world, at(Vector3d(300, 0, 35))).distance_mm, 0.0, 1e-6);
  EXPECT_NEAR(only(*world, at(Vector3d(-300, 0, 40))).distance_mm, 0.0, 1e-6);
  EXPECT_NEAR(only(*world, at(Vector3d(60, 60, 60))).distance_mm, 0.0, 1e-6);
  // Spheres and capsules touching a mesh at a face, an edge and a vertex.
  auto round = makeWorld(kPlugin, scene, bodyOf({Shape::capsule(5.0, 30.0)}));
  EXPECT_NEAR(only(*round, at(Vector3d(0, 0, 50 + 5 + 15))).distance_mm, 0.0, 1e-9);
  EXPECT_NEAR(only(*round, at(Vector3d(55, 0, 50), M_PI / 2, Vector3d::UnitX())).distance_mm, 0.0, 1e-9);
  const Vector3d corner(50, 50, 50);
  const Vector3d out = Vector3d(1, 1, 1).normalized();
  EXPECT_NEAR(only(*round, at(corner + (5.0 + 15.0) * out, std::acos(out.z()), Vector3d(-1, 1, 0))).distance_mm, 0.0,
              1e-9);
}

TEST(FclTraps, BoxPairsThroughFclAreExact) {
  auto scene = sceneOf({{"block", Shape::box(Vector3d(100, 80, 60)), at(Vector3d::Zero(), 0.3, Vector3d(1, 2, 0))},
                        {"drum", Shape::cylinder(20, 60), at(Vector3d(0, 0, -500))}});
  auto world = makeWorld(kPlugin, scene, bodyOf({Shape::box(Vector3d(20, 20, 20))}));
  const Isometry3d& X_WO = scene->obstacles[0].X_WO;
  for (double gap : {5.0, 0.5, -3.0}) {
    const ShapeDistance d = only(*world, X_WO * at(Vector3d(10, 5, 30 + 10 + gap), 0.2));
    EXPECT_NEAR(d.distance_mm, gap, 1e-6) << "box on box, gap " << gap;
    EXPECT_NEAR(d.normal_W.dot(X_WO.linear().col(2)), 1.0, 1e-6) << "gap " << gap;
    EXPECT_NEAR(d.normal_W.dot(d.p_W_shape - d.p_W_obstacle), d.distance_mm, 1e-6);
  }
  for (double gap : {4.0, -2.0}) {
    const ShapeDistance d = only(*world, at(Vector3d(0, 0, -500 + 30 + 10 + gap)));
    EXPECT_NEAR(d.distance_mm, gap, 1e-6) << "box on drum, gap " << gap;
  }
}

TEST(FclTraps, MeshesInTheBodyAndBadInputThrowInsteadOfAborting) { expectBadGeometryThrows(kPlugin); }

TEST(FclQueries, DegenerateAndEmptyQueries) { expectEmptySceneAndPointQueries(kPlugin, 1e-9); }

TEST(FclBroadphase, BroadphaseAgreesWithBruteForce) {
  auto scene = conformance::makeTestScene(2000);
  auto body = conformance::makeTestBody();
  PluginOptions brute;
  brute.set("broadphase", "false");
  auto fast = makeWorld(kPlugin, scene, body);
  auto slow = makeWorld(kPlugin, scene, body, brute);
  std::mt19937 rng(3);
  std::vector<ShapeDistance> a;
  std::vector<ShapeDistance> b;
  for (int k = 0; k < 10; ++k) {
    const auto X = conformance::randomPoses(*body, scene->workspace, rng);
    fast->setBodyPoses(X);
    slow->setBodyPoses(X);
    DistanceQuery query;
    query.max_distance_mm = k % 2 ? 30.0 : std::numeric_limits<double>::infinity();
    fast->bodyDistances(query, a);
    slow->bodyDistances(query, b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].shape, b[i].shape);
      EXPECT_NEAR(a[i].distance_mm, b[i].distance_mm, 1e-9);
    }
    for (const auto& s : X) {
      const Vector3d p = s.translation();
      EXPECT_EQ(fast->sphereFree(p, 15.0), slow->sphereFree(p, 15.0));
      EXPECT_NEAR(fast->sphereDistance(p, 15.0), slow->sphereDistance(p, 15.0), 1e-9);
      const Vector3d q = p + s.linear().col(2) * 200.0;
      EXPECT_EQ(fast->segmentHits(p, q), slow->segmentHits(p, q));
    }
  }
}

}  // namespace
}  // namespace narrowgap::collision_tests
