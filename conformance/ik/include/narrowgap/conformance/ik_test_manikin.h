// A small whole-body manikin built in code: the second fixture of the IK
// conformance suite, independent of the built-in anthropometric one. A 6-DoF
// root at the pelvis, two 6-DoF legs, a 6-DoF spine, two 9-DoF arms (2
// clavicle, 3 shoulder, elbow, JointRight/LeftWristRotation, 2 wrist), rigid
// flat hands with fingertip frames, sole frames, capsule and sphere shapes.
// At q = 0 it stands upright facing +x, soles at z = 0, arms by the sides.
#pragma once

#include <memory>

#include "narrowgap/manikin/model.h"

namespace narrowgap::conformance {

std::shared_ptr<const ManikinModel> buildIkTestManikin();

}  // namespace narrowgap::conformance
