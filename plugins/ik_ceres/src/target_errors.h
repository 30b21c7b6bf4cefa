// How far a configuration is from the hard targets, in the interface's terms
// (IkResult fields), measured by forward kinematics.
#pragma once

#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap::ik_ceres {

struct TargetErrors {
  double position_mm = 0.0;      // largest over the targets
  double orientation_rad = 0.0;  // largest over the oriented targets
  std::vector<bool> met;         // one per target
  bool all_met = true;
};

// Position error |p_WF - p_W|; orientation error the angle of R_W^T R_WF for
// kFull, the tilt of R_WF R_W^T e_z away from e_z for kVerticalAxisFree.
// `data` must hold the frames of the configuration (forwardKinematics and
// updateFrames).
void measureTargets(const KinematicsData& data, const IkProblem& problem, TargetErrors& out);

}  // namespace narrowgap::ik_ceres
