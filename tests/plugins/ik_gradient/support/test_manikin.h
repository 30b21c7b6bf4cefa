// A small manikin for the gradient IK tests, built in code (and unlike the
// conformance suite's: zero comfort weight on the root, a stiff spine, soft
// arms, capsules with self pairs hand-thigh and thorax-arm): a 6-DoF root, a spine, two
// 9-DoF arms with fingertip frames, two 6-DoF legs with sole frames, masses,
// capsule body shapes and a few self-collision pairs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "narrowgap/manikin/model.h"

namespace narrowgap::testing {

std::shared_ptr<const ManikinModel> buildTestManikin();

// Standing on both soles at the world origin, facing +x, arms slightly bent.
Eigen::VectorXd testStandingConfiguration(const ManikinModel& model);

// The joints the insertion planner frees for the right hand: the root, the
// right (stance) leg, the spine and the right arm without its wrist rotation.
std::vector<int> rightArmFreeJoints(const ManikinModel& model);

}  // namespace narrowgap::testing
