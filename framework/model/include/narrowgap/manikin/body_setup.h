// Finishing a manikin's collision model once its links and shapes exist: which
// shapes make up each hand and arm, and which shape pairs the self-collision
// queries test. Shared by the built-in manikin and the manikin file loader.
//
// Shapes here are swept spheres only (spheres and capsules), so distances are
// exact closed forms: the distance between the core segments less the radii.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "narrowgap/manikin/model.h"

namespace narrowgap::manikin_detail {

// Pairs closer than this (mm) in the standing or neutral posture count as
// touching there and are left out of BodyGeometry::self_pairs: a pair that
// starts in contact would read as a self-collision before anything moves.
inline constexpr double kSelfPairMarginMm = 10.0;

// The core segment of a sphere (both ends at its centre) or capsule, in W.
std::pair<Eigen::Vector3d, Eigen::Vector3d> coreSegment(const Shape& shape, const Eigen::Isometry3d& X_WS);

// Signed distance (mm) between two sphere-or-capsule shapes placed at X_WA and X_WB.
double sweptSphereDistance(const Shape& a, const Eigen::Isometry3d& X_WA, const Shape& b,
                           const Eigen::Isometry3d& X_WB);

// The nearest ancestor of `link` that carries a shape (or -1): the body
// segment a link hangs from once the shapeless links of multi-DoF joints are
// skipped.
int nearestShapedAncestor(const ManikinModel& model, int link);

// Fills hand.hand_shapes (shapes on links strictly below the wrist rotation
// link) and hand.arm_shapes (the other shapes of the subtree of
// hand.shoulder_root). Needs wrist_rotation and shoulder_root set.
void assignArmShapes(const ManikinModel& model, HandInfo& hand);

// Shape pairs (first < second) on links that are neither the same nor
// adjacent segments, and that are more than margin_mm apart in every posture.
std::vector<std::pair<int, int>> selfCollisionPairs(const ManikinModel& model,
                                                    const std::vector<Eigen::VectorXd>& postures,
                                                    double margin_mm = kSelfPairMarginMm);

// The standing posture q = 0 (clamped into the limits) and the neutral one.
std::vector<Eigen::VectorXd> referencePostures(const ManikinModel& model);

}  // namespace narrowgap::manikin_detail
