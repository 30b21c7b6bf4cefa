#include "suite_cases.h"

#include <algorithm>
#include <cmath>

#include "narrowgap/conformance/collision_reference.h"

namespace narrowgap::conformance::detail {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

std::shared_ptr<SceneGeometry> sceneOf(const Shape& shape, const Isometry3d& X_WO) {
  auto scene = std::make_shared<SceneGeometry>();
  scene->obstacles.push_back({"obstacle", shape, X_WO});
  scene->workspace.min_mm = Vector3d::Constant(-1000.0);
  scene->workspace.max_mm = Vector3d::Constant(1000.0);
  return scene;
}

// A pose in the obstacle's frame O carried to the world.
Isometry3d inFrame(const Isometry3d& X_WO, const Vector3d& p_O,
                   const Eigen::Matrix3d& R_OS = Eigen::Matrix3d::Identity()) {
  Isometry3d X_OS = Isometry3d::Identity();
  X_OS.linear() = R_OS;
  X_OS.translation() = p_O;
  return X_WO * X_OS;
}

const Eigen::Matrix3d kAlongX = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();  // local z -> x

// A closed box mesh used by the mesh cases: 200 x 160 x 100 mm, 4 x 4 squares a face.
Shape meshBox() { return Shape::triangleMesh(makeBoxMesh(Vector3d(200.0, 160.0, 100.0), 4)); }

}  // namespace

Isometry3d pose(const Vector3d& p_W, double angle_rad, const Vector3d& axis) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  X.translation() = p_W;
  return X;
}

std::shared_ptr<BodyGeometry> singleShapeBody(const Shape& shape) {
  auto body = std::make_shared<BodyGeometry>();
  BodyShape s;
  s.link_name = "probe";
  s.link = 0;
  s.shape = shape;
  body->shapes.push_back(s);
  return body;
}

std::vector<Case> sphereSphereCases() {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(10.0, -20.0, 30.0));
  auto scene = sceneOf(Shape::sphere(20.0), X_WO);
  auto body = singleShapeBody(Shape::sphere(10.0));
  const Vector3d dirs[] = {Vector3d::UnitX(), Vector3d(1.0, 2.0, -2.0).normalized(),
                           Vector3d(-0.3, 0.1, 0.9).normalized()};
  for (const Vector3d& dir : dirs) {
    for (double gap : {5.0, 0.0, -12.0, -25.0}) {
      cases.push_back({"sphere-sphere gap " + std::to_string(gap), scene, body,
                       pose(X_WO.translation() + (30.0 + gap) * dir), gap, gap < 0.0});
    }
  }
  return cases;
}

std::vector<Case> capsuleBoxCases() {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(-40.0, 25.0, 60.0), 0.7, Vector3d(1.0, -2.0, 0.5));
  auto scene = sceneOf(Shape::box(Vector3d(100.0, 80.0, 60.0)), X_WO);
  const double r = 8.0;
  const double length = 40.0;
  auto body = singleShapeBody(Shape::capsule(r, length));
  for (double gap : {7.0, 0.0, -15.0}) {
    // Standing on the top face (z = 30), lower end first.
    cases.push_back({"capsule-box end on face, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(10.0, -5.0, 30.0 + gap + r + 0.5 * length)), gap, gap < 0.0});
    // Lying along x beside the +y face (y = 40).
    cases.push_back({"capsule-box side along face, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(0.0, 40.0 + gap + r, 0.0), kAlongX), gap, gap < 0.0});
  }
  // Across the edge x = 50, z = 30, parallel to y, off by (3, 4) -> axis distance 5.
  cases.push_back(
      {"capsule-box across an edge", scene, body,
       inFrame(X_WO, Vector3d(53.0, 0.0, 34.0), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix()),
       5.0 - r, true});
  return cases;
}

std::vector<Case> capsuleCylinderCases() {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(30.0, 40.0, -10.0), -0.4, Vector3d(0.3, 1.0, 0.2));
  auto scene = sceneOf(Shape::cylinder(30.0, 200.0), X_WO);
  const double r = 8.0;
  const double length = 50.0;
  auto body = singleShapeBody(Shape::capsule(r, length));
  for (double gap : {6.0, 0.0, -13.0}) {
    // Pointing at the side along x, axis end first.
    cases.push_back({"capsule-cylinder end at side, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(30.0 + gap + r + 0.5 * length, 0.0, 10.0), kAlongX), gap, gap < 0.0});
    // Standing on the cap (z = 100), off the axis by 5.
    cases.push_back({"capsule-cylinder end on cap, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(5.0, 0.0, 100.0 + gap + r + 0.5 * length)), gap, gap < 0.0});
    // Parallel to the axis beside the side.
    cases.push_back({"capsule-cylinder parallel, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(0.0, -(30.0 + gap + r), 20.0)), gap, gap < 0.0});
  }
  return cases;
}

std::vector<Case> capsuleMeshCases() {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(15.0, -30.0, 80.0), 0.5, Vector3d(-1.0, 1.0, 2.0));
  auto scene = sceneOf(meshBox(), X_WO);
  const double r = 9.0;
  const double length = 60.0;
  auto body = singleShapeBody(Shape::capsule(r, length));
  for (double gap : {6.0, 0.0, -19.0}) {
    // Standing on the top face (z = 50); deep: the lower end 10 mm in.
    cases.push_back({"capsule-mesh end on face, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(12.0, 7.0, 50.0 + gap + r + 0.5 * length)), gap, gap < 0.0});
  }
  // Lying on the top face across a grid line of the mesh.
  cases.push_back({"capsule-mesh lying on face", scene, body,
                   inFrame(X_WO, Vector3d(3.0, -40.0, 50.0 + 4.0 + r), kAlongX), 4.0, false});
  // Along y above the edge x = 100, z = 50, off by (3, 4).
  cases.push_back(
      {"capsule-mesh over an edge", scene, body,
       inFrame(X_WO, Vector3d(103.0, 0.0, 54.0), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix()),
       5.0 - r, true});
  return cases;
}

std::vector<Case> boxMeshCases(bool solid) {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(-20.0, 10.0, 40.0), -0.6, Vector3d(2.0, 1.0, 1.0));
  auto scene = sceneOf(meshBox(), X_WO);
  auto body = singleShapeBody(Shape::box(Vector3d(60.0, 60.0, 40.0)));
  for (double gap : {4.0, 0.0, -5.0}) {
    cases.push_back({"box-mesh flat on face, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(10.0, 5.0, 50.0 + 20.0 + gap),
                             Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix()),
                     gap, gap < 0.0});
  }
  // A corner down: the lowest corner at 50 + gap.
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.5, Vector3d::UnitX()) * Eigen::AngleAxisd(0.4, Vector3d::UnitY())).toRotationMatrix();
  const double reach = (R.row(2).cwiseAbs() * Vector3d(30.0, 30.0, 20.0))(0);
  for (double gap : {3.0, -4.0}) {
    if (gap < 0.0 && !solid) continue;  // a surface only sees mesh vertices inside the box
    cases.push_back({"box-mesh corner down, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(-20.0, 10.0, 50.0 + gap + reach), R), gap, gap < 0.0});
  }
  return cases;
}

std::vector<Case> sphereMeshCases(bool solid) {
  std::vector<Case> cases;
  const Isometry3d X_WO = pose(Vector3d(5.0, 5.0, -30.0), 1.1, Vector3d(0.0, 1.0, 1.0));
  auto scene = sceneOf(meshBox(), X_WO);
  const double r = 10.0;
  auto body = singleShapeBody(Shape::sphere(r));
  for (double gap : {6.0, 0.0}) {
    cases.push_back({"sphere-mesh over face, gap " + std::to_string(gap), scene, body,
                     inFrame(X_WO, Vector3d(-30.0, 20.0, 50.0 + r + gap)), gap, false});
  }
  // Centre 3 mm inside the top face.
  cases.push_back({"sphere-mesh centre inside by 3", scene, body, inFrame(X_WO, Vector3d(-30.0, 20.0, 47.0)),
                   solid ? -(3.0 + r) : 3.0 - r, true});
  // Wholly inside: centre 40 mm below the top face, 30 from the nearest side...
  cases.push_back({"sphere-mesh wholly inside", scene, body, inFrame(X_WO, Vector3d(0.0, 0.0, 10.0)),
                   solid ? -(40.0 + r) : 40.0 - r, solid});
  // Beyond the corner (100, 80, 50) by (3, 4, 12): 13 from the vertex.
  cases.push_back(
      {"sphere-mesh beyond a corner", scene, body, inFrame(X_WO, Vector3d(103.0, 84.0, 62.0)), 13.0 - r, false});
  return cases;
}

void expectConsistent(const ShapeDistance& d, double tolerance_mm, const std::string& label) {
  EXPECT_NEAR(d.normal_W.norm(), 1.0, 1e-6)
      << label << ": normal " << d.normal_W.transpose() << ", shape witness " << d.p_W_shape.transpose()
      << ", obstacle witness " << d.p_W_obstacle.transpose();
  const Eigen::Vector3d gap = d.p_W_shape - d.p_W_obstacle;
  EXPECT_NEAR(gap.norm(), std::abs(d.distance_mm), tolerance_mm) << label;
  EXPECT_NEAR(d.normal_W.dot(gap), d.distance_mm, tolerance_mm) << label;
}

CaseErrors runCases(const CollisionBackend& backend, const std::vector<Case>& cases, bool expect) {
  CaseErrors errors;
  std::vector<ShapeDistance> out;
  for (const Case& c : cases) {
    auto world = backend.factory(CollisionSetup{c.scene, c.body});
    world->setBodyPoses(std::span<const Eigen::Isometry3d>(&c.X_WS, 1));
    world->bodyDistances(DistanceQuery{}, out);
    if (out.size() != 1) {
      ADD_FAILURE() << c.label << ": expected one answer, got " << out.size();
      continue;
    }
    const double error = std::abs(out[0].distance_mm - c.expected_mm);
    const double tolerance = c.penetrating ? backend.penetrationTolerance() : backend.tolerance_mm;
    (c.penetrating ? errors.penetrating_mm : errors.separated_mm) =
        std::max(c.penetrating ? errors.penetrating_mm : errors.separated_mm, error);
    if (!expect) continue;
    EXPECT_NEAR(out[0].distance_mm, c.expected_mm, tolerance) << c.label;
    EXPECT_EQ(out[0].shape, 0) << c.label;
    EXPECT_EQ(out[0].obstacle, 0) << c.label;
    expectConsistent(out[0], std::max(tolerance, 1e-6), c.label);
  }
  return errors;
}

}  // namespace narrowgap::conformance::detail
