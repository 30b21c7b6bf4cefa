// CollisionBackend, the base of the collision backends, on a fake backend
// whose hooks record every call: the base refuses bad geometry, shape
// indices, pose counts and (when the backend asks) non-finite inputs before
// any hook runs, and its loops put the hooks' answers together as
// CollisionWorld promises.
#include "narrowgap/collision_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace narrowgap {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Obstacle 0 is the plane x = 0: a shape's distance is the x of its pose,
// a self pair's the difference of their x. Every hook call is counted.
class FakeBackend final : public CollisionBackend {
 public:
  FakeBackend(const CollisionSetup& setup, bool finite_inputs, int* constructed = nullptr)
      : CollisionBackend({"fake", CollisionBackendOptions{}.capabilities(0.5, 0.25), finite_inputs}, setup) {
    if (constructed) ++*constructed;
    x_.assign(shapeCount(), 0.0);
  }

  int hooks = 0;               // calls of any hook
  std::vector<double> limits;  // the limit of every nearestObstacle() call

 protected:
  std::unique_ptr<CollisionBackend> cloneBackend() const override {
    auto copy = std::unique_ptr<FakeBackend>(new FakeBackend(*this));
    copy->x_ = x_;
    return copy;
  }
  void moveBodyShapes(std::span<const Isometry3d> X_WS) override {
    ++hooks;
    for (std::size_t i = 0; i < X_WS.size(); ++i) x_[i] = X_WS[i].translation().x();
  }
  bool nearestObstacle(int shape, double limit, ShapeDistance* out) override {
    ++hooks;
    limits.push_back(limit);
    if (x_[shape] > limit) return false;
    out->distance_mm = x_[shape];
    out->obstacle = 0;
    return true;
  }
  bool selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) override {
    ++hooks;
    const auto [i, j] = body().self_pairs[pair];
    // Deliberately answers beyond the limit too: the base must drop those.
    (void)max_distance_mm;
    out->distance_mm = std::abs(x_[i] - x_[j]);
    return true;
  }
  bool segmentTouches(const Vector3d& a_W, const Vector3d& b_W) override {
    ++hooks;
    return std::min(a_W.x(), b_W.x()) <= 0.0 || std::isnan(a_W.x() + b_W.x());
  }
  ShapeDistance sphereNearest(const Vector3d& center_W, double radius_mm) override {
    ++hooks;
    ShapeDistance d;
    d.distance_mm = center_W.x() - radius_mm;
    d.obstacle = 0;
    return d;
  }

 private:
  FakeBackend(const FakeBackend& other) : CollisionBackend(other) {}
  std::vector<double> x_;
};

std::shared_ptr<BodyGeometry> spheres(int n) {
  auto body = std::make_shared<BodyGeometry>();
  for (int i = 0; i < n; ++i) {
    BodyShape s;
    s.link = i;
    s.shape = Shape::sphere(1.0);
    body->shapes.push_back(s);
  }
  return body;
}

CollisionSetup setupOf(std::vector<Obstacle> obstacles, std::shared_ptr<BodyGeometry> body) {
  auto scene = std::make_shared<SceneGeometry>();
  scene->obstacles = std::move(obstacles);
  return CollisionSetup{scene, body};
}

std::vector<Isometry3d> atX(std::initializer_list<double> xs) {
  std::vector<Isometry3d> X;
  for (double x : xs) {
    X.push_back(Isometry3d::Identity());
    X.back().translation().x() = x;
  }
  return X;
}

// The message of the std::invalid_argument the constructor throws, or "".
std::string refusal(const CollisionSetup& setup, int* constructed, bool finite_inputs = false) {
  try {
    FakeBackend backend(setup, finite_inputs, constructed);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CollisionBackend, RefusesBadGeometryBeforeTheBackendBuildsAnything) {
  int constructed = 0;
  const Obstacle ball{"ball", Shape::sphere(1.0), Isometry3d::Identity()};
  auto bad_mesh = std::make_shared<TriangleMesh>();
  bad_mesh->vertices_mm = {Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()};
  bad_mesh->triangles = {{0, 1, 3}};
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().x() = std::nan("");
  auto cylinder_body = spheres(1);
  cylinder_body->shapes[0].shape = Shape::cylinder(1.0, 2.0);
  auto long_capsule = spheres(1);
  long_capsule->shapes[0].shape = Shape::capsule(1.0, kInf);
  auto paired = spheres(2);
  paired->self_pairs = {{0, 2}};
  auto self_paired = spheres(2);
  self_paired->self_pairs = {{1, 1}};

  EXPECT_EQ(refusal(CollisionSetup{nullptr, spheres(1)}, &constructed),
            "fake: the collision setup has no scene or no body");
  EXPECT_EQ(refusal(setupOf({{"rod", Shape::sphere(-1.0), Isometry3d::Identity()}}, spheres(1)), &constructed),
            "fake: obstacle 0 (rod): radius must be positive");
  EXPECT_EQ(refusal(setupOf({ball, {"crate", Shape::box(Vector3d(1, 0, 1)), Isometry3d::Identity()}}, spheres(1)),
                    &constructed),
            "fake: obstacle 1 (crate): box sizes must be positive");
  EXPECT_NE(refusal(setupOf({{"m", Shape::triangleMesh(bad_mesh), Isometry3d::Identity()}}, spheres(1)), &constructed)
                .find("index 3 out of range"),
            std::string::npos);
  EXPECT_NE(refusal(setupOf({{"m", Shape::triangleMesh(nullptr), Isometry3d::Identity()}}, spheres(1)), &constructed),
            "");
  EXPECT_NE(refusal(setupOf({ball}, cylinder_body), &constructed).find("spheres, capsules or boxes, got cylinder"),
            std::string::npos);
  EXPECT_NE(refusal(setupOf({ball}, long_capsule), &constructed), "");
  EXPECT_NE(refusal(setupOf({ball}, paired), &constructed).find("self pair (0, 2)"), std::string::npos);
  EXPECT_NE(refusal(setupOf({ball}, self_paired), &constructed), "");
  // A non-finite obstacle pose only for backends that cannot take one.
  const Obstacle lost{"lost", Shape::sphere(1.0), nan_pose};
  EXPECT_NE(refusal(setupOf({lost}, spheres(1)), &constructed, /*finite_inputs=*/true).find("pose is not finite"),
            std::string::npos);
  EXPECT_EQ(constructed, 0) << "a backend's constructor ran on geometry the base refuses";
  EXPECT_EQ(refusal(setupOf({lost}, spheres(1)), &constructed), "");
  EXPECT_EQ(refusal(setupOf({ball}, spheres(2)), &constructed), "");
  EXPECT_EQ(constructed, 2);
}

TEST(CollisionBackend, RefusesBadIndicesAndPoseCountsBeforeAnyHook) {
  FakeBackend world(setupOf({}, spheres(3)), /*finite_inputs=*/false);
  world.setBodyPoses(atX({1, 2, 3}));
  world.hooks = 0;
  EXPECT_THROW(world.setBodyPoses(atX({1, 2})), std::invalid_argument);
  const std::vector<int> bad = {0, 1, 3};
  DistanceQuery query;
  query.all = false;
  query.shapes = bad;
  std::vector<ShapeDistance> out(1);
  EXPECT_THROW(world.bodyDistances(query, out), std::out_of_range);
  EXPECT_TRUE(out.empty());
  const std::vector<int> negative = {-1};
  query.shapes = negative;
  EXPECT_THROW(world.minBodyDistance(query), std::out_of_range);
  EXPECT_EQ(world.hooks, 0);
}

TEST(CollisionBackend, RefusesNonFiniteInputsOnlyWhenTheBackendAsks) {
  const Vector3d nan_point(std::nan(""), 0, 0);
  FakeBackend strict(setupOf({}, spheres(1)), /*finite_inputs=*/true);
  strict.hooks = 0;
  EXPECT_THROW(strict.setBodyPoses(atX({std::nan("")})), std::invalid_argument);
  EXPECT_THROW(strict.segmentHits(Vector3d::Zero(), nan_point), std::invalid_argument);
  EXPECT_THROW(strict.sphereDistance(nan_point, 1.0), std::invalid_argument);
  EXPECT_THROW(strict.sphereFree(Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(strict.sphereFree(Vector3d::Zero(), kInf), std::invalid_argument);
  EXPECT_EQ(strict.hooks, 0);
  FakeBackend lenient(setupOf({}, spheres(1)), /*finite_inputs=*/false);
  lenient.hooks = 0;
  lenient.setBodyPoses(atX({std::nan("")}));
  EXPECT_TRUE(lenient.segmentHits(Vector3d::Zero(), nan_point));
  EXPECT_TRUE(std::isnan(lenient.sphereDistance(nan_point, 1.0)));
  EXPECT_EQ(lenient.hooks, 3);
}

TEST(CollisionBackend, BodyDistancesKeepTheQueryOrderAndNameTheShapes) {
  FakeBackend world(setupOf({}, spheres(4)), false);
  world.setBodyPoses(atX({5, -2, 40, 7}));
  std::vector<ShapeDistance> out;
  DistanceQuery all;
  all.max_distance_mm = 10.0;
  world.bodyDistances(all, out);
  ASSERT_EQ(out.size(), 3u) << "shape 2 lies beyond the limit";
  EXPECT_EQ(out[0].shape, 0);
  EXPECT_EQ(out[1].shape, 1);
  EXPECT_EQ(out[2].shape, 3);
  EXPECT_EQ(out[1].obstacle, 0);
  EXPECT_EQ(out[1].distance_mm, -2.0);
  const std::vector<int> some = {3, 0};
  DistanceQuery query;
  query.all = false;
  query.shapes = some;
  world.bodyDistances(query, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].shape, 3);
  EXPECT_EQ(out[1].shape, 0);
}

TEST(CollisionBackend, MinBodyDistanceIsTheLeastAndNarrowsTheSearch) {
  FakeBackend world(setupOf({}, spheres(4)), false);
  world.setBodyPoses(atX({5, 3, -2, 7}));
  const ShapeDistance least = world.minBodyDistance(DistanceQuery{});
  EXPECT_EQ(least.shape, 2);
  EXPECT_EQ(least.distance_mm, -2.0);
  // Each shape is searched only up to the best so far, never below 0 (a
  // deeper overlap elsewhere must still be found by a bounded search).
  EXPECT_EQ(world.limits, (std::vector<double>{kInf, 5.0, 3.0, 0.0}));
  DistanceQuery far;
  far.max_distance_mm = 1.0;
  world.setBodyPoses(atX({5, 3, 2, 7}));
  EXPECT_TRUE(std::isinf(world.minBodyDistance(far).distance_mm));
  EXPECT_EQ(world.minBodyDistance(far).shape, -1);
}

TEST(CollisionBackend, SelfDistancesVisitEveryPairInOrderAndDropThoseBeyondTheLimit) {
  auto body = spheres(3);
  body->self_pairs = {{0, 2}, {0, 1}, {1, 2}};
  FakeBackend world(setupOf({}, body), false);
  world.setBodyPoses(atX({0, 30, 4}));
  std::vector<ShapeDistance> out;
  world.selfDistances(10.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].shape, 0);
  EXPECT_EQ(out[0].obstacle, 2);
  EXPECT_EQ(out[0].distance_mm, 4.0);
  world.selfDistances(kInf, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].shape, 0);
  EXPECT_EQ(out[1].obstacle, 1);
  EXPECT_EQ(out[2].shape, 1);
  EXPECT_EQ(out[2].obstacle, 2);
}

TEST(CollisionBackend, SpheresAndClones) {
  FakeBackend world(setupOf({}, spheres(2)), false);
  int obstacle = -5;
  EXPECT_EQ(world.sphereDistance(Vector3d(10, 0, 0), 4.0, &obstacle), 6.0);
  EXPECT_EQ(obstacle, 0);
  EXPECT_TRUE(world.sphereFree(Vector3d(10, 0, 0), 4.0));
  EXPECT_FALSE(world.sphereFree(Vector3d(3, 0, 0), 4.0)) << "the default asks sphereNearest()";
  EXPECT_EQ(world.capabilities().distance_tolerance_mm, 0.5);
  EXPECT_EQ(world.capabilities().penetration_tolerance_mm, 0.25);
  EXPECT_TRUE(world.capabilities().mesh_interior_is_solid);
  world.setBodyPoses(atX({8, 9}));
  auto copy = world.clone();
  EXPECT_EQ(copy->capabilities().distance_tolerance_mm, 0.5);
  EXPECT_EQ(copy->minBodyDistance(DistanceQuery{}).distance_mm, 8.0) << "a clone keeps the poses";
  EXPECT_THROW(copy->setBodyPoses(atX({1})), std::invalid_argument) << "and the checks";
}

}  // namespace
}  // namespace narrowgap
