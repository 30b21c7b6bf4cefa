// Conformance tests with closed-form answers: primitive pairs, mesh pairs,
// segment and sphere queries, clone(), self distances, declared tolerances.
#include "narrowgap/conformance/collision_suite.h"

#include <cmath>
#include <cstdio>
#include <thread>

#include "narrowgap/conformance/collision_reference.h"
#include "suite_cases.h"

namespace narrowgap::conformance {

int linkCollisionConformanceScene();
int linkCollisionConformance() { return linkCollisionConformanceScene() + 1; }

std::unique_ptr<CollisionWorld> CollisionConformance::make(const CollisionSetup& setup) const {
  auto world = backend().factory(setup);
  if (!world) throw std::runtime_error(backend().name + ": the factory returned no world");
  return world;
}

namespace {

using detail::pose;
using Eigen::Isometry3d;
using Eigen::Vector3d;

#define SKIP_WITHOUT_MESHES(world) \
  if (!(world)->capabilities().meshes) GTEST_SKIP() << "backend has no meshes"

std::shared_ptr<SceneGeometry> queryScene(bool meshes) {
  auto scene = std::make_shared<SceneGeometry>();
  scene->obstacles.push_back(
      {"box", Shape::box(Vector3d(100.0, 80.0, 60.0)), pose(Vector3d(0, 0, 0), 0.4, Vector3d(1, 1, 1))});
  scene->obstacles.push_back({"ball", Shape::sphere(25.0), pose(Vector3d(200, 0, 0))});
  scene->obstacles.push_back({"pipe", Shape::capsule(10.0, 100.0), pose(Vector3d(0, 200, 0), 0.5, Vector3d::UnitX())});
  scene->obstacles.push_back({"drum", Shape::cylinder(20.0, 80.0), pose(Vector3d(-200, 0, 0))});
  if (meshes) {
    scene->obstacles.push_back(
        {"shell", Shape::triangleMesh(makeBoxMesh(Vector3d(100.0, 100.0, 100.0), 3)), pose(Vector3d(0, -250, 0), 0.3)});
  }
  scene->workspace.min_mm = Vector3d::Constant(-500.0);
  scene->workspace.max_mm = Vector3d::Constant(500.0);
  return scene;
}

TEST_P(CollisionConformance, SphereSphere) { detail::runCases(backend(), detail::sphereSphereCases()); }

TEST_P(CollisionConformance, CapsuleBox) { detail::runCases(backend(), detail::capsuleBoxCases()); }

TEST_P(CollisionConformance, CapsuleCylinder) { detail::runCases(backend(), detail::capsuleCylinderCases()); }

TEST_P(CollisionConformance, CapsuleMesh) {
  auto cases = detail::capsuleMeshCases();
  SKIP_WITHOUT_MESHES(make(CollisionSetup{cases[0].scene, cases[0].body}));
  detail::runCases(backend(), cases);
}

TEST_P(CollisionConformance, BoxMesh) {
  auto probe = detail::capsuleMeshCases()[0];
  auto world = make(CollisionSetup{probe.scene, probe.body});
  SKIP_WITHOUT_MESHES(world);
  detail::runCases(backend(), detail::boxMeshCases(world->capabilities().mesh_interior_is_solid));
}

TEST_P(CollisionConformance, SphereMesh) {
  auto probe = detail::capsuleMeshCases()[0];
  auto world = make(CollisionSetup{probe.scene, probe.body});
  SKIP_WITHOUT_MESHES(world);
  detail::runCases(backend(), detail::sphereMeshCases(world->capabilities().mesh_interior_is_solid));
}

// The declared capabilities are honest on the closed-form cases.
TEST_P(CollisionConformance, DeclaredTolerancesHold) {
  auto probe = detail::sphereSphereCases()[0];
  const CollisionCapabilities caps = make(CollisionSetup{probe.scene, probe.body})->capabilities();
  std::vector<detail::Case> cases = detail::sphereSphereCases();
  for (auto more : {detail::capsuleBoxCases(), detail::capsuleCylinderCases()})
    cases.insert(cases.end(), more.begin(), more.end());
  if (caps.meshes) {
    for (auto more : {detail::capsuleMeshCases(), detail::boxMeshCases(caps.mesh_interior_is_solid),
                      detail::sphereMeshCases(caps.mesh_interior_is_solid)}) {
      cases.insert(cases.end(), more.begin(), more.end());
    }
  }
  const detail::CaseErrors errors = detail::runCases(backend(), cases, false);
  EXPECT_LE(errors.separated_mm, caps.distance_tolerance_mm + 1e-12);
  EXPECT_LE(errors.penetrating_mm, caps.penetration_tolerance_mm + 1e-12);
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", errors.separated_mm);
  RecordProperty("max_separated_error_mm", text);
  std::snprintf(text, sizeof text, "%.3g", errors.penetrating_mm);
  RecordProperty("max_penetration_error_mm", text);
}

TEST_P(CollisionConformance, SegmentHitsAndMisses) {
  auto scene = queryScene(true);
  auto world = make(CollisionSetup{scene, detail::singleShapeBody(Shape::sphere(1.0))});
  const bool meshes = world->capabilities().meshes;
  const Isometry3d& X_box = scene->obstacles[0].X_WO;
  auto box = [&](double x, double y, double z) { return Vector3d(X_box * Vector3d(x, y, z)); };
  EXPECT_FALSE(world->segmentHits(box(-20, 0, 35), box(20, 0, 35))) << "above the box";
  EXPECT_FALSE(world->segmentHits(box(-20, 0, 30.001), box(20, 0, 30.001))) << "just above the box";
  EXPECT_TRUE(world->segmentHits(box(0, 0, 80), box(0, 0, -80))) << "through the box";
  EXPECT_TRUE(world->segmentHits(box(0, 0, 80), box(0, 0, 29.99))) << "ending just inside";
  EXPECT_TRUE(world->segmentHits(box(-20, 0, 30), box(20, 0, 30))) << "grazing the top face";
  EXPECT_TRUE(world->segmentHits(box(50, -20, 30), box(50, 20, 30))) << "along an edge";
  EXPECT_TRUE(world->segmentHits(box(-10, -5, -5), box(10, 5, 5))) << "inside the box";
  EXPECT_TRUE(world->segmentHits(Vector3d(200, -50, 0), Vector3d(200, 50, 0))) << "through the ball";
  EXPECT_FALSE(world->segmentHits(Vector3d(200, -50, 25.01), Vector3d(200, 50, 25.01))) << "over the ball";
  EXPECT_TRUE(world->segmentHits(Vector3d(-200, -50, 30), Vector3d(-200, 50, 30))) << "through the drum";
  EXPECT_FALSE(world->segmentHits(Vector3d(-200, -50, 40.01), Vector3d(-200, 50, 40.01))) << "over the drum";
  const Isometry3d& X_pipe = scene->obstacles[2].X_WO;
  EXPECT_TRUE(world->segmentHits(X_pipe * Vector3d(-30, 0, 40), X_pipe * Vector3d(30, 0, 40))) << "across the pipe";
  EXPECT_FALSE(world->segmentHits(X_pipe * Vector3d(-30, 0, 62), X_pipe * Vector3d(30, 0, 62))) << "past the pipe end";
  if (meshes) {
    const Isometry3d& X_shell = scene->obstacles[4].X_WO;
    auto shell = [&](double x, double y, double z) { return Vector3d(X_shell * Vector3d(x, y, z)); };
    EXPECT_TRUE(world->segmentHits(shell(0, 0, 80), shell(0, 0, 20))) << "into the mesh";
    EXPECT_FALSE(world->segmentHits(shell(-60, 0, 55), shell(60, 0, 55))) << "over the mesh";
    EXPECT_TRUE(world->segmentHits(shell(-20, 5, 50), shell(20, 5, 50))) << "grazing the mesh";
    EXPECT_EQ(world->segmentHits(shell(-10, 0, 0), shell(10, 0, 0)), world->capabilities().mesh_interior_is_solid)
        << "inside the closed mesh";
  }
}

TEST_P(CollisionConformance, SphereDistanceAndFree) {
  auto scene = queryScene(false);
  auto world = make(CollisionSetup{scene, detail::singleShapeBody(Shape::sphere(1.0))});
  const double tol = backend().tolerance_mm;
  int obstacle = -1;
  // Near the ball only: 10 mm from its surface along a diagonal.
  const Vector3d p = Vector3d(200, 0, 0) + (25.0 + 15.0) * Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(world->sphereDistance(p, 5.0, &obstacle), 10.0, tol);
  EXPECT_EQ(obstacle, 1);
  // Over the box's top face.
  const Isometry3d& X_box = scene->obstacles[0].X_WO;
  EXPECT_NEAR(world->sphereDistance(X_box * Vector3d(5, 5, 42), 4.0, &obstacle), 8.0, tol);
  EXPECT_EQ(obstacle, 0);
  EXPECT_NEAR(world->sphereDistance(X_box * Vector3d(5, 5, 20), 4.0, &obstacle), -14.0,
              backend().penetrationTolerance());
  EXPECT_EQ(obstacle, 0);
  // Beside the drum.
  EXPECT_NEAR(world->sphereDistance(Vector3d(-200, 35, 10), 5.0, &obstacle), 10.0, tol);
  EXPECT_EQ(obstacle, 3);
  EXPECT_TRUE(world->sphereFree(X_box * Vector3d(5, 5, 34.01), 4.0));
  EXPECT_FALSE(world->sphereFree(X_box * Vector3d(5, 5, 33.99), 4.0));
  EXPECT_FALSE(world->sphereFree(X_box * Vector3d(0, 0, 0), 4.0)) << "inside the box";
  EXPECT_TRUE(world->sphereFree(Vector3d(200, 0, 30.01), 5.0));
  EXPECT_FALSE(world->sphereFree(Vector3d(200, 0, 29.99), 5.0));
  // Far from everything, sphereFree and sphereDistance agree.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  for (int i = 0; i < 200; ++i) {
    const Vector3d q(u(rng), u(rng), u(rng));
    const double d = world->sphereDistance(q, 10.0);
    if (std::abs(d) > 1e-6) {
      EXPECT_EQ(world->sphereFree(q, 10.0), d > 0.0) << q.transpose();
    }
  }
}

TEST_P(CollisionConformance, CloneIsIdenticalAndIndependent) {
  auto scene = makeTestScene(2000);
  auto body = makeTestBody();
  auto world = make(CollisionSetup{scene, body});
  std::mt19937 rng(11);
  const auto poses_a = randomPoses(*body, scene->workspace, rng);
  const auto poses_b = randomPoses(*body, scene->workspace, rng);
  world->setBodyPoses(poses_a);
  std::vector<ShapeDistance> expected;
  world->bodyDistances(DistanceQuery{}, expected);

  auto copy = world->clone();
  std::vector<ShapeDistance> got;
  copy->bodyDistances(DistanceQuery{}, got);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].shape, expected[i].shape);
    EXPECT_NEAR(got[i].distance_mm, expected[i].distance_mm, 1e-12);
  }
  // Moving the clone leaves the original where it was.
  copy->setBodyPoses(poses_b);
  std::vector<ShapeDistance> moved;
  copy->bodyDistances(DistanceQuery{}, moved);
  world->bodyDistances(DistanceQuery{}, got);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i].distance_mm, expected[i].distance_mm, 1e-12);
  bool differs = moved.size() != expected.size();
  for (std::size_t i = 0; !differs && i < moved.size(); ++i) differs = moved[i].distance_mm != expected[i].distance_mm;
  EXPECT_TRUE(differs) << "the clone did not move";

  // Clones made concurrently from a const world answer like the original.
  const CollisionWorld& shared = *world;
  std::vector<std::vector<ShapeDistance>> per_thread(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      auto mine = shared.clone();
      mine->setBodyPoses(t % 2 ? poses_b : poses_a);
      mine->bodyDistances(DistanceQuery{}, per_thread[t]);
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    const auto& ref = t % 2 ? moved : expected;
    ASSERT_EQ(per_thread[t].size(), ref.size()) << "thread " << t;
    for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(per_thread[t][i].distance_mm, ref[i].distance_mm, 1e-12);
  }
}

TEST_P(CollisionConformance, SelfDistancesOfCapsules) {
  auto scene = queryScene(false);
  auto body = std::make_shared<BodyGeometry>();
  for (int i = 0; i < 3; ++i) {
    BodyShape s;
    s.link = i;
    s.link_name = "link" + std::to_string(i);
    s.shape = Shape::capsule(5.0 + i, 60.0);
    body->shapes.push_back(s);
  }
  body->self_pairs = {{0, 2}};
  auto world = make(CollisionSetup{scene, body});
  if (!world->capabilities().self_collision) GTEST_SKIP() << "backend has no self collision";
  const double tol = backend().tolerance_mm;
  std::vector<ShapeDistance> out;
  for (double gap : {9.0, 0.0, -4.0}) {
    // Parallel capsules along z far above the scene; 0 and 1 overlap but are not a self pair.
    const double centre_distance = 5.0 + 7.0 + gap;
    std::vector<Isometry3d> X = {pose(Vector3d(0, 0, 900)), pose(Vector3d(2, 0, 900)),
                                 pose(Vector3d(0, centre_distance, 920))};
    world->setBodyPoses(X);
    world->selfDistances(std::numeric_limits<double>::infinity(), out);
    ASSERT_EQ(out.size(), 1u) << "gap " << gap;
    EXPECT_EQ(out[0].shape, 0);
    EXPECT_EQ(out[0].obstacle, 2);
    EXPECT_NEAR(out[0].distance_mm, gap, gap < 0.0 ? backend().penetrationTolerance() : tol) << "gap " << gap;
    detail::expectConsistent(out[0], std::max(tol, 1e-6), "self gap " + std::to_string(gap));
    EXPECT_NEAR(out[0].normal_W.dot(Vector3d(0, -1, 0)), 1.0, 1e-6) << "gap " << gap;
    world->selfDistances(gap - 1.0, out);
    EXPECT_TRUE(out.empty()) << "culled by max_distance_mm";
  }
}

}  // namespace
}  // namespace narrowgap::conformance
