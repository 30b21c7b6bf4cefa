// Shared pieces of the collision conformance tests: closed-form cases and checks.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/conformance/collision_suite.h"

namespace narrowgap::conformance::detail {

Eigen::Isometry3d pose(const Eigen::Vector3d& p_W, double angle_rad = 0.0,
                       const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());

// One body shape against one scene at one pose, with its exact signed distance.
struct Case {
  std::string label;
  std::shared_ptr<SceneGeometry> scene;
  std::shared_ptr<BodyGeometry> body;  // one shape
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  double expected_mm = 0.0;
  bool penetrating = false;
};

std::vector<Case> sphereSphereCases();
std::vector<Case> capsuleBoxCases();
std::vector<Case> capsuleCylinderCases();
std::vector<Case> capsuleMeshCases();
std::vector<Case> boxMeshCases(bool solid);
std::vector<Case> sphereMeshCases(bool solid);

// The largest |reported - expected| over the cases, separated and penetrating.
struct CaseErrors {
  double separated_mm = 0.0;
  double penetrating_mm = 0.0;
};
CaseErrors runCases(const CollisionBackend& backend, const std::vector<Case>& cases, bool expect = true);

// Witness points and normal agree with the distance.
void expectConsistent(const ShapeDistance& d, double tolerance_mm, const std::string& label);

std::shared_ptr<BodyGeometry> singleShapeBody(const Shape& shape);

}  // namespace narrowgap::conformance::detail
