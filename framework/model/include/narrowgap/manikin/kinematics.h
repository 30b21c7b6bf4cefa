// Forward kinematics and analytic Jacobians of a ManikinModel, as free
// functions over a per-thread KinematicsData (Pinocchio's Model/Data split).
//
// Jacobians are world-aligned: for a frame F, J (6 x dof) maps q-dot to the
// linear velocity of F's origin in W (rows 0-2, mm per unit of q) and the
// angular velocity of F in W (rows 3-5, rad per unit of q).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "narrowgap/manikin/model.h"

namespace narrowgap {

struct KinematicsData {
  explicit KinematicsData(const ManikinModel& model);

  Eigen::VectorXd q;                    // the configuration of the last forwardKinematics()
  std::vector<Eigen::Isometry3d> X_WL;  // link poses
  std::vector<Eigen::Vector3d> axis_W;  // joint axes in W
  std::vector<Eigen::Vector3d> p_WJ;    // joint origins in W
  std::vector<Eigen::Isometry3d> X_WF;  // frame poses (updateFrames)
  std::vector<Eigen::Isometry3d> X_WS;  // body shape poses (updateShapes)
};

// Link poses, joint axes and origins for configuration q (size dof()).
void forwardKinematics(const ManikinModel& model, KinematicsData& data, const Eigen::VectorXd& q);
// Frame and shape poses from the link poses of the last forwardKinematics().
void updateFrames(const ManikinModel& model, KinematicsData& data);
void updateShapes(const ManikinModel& model, KinematicsData& data);

// 6 x dof world-aligned Jacobian of frame `frame`; columns of joints not on
// its chain are zero. Needs forwardKinematics() and updateFrames().
void frameJacobian(const ManikinModel& model, const KinematicsData& data, int frame, Eigen::MatrixXd& J);

// 3 x dof Jacobian of the velocity of the point p_W (world coordinates, mm),
// taken as rigidly attached to `link`.
void pointJacobian(const ManikinModel& model, const KinematicsData& data, int link, const Eigen::Vector3d& p_W,
                   Eigen::MatrixXd& J);

// Whole-body centre of mass in W (mm) and its 3 x dof Jacobian.
Eigen::Vector3d centerOfMass(const ManikinModel& model, const KinematicsData& data);
void centerOfMassJacobian(const ManikinModel& model, const KinematicsData& data, Eigen::MatrixXd& J);

// q clamped into the joint limits.
Eigen::VectorXd clampToLimits(const ManikinModel& model, const Eigen::VectorXd& q);

}  // namespace narrowgap
