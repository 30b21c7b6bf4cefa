// Whole-body centre of mass and its Jacobian over selected joints in O(dof),
// from subtree masses (the framework's centerOfMassJacobian walks every
// link's chain and allocates; this one runs inside the solver loop).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "narrowgap/manikin/kinematics.h"

namespace narrowgap::ik_gradient {

class CenterOfMass {
 public:
  explicit CenterOfMass(const ManikinModel& model);

  // COM in W (mm) for the link poses in `data` (forwardKinematics done).
  Eigen::Vector3d update(const ManikinModel& model, const KinematicsData& data);

  // 3 x free_joints.size() Jacobian of the COM of the last update(), column i
  // for q[free_joints[i]] (mm per rad or mm per mm).
  void jacobian(const ManikinModel& model, const KinematicsData& data, std::span<const int> free_joints,
                Eigen::Ref<Eigen::MatrixXd> J) const;

 private:
  double total_mass_kg_ = 0.0;
  std::vector<double> subtree_mass_kg_;            // mass of each link's subtree
  std::vector<Eigen::Vector3d> subtree_moment_W_;  // sum of m * p_W over the subtree, kg mm
};

}  // namespace narrowgap::ik_gradient
