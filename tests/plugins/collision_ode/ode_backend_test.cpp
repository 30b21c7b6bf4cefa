// ode-specific tests: options, clones queried from parallel threads (ODE's
// per-thread data and its non-thread-safe trimesh colliders), the accuracy of
// distances to meshes against the brute-force reference, the cases ODE has
// no collider for, and bad input that must throw instead of aborting.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "backend_cases.h"
#include "narrowgap/conformance/collision_builders.h"
#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"
#include "narrowgap/options.h"

namespace narrowgap::collision_tests {
namespace {

const std::string kPlugin = NARROWGAP_ODE_PLUGIN_FILE;

TEST(OdeOptions, UnknownAndMalformedOptionsAreRejected) {
  expectUnknownAndMalformedOptionsRejected(kPlugin, "margn_mm", "margin_mm");
  auto scene = sceneOf({{"ball", Shape::sphere(10.0), at(Vector3d::Zero())}});
  auto body = bodyOf({Shape::sphere(1.0)});
  PluginOptions negative;
  negative.set("margin_mm", "-5");
  EXPECT_THROW(makeWorld(kPlugin, scene, body, negative), OptionsError);
  PluginOptions fine;
  fine.set("margin_mm", "5");
  fine.set("broadphase", "false");
  EXPECT_NO_THROW(makeWorld(kPlugin, scene, body, fine));
}

TEST(OdeOptions, SolidMeshesOffTreatsClosedMeshesAsSurfaces) {
  expectSolidMeshesOffTreatsClosedMeshesAsSurfaces(kPlugin, 1e-5);
}

// The margin option only sets where the search starts: answers are the same.
TEST(OdeOptions, MarginDoesNotChangeAnswers) {
  auto scene = conformance::makeTestScene(1000);
  auto body = conformance::makeTestBody();
  PluginOptions small;
  small.set("margin_mm", "0.5");
  PluginOptions large;
  large.set("margin_mm", "400");
  auto a = makeWorld(kPlugin, scene, body, small);
  auto b = makeWorld(kPlugin, scene, body, large);
  std::mt19937 rng(17);
  std::vector<ShapeDistance> da, db;
  for (int k = 0; k < 4; ++k) {
    const auto X = conformance::randomPoses(*body, scene->workspace, rng);
    a->setBodyPoses(X);
    b->setBodyPoses(X);
    a->bodyDistances(DistanceQuery{}, da);
    b->bodyDistances(DistanceQuery{}, db);
    ASSERT_EQ(da.size(), db.size());
    for (std::size_t i = 0; i < da.size(); ++i) EXPECT_NEAR(da[i].distance_mm, db[i].distance_mm, 1e-5) << i;
  }
}

// ODE's sphere-trimesh depth is projected on the face normal (short near
// edges and vertices) and capsule-trimesh depths come from a separating-axis
// test; the backend uses neither. Measured here against the brute-force
// reference: every separated capsule and sphere within 1e-5 mm.
TEST(OdeMeshes, DistancesToMeshesMatchTheReference) {
  auto torus = conformance::makeTorusMesh(120.0, 35.0, 40, 20);
  auto sphere = conformance::makeSphereMesh(60.0, 24, 12);
  auto scene = sceneOf({{"torus", Shape::triangleMesh(torus), at(Vector3d(0, 0, 0), 0.4, Vector3d(1, 0, 0))},
                        {"ball", Shape::triangleMesh(sphere), at(Vector3d(0, 300, 0))}});
  auto body = bodyOf({Shape::capsule(6.0, 50.0), Shape::sphere(8.0)});
  PluginOptions surface;  // the reference cannot tell the inside of a torus
  surface.set("solid_meshes", "false");
  auto world = makeWorld(kPlugin, scene, body, surface);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-250.0, 400.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  double worst = 0.0;
  int compared = 0;
  std::vector<ShapeDistance> out;
  for (int k = 0; k < 200; ++k) {
    const std::vector<Isometry3d> X = {
        at(Vector3d(u(rng), u(rng), u(rng) * 0.5), angle(rng), Vector3d(u(rng), u(rng), 1)),
        at(Vector3d(u(rng), u(rng), u(rng) * 0.5))};
    world->setBodyPoses(X);
    world->bodyDistances(DistanceQuery{}, out);
    ASSERT_EQ(out.size(), 2u);
    for (int s = 0; s < 2; ++s) {
      const auto axis = conformance::worldAxis(body->shapes[s].shape, X[s]);
      double ref = std::numeric_limits<double>::infinity();
      bool overlap = false;
      for (const auto& o : scene->obstacles) {
        bool o_overlap = false;
        ref = std::min(ref, conformance::referenceDistance(axis, o, false, &o_overlap));
        overlap = overlap || o_overlap;
      }
      if (overlap) continue;
      ++compared;
      worst = std::max(worst, std::abs(out[s].distance_mm - ref));
      EXPECT_NEAR(out[s].distance_mm, ref, 1e-5) << "pose " << k << " shape " << s;
    }
  }
  EXPECT_GT(compared, 300);
  RecordProperty("max_mesh_error_mm", std::to_string(worst));
}

// No capsule-cylinder collider in Debian's ODE (no libccd): the axis search
// must still be exact, also for a box body shape's edges.
TEST(OdeGaps, CapsuleAndBoxAgainstCylinder) {
  auto scene = sceneOf({{"drum", Shape::cylinder(20.0, 80.0), at(Vector3d::Zero())}});
  auto world = makeWorld(kPlugin, scene, bodyOf({Shape::capsule(5.0, 40.0)}));
  // Lying across the side at 7 mm, tilted along the axis; standing on the cap at 3 mm.
  EXPECT_NEAR(only(*world, at(Vector3d(20 + 7 + 5, 0, 10), M_PI / 2, Vector3d::UnitX())).distance_mm, 7.0, 1e-6);
  EXPECT_NEAR(only(*world, at(Vector3d(5, 0, 40 + 3 + 5 + 20))).distance_mm, 3.0, 1e-6);
  EXPECT_NEAR(only(*world, at(Vector3d(5, 0, 40 - 4 + 5 + 20))).distance_mm, -4.0, 1e-6);
  auto boxed = makeWorld(kPlugin, scene, bodyOf({Shape::box(Vector3d(20, 20, 20))}));
  EXPECT_NEAR(only(*boxed, at(Vector3d(0, 0, 40 + 10 + 6))).distance_mm, 6.0, 1e-6) << "face over the cap";
  // An edge towards the side: the box turned 45 degrees about z, its edge 4 mm from the side.
  EXPECT_NEAR(only(*boxed, at(Vector3d(20 + 4 + 10 * std::sqrt(2.0), 0, 0), M_PI / 4)).distance_mm, 4.0, 1e-6);
}

// The planner makes one clone per thread and queries them all at once.
TEST(OdeThreads, ClonesInParallelThreadsAnswerAsOneThreadDoes) {
  auto scene = conformance::makeTestScene(3000);
  auto body = conformance::makeTestBody();
  auto world = makeWorld(kPlugin, scene, body);
  std::mt19937 rng(23);
  std::vector<std::vector<Isometry3d>> poses;
  for (int k = 0; k < 6; ++k) poses.push_back(conformance::randomPoses(*body, scene->workspace, rng));
  // One thread's answers.
  std::vector<std::vector<ShapeDistance>> expected(poses.size());
  std::vector<std::vector<bool>> hits(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    world->setBodyPoses(poses[k]);
    world->bodyDistances(DistanceQuery{}, expected[k]);
    for (const auto& X : poses[k]) hits[k].push_back(world->segmentHits(X.translation(), X * Vector3d(0, 0, 150)));
  }
  const CollisionWorld& shared = *world;
  constexpr int kThreads = 4;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto mine = shared.clone();
      std::vector<ShapeDistance> got;
      for (int round = 0; round < 2; ++round) {
        for (std::size_t k = (t + round) % poses.size(), n = 0; n < poses.size(); ++n, k = (k + 1) % poses.size()) {
          mine->setBodyPoses(poses[k]);
          mine->bodyDistances(DistanceQuery{}, got);
          if (got.size() != expected[k].size()) {
            ++mismatches[t];
            continue;
          }
          for (std::size_t i = 0; i < got.size(); ++i) {
            if (got[i].distance_mm != expected[k][i].distance_mm) ++mismatches[t];
          }
          for (std::size_t i = 0; i < poses[k].size(); ++i) {
            const auto& X = poses[k][i];
            if (mine->segmentHits(X.translation(), X * Vector3d(0, 0, 150)) != hits[k][i]) ++mismatches[t];
          }
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(OdeInput, BadInputThrowsInsteadOfAborting) {
  expectBadGeometryThrows(kPlugin);
  // ODE asserts on non-finite input: it must be refused before reaching ODE.
  auto world =
      makeWorld(kPlugin, sceneOf({{"ball", Shape::sphere(10.0), at(Vector3d::Zero())}}), bodyOf({Shape::sphere(1.0)}));
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_THROW(world->setBodyPoses(std::span<const Isometry3d>(&nan_pose, 1)), std::invalid_argument);
  EXPECT_THROW(world->sphereDistance(Vector3d(std::nan(""), 0, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(world->segmentHits(Vector3d::Zero(), Vector3d(0, std::nan(""), 0)), std::invalid_argument);
  std::vector<int> bad = {3};
  DistanceQuery query;
  query.all = false;
  query.shapes = bad;
  std::vector<ShapeDistance> out;
  EXPECT_THROW(world->bodyDistances(query, out), std::out_of_range);
}

TEST(OdeQueries, EmptySceneAndPoints) {
  expectEmptySceneAndPointQueries(kPlugin, 1e-5);
  // Far away: the growing margin still resolves the distance.
  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 2);
  auto meshed = makeWorld(kPlugin, sceneOf({{"shell", Shape::triangleMesh(mesh), at(Vector3d::Zero())}}),
                          bodyOf({Shape::capsule(2.0, 0.0)}));
  EXPECT_NEAR(only(*meshed, at(Vector3d(0, 0, 5050))).distance_mm, 5000.0 - 2.0, 1e-4);
}

}  // namespace
}  // namespace narrowgap::collision_tests
