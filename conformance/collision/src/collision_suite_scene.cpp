// Conformance tests on whole scenes: shapes inside closed meshes, and a
// 40-shape body against a mesh and primitive scene compared with a
// brute-force reference, with and without max_distance_mm culling.
#include <algorithm>
#include <cmath>
#include <limits>

#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"
#include "suite_cases.h"

namespace narrowgap::conformance {

int linkCollisionConformanceScene() { return 1; }

namespace {

using detail::pose;
using Eigen::Isometry3d;
using Eigen::Vector3d;

// The reference answer of one body shape against the whole scene.
struct Reference {
  double distance_mm = std::numeric_limits<double>::infinity();
  int obstacle = -1;
  double second_mm = std::numeric_limits<double>::infinity();  // the next obstacle's distance
  bool overlap = false;
};

Reference reference(const SceneGeometry& scene, const WorldAxis& axis, bool solid) {
  Reference ref;
  for (int o = 0; o < static_cast<int>(scene.obstacles.size()); ++o) {
    bool overlap = false;
    const double d = referenceDistance(axis, scene.obstacles[o], solid, &overlap);
    ref.overlap = ref.overlap || overlap;
    if (d < ref.distance_mm) {
      ref.second_mm = ref.distance_mm;
      ref.distance_mm = d;
      ref.obstacle = o;
    } else {
      ref.second_mm = std::min(ref.second_mm, d);
    }
  }
  return ref;
}

// Distance from a point to an obstacle's surface, for witness checks.
double surfaceDistance(const Vector3d& p_W, const Obstacle& obstacle) {
  const Shape& s = obstacle.shape;
  switch (s.type) {
    case ShapeType::kSphere:
      return std::abs((p_W - obstacle.X_WO.translation()).norm() - s.radius_mm);
    case ShapeType::kCapsule: {
      const Vector3d a = obstacle.X_WO * Vector3d(0, 0, -0.5 * s.length_mm);
      const Vector3d b = obstacle.X_WO * Vector3d(0, 0, 0.5 * s.length_mm);
      return std::abs(pointSegmentDistance(p_W, a, b) - s.radius_mm);
    }
    case ShapeType::kBox:
      return std::abs(pointBoxSurfaceDistance(p_W, s.size_mm, obstacle.X_WO));
    case ShapeType::kMesh:
      return segmentMeshDistance(p_W, p_W, *s.mesh, obstacle.X_WO);
    case ShapeType::kCylinder:
      break;
  }
  return 0.0;
}

TEST_P(CollisionConformance, ShapesInsideClosedMeshes) {
  auto torus = makeTorusMesh(100.0, 30.0, 48, 24);
  auto box = makeBoxMesh(Vector3d(200.0, 160.0, 100.0), 2);
  auto scene = std::make_shared<SceneGeometry>();
  const Isometry3d X_torus = pose(Vector3d(0, 0, 0), 0.3, Vector3d(1, 0, 0));
  const Isometry3d X_box = pose(Vector3d(0, 0, 500), -0.2, Vector3d(0, 1, 1));
  scene->obstacles.push_back({"torus", Shape::triangleMesh(torus), X_torus});
  scene->obstacles.push_back({"block", Shape::triangleMesh(box), X_box});
  auto body = std::make_shared<BodyGeometry>();
  for (const Shape& shape : {Shape::sphere(5.0), Shape::capsule(4.0, 40.0)}) {
    BodyShape s;
    s.link = static_cast<int>(body->shapes.size());
    s.shape = shape;
    body->shapes.push_back(s);
  }
  auto world = make(CollisionSetup{scene, body});
  if (!world->capabilities().meshes) GTEST_SKIP() << "backend has no meshes";
  const bool solid = world->capabilities().mesh_interior_is_solid;
  const double tol = backend().tolerance_mm;
  std::vector<ShapeDistance> out;
  auto distances = [&](const Isometry3d& X_sphere, const Isometry3d& X_capsule) {
    const std::vector<Isometry3d> X = {X_sphere, X_capsule};
    world->setBodyPoses(X);
    world->bodyDistances(DistanceQuery{}, out);
    EXPECT_EQ(out.size(), 2u);
  };
  const Isometry3d far = pose(Vector3d(0, 0, -900));
  // The sphere in the torus's hole (outside), then inside its tube.
  const Isometry3d in_hole = X_torus * pose(Vector3d(10, -5, 0));
  distances(in_hole, far);
  const double hole_ref = segmentMeshDistance(in_hole.translation(), in_hole.translation(), *torus, X_torus);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].distance_mm, hole_ref - 5.0, tol) << "in the hole";
  const Isometry3d in_tube = X_torus * pose(Vector3d(0, 100, 3));
  distances(in_tube, far);
  const double tube_ref = segmentMeshDistance(in_tube.translation(), in_tube.translation(), *torus, X_torus);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].distance_mm, solid ? -(tube_ref + 5.0) : tube_ref - 5.0, backend().penetrationTolerance())
      << "in the tube";
  if (solid) detail::expectConsistent(out[0], 1e-6, "sphere in the tube");

  // A capsule wholly inside the block, tilted.
  const Isometry3d X_in = X_box * pose(Vector3d(10, 0, 50 - 32.5), 0.1253, Vector3d::UnitY());
  distances(far, X_in);
  const WorldAxis axis = worldAxis(body->shapes[1].shape, X_in);
  const double end_a = segmentMeshDistance(axis.a, axis.a, *box, X_box);
  const double end_b = segmentMeshDistance(axis.b, axis.b, *box, X_box);
  ASSERT_EQ(out.size(), 2u);
  if (solid) {
    // Between the shallower end's depth and the deepest axis point's.
    double deepest = 0.0;
    for (int k = 0; k <= 100; ++k) {
      const Vector3d p = axis.a + (k / 100.0) * (axis.b - axis.a);
      deepest = std::max(deepest, segmentMeshDistance(p, p, *box, X_box));
    }
    EXPECT_LE(out[1].distance_mm, -(4.0 + std::min(end_a, end_b)) + backend().penetrationTolerance());
    EXPECT_GE(out[1].distance_mm, -(4.0 + deepest) - backend().penetrationTolerance());
    detail::expectConsistent(out[1], 1e-6, "capsule in the block");
  } else {
    EXPECT_NEAR(out[1].distance_mm, segmentMeshDistance(axis.a, axis.b, *box, X_box) - 4.0, tol);
  }
  // The same point answers alike through the sphere queries.
  EXPECT_EQ(world->sphereFree(in_tube.translation(), 5.0), !solid && tube_ref > 5.0);
  EXPECT_TRUE(world->sphereFree(in_hole.translation(), 5.0));
}

class WholeBody {
 public:
  explicit WholeBody(const CollisionConformance::ParamType& backend, std::unique_ptr<CollisionWorld> world,
                     std::shared_ptr<SceneGeometry> scene, std::shared_ptr<BodyGeometry> body)
      : backend_(backend), world_(std::move(world)), scene_(std::move(scene)), body_(std::move(body)) {}

  // Checks one random pose with culling at max_distance_mm; returns how many
  // shapes were separated from everything (compared exactly).
  int check(std::mt19937& rng, double max_distance_mm) {
    const auto X = randomPoses(*body_, scene_->workspace, rng);
    world_->setBodyPoses(X);
    DistanceQuery query;
    query.max_distance_mm = max_distance_mm;
    std::vector<ShapeDistance> out;
    world_->bodyDistances(query, out);
    const bool solid = world_->capabilities().mesh_interior_is_solid;
    const double tol = backend_.tolerance_mm;
    std::vector<const ShapeDistance*> by_shape(body_->shapes.size(), nullptr);
    int last = -1;
    for (const auto& d : out) {
      EXPECT_GT(d.shape, last) << "answers out of query order";
      last = d.shape;
      if (d.shape >= 0 && d.shape < static_cast<int>(by_shape.size())) by_shape[d.shape] = &d;
    }
    int exact = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < body_->shapes.size(); ++i) {
      const WorldAxis axis = worldAxis(body_->shapes[i].shape, X[i]);
      const Reference ref = reference(*scene_, axis, solid);
      const ShapeDistance* got = by_shape[i];
      const std::string label = "shape " + std::to_string(i);
      if (ref.distance_mm <= max_distance_mm - tol || ref.overlap) {
        EXPECT_NE(got, nullptr) << label << " within the limit was dropped (reference " << ref.distance_mm << ")";
      }
      if (!got) continue;
      least = std::min(least, got->distance_mm);
      if (ref.overlap) {
        EXPECT_LE(got->distance_mm, backend_.penetrationTolerance()) << label << " overlaps";
        continue;
      }
      ++exact;
      EXPECT_NEAR(got->distance_mm, ref.distance_mm, tol) << label;
      if (ref.second_mm > ref.distance_mm + 2.0 * tol) {
        EXPECT_EQ(got->obstacle, ref.obstacle) << label;
      }
      detail::expectConsistent(*got, std::max(tol, 1e-6), label);
      if (got->obstacle >= 0 && got->obstacle < static_cast<int>(scene_->obstacles.size())) {
        EXPECT_NEAR(surfaceDistance(got->p_W_obstacle, scene_->obstacles[got->obstacle]), 0.0, std::max(tol, 1e-6))
            << label << " witness off the obstacle";
      }
      EXPECT_NEAR(pointSegmentDistance(got->p_W_shape, axis.a, axis.b), axis.radius_mm, std::max(tol, 1e-6))
          << label << " witness off the shape";
    }
    const ShapeDistance min = world_->minBodyDistance(query);
    if (std::isfinite(least)) {
      EXPECT_NEAR(min.distance_mm, least, 1e-9);
    }
    return exact;
  }

  CollisionWorld& world() { return *world_; }

 private:
  const CollisionConformance::ParamType& backend_;
  std::unique_ptr<CollisionWorld> world_;
  std::shared_ptr<SceneGeometry> scene_;
  std::shared_ptr<BodyGeometry> body_;
};

TEST_P(CollisionConformance, WholeBodyAgainstMeshScene) {
  auto scene = makeTestScene(3000);
  auto body = makeTestBody();
  WholeBody test(backend(), make(CollisionSetup{scene, body}), scene, body);
  if (!test.world().capabilities().meshes) GTEST_SKIP() << "backend has no meshes";
  std::mt19937 rng(2024);
  int exact = 0;
  for (int k = 0; k < 12; ++k) exact += test.check(rng, std::numeric_limits<double>::infinity());
  EXPECT_GT(exact, 100) << "too few separated shapes to compare: the scene or the poses changed";
}

TEST_P(CollisionConformance, MaxDistanceCullingKeepsShapesWithinLimit) {
  auto scene = makeTestScene(3000);
  auto body = makeTestBody();
  WholeBody test(backend(), make(CollisionSetup{scene, body}), scene, body);
  if (!test.world().capabilities().meshes) GTEST_SKIP() << "backend has no meshes";
  std::mt19937 rng(99);
  for (double limit : {0.0, 5.0, 25.0, 80.0}) {
    for (int k = 0; k < 4; ++k) test.check(rng, limit);
  }
}

TEST_P(CollisionConformance, QueryOfSomeShapesKeepsTheirOrder) {
  auto scene = makeTestScene(1000);
  auto body = makeTestBody();
  auto world = make(CollisionSetup{scene, body});
  std::mt19937 rng(5);
  world->setBodyPoses(randomPoses(*body, scene->workspace, rng));
  std::vector<ShapeDistance> all;
  world->bodyDistances(DistanceQuery{}, all);
  ASSERT_EQ(all.size(), body->shapes.size());
  const std::vector<int> some = {17, 3, 29, 0};
  DistanceQuery query;
  query.all = false;
  query.shapes = some;
  std::vector<ShapeDistance> out;
  world->bodyDistances(query, out);
  ASSERT_EQ(out.size(), some.size());
  for (std::size_t i = 0; i < some.size(); ++i) {
    EXPECT_EQ(out[i].shape, some[i]);
    EXPECT_NEAR(out[i].distance_mm, all[some[i]].distance_mm, 1e-9);
  }
  const ShapeDistance min = world->minBodyDistance(query);
  double least = std::numeric_limits<double>::infinity();
  for (int s : some) least = std::min(least, all[s].distance_mm);
  EXPECT_NEAR(min.distance_mm, least, 1e-9);
}

}  // namespace
}  // namespace narrowgap::conformance
