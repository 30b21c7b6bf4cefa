#include "backend_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "narrowgap/conformance/collision_builders.h"
#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"

namespace narrowgap::collision_tests {

std::unique_ptr<CollisionWorld> makeWorld(const std::string& plugin_file, std::shared_ptr<SceneGeometry> scene,
                                          std::shared_ptr<BodyGeometry> body, const PluginOptions& options) {
  return conformance::loadCollisionFactory(plugin_file, options)(CollisionSetup{std::move(scene), std::move(body)});
}

void expectUnknownAndMalformedOptionsRejected(const std::string& plugin_file, const std::string& misspelt,
                                              const std::string& offered) {
  auto scene = sceneOf({{"ball", Shape::sphere(10.0), at(Vector3d::Zero())}});
  auto body = bodyOf({Shape::sphere(1.0)});
  PluginOptions unknown;
  unknown.set(misspelt, "true", {"study.yaml", 12});
  try {
    makeWorld(plugin_file, scene, body, unknown);
    ADD_FAILURE() << "an unknown option was accepted";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.key(), misspelt);
    EXPECT_EQ(e.where(), "study.yaml:12");
    EXPECT_NE(std::string(e.what()).find(offered), std::string::npos) << e.what();
  }
  PluginOptions malformed;
  malformed.set("solid_meshes", "maybe");
  EXPECT_THROW(makeWorld(plugin_file, scene, body, malformed), OptionsError);
}

void expectSolidMeshesOffTreatsClosedMeshesAsSurfaces(const std::string& plugin_file, double tolerance_mm) {
  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 2);
  auto scene = sceneOf({{"shell", Shape::triangleMesh(mesh), at(Vector3d::Zero())}});
  auto body = bodyOf({Shape::sphere(5.0)});
  PluginOptions surface;
  surface.set("solid_meshes", "false");
  auto world = makeWorld(plugin_file, scene, body, surface);
  EXPECT_FALSE(world->capabilities().mesh_interior_is_solid);
  EXPECT_NEAR(only(*world, at(Vector3d(0, 0, 10))).distance_mm, 40.0 - 5.0, tolerance_mm);
  EXPECT_TRUE(world->sphereFree(Vector3d(0, 0, 10), 5.0));
  EXPECT_FALSE(world->segmentHits(Vector3d(-10, 0, 0), Vector3d(10, 0, 0)));
  auto solid = makeWorld(plugin_file, scene, body);
  EXPECT_TRUE(solid->capabilities().mesh_interior_is_solid);
  EXPECT_NEAR(only(*solid, at(Vector3d(0, 0, 10))).distance_mm, -(40.0 + 5.0), tolerance_mm);
  EXPECT_FALSE(solid->sphereFree(Vector3d(0, 0, 10), 5.0));
  EXPECT_TRUE(solid->segmentHits(Vector3d(-10, 0, 0), Vector3d(10, 0, 0)));
}

void expectBadGeometryThrows(const std::string& plugin_file) {
  auto mesh = conformance::makeBoxMesh(Vector3d(10, 10, 10), 1);
  auto scene = sceneOf({{"shell", Shape::triangleMesh(mesh), at(Vector3d::Zero())}});
  auto ball = bodyOf({Shape::sphere(1.0)});
  EXPECT_THROW(makeWorld(plugin_file, scene, bodyOf({Shape::triangleMesh(mesh)})), std::invalid_argument)
      << "a mesh in the body";
  EXPECT_THROW(makeWorld(plugin_file, scene, bodyOf({Shape::cylinder(1, 2)})), std::invalid_argument);
  EXPECT_THROW(makeWorld(plugin_file, sceneOf({{"bad", Shape::sphere(-1.0), at(Vector3d::Zero())}}), ball),
               std::invalid_argument);
  auto empty = std::make_shared<TriangleMesh>();
  EXPECT_THROW(makeWorld(plugin_file, sceneOf({{"empty", Shape::triangleMesh(empty), at(Vector3d::Zero())}}), ball),
               std::invalid_argument);
  auto broken = std::make_shared<TriangleMesh>(*mesh);
  broken->triangles[0][1] = 99;
  EXPECT_THROW(makeWorld(plugin_file, sceneOf({{"broken", Shape::triangleMesh(broken), at(Vector3d::Zero())}}), ball),
               std::invalid_argument);
  auto world = makeWorld(plugin_file, scene, ball);
  std::vector<Isometry3d> two(2, Isometry3d::Identity());
  EXPECT_THROW(world->setBodyPoses(two), std::invalid_argument);
  auto paired = std::make_shared<BodyGeometry>(*ball);
  paired->self_pairs = {{0, 3}};
  EXPECT_THROW(makeWorld(plugin_file, scene, paired), std::invalid_argument);
}

void expectEmptySceneAndPointQueries(const std::string& plugin_file, double tolerance_mm) {
  auto world = makeWorld(plugin_file, sceneOf({}), bodyOf({Shape::sphere(1.0)}));
  std::vector<ShapeDistance> out;
  world->bodyDistances(DistanceQuery{}, out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(std::isinf(world->sphereDistance(Vector3d::Zero(), 1.0)));
  EXPECT_TRUE(world->sphereFree(Vector3d::Zero(), 1.0));
  EXPECT_FALSE(world->segmentHits(Vector3d::Zero(), Vector3d::Zero()));

  auto mesh = conformance::makeBoxMesh(Vector3d(100, 100, 100), 2);
  auto scene = sceneOf({{"shell", Shape::triangleMesh(mesh), at(Vector3d::Zero())}});
  auto meshed = makeWorld(plugin_file, scene, bodyOf({Shape::capsule(2.0, 0.0)}));  // length 0: a sphere
  EXPECT_NEAR(only(*meshed, at(Vector3d(0, 0, 60))).distance_mm, 8.0, tolerance_mm);
  EXPECT_TRUE(meshed->segmentHits(Vector3d(0, 0, 50), Vector3d(0, 0, 50))) << "a point on the surface";
  EXPECT_FALSE(meshed->segmentHits(Vector3d(0, 0, 51), Vector3d(0, 0, 51)));
}

}  // namespace narrowgap::collision_tests
