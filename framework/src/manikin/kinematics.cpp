#include "narrowgap/manikin/kinematics.h"

#include <algorithm>

namespace narrowgap {

KinematicsData::KinematicsData(const ManikinModel& model)
    : q(Eigen::VectorXd::Zero(model.dof())),
      X_WL(model.links.size(), Eigen::Isometry3d::Identity()),
      axis_W(model.links.size(), Eigen::Vector3d::UnitZ()),
      p_WJ(model.links.size(), Eigen::Vector3d::Zero()),
      X_WF(model.frames.size(), Eigen::Isometry3d::Identity()),
      X_WS(model.body.shapes.size(), Eigen::Isometry3d::Identity()) {}

void forwardKinematics(const ManikinModel& model, KinematicsData& data, const Eigen::VectorXd& q) {
  data.q = q;
  for (int i = 0; i < model.dof(); ++i) {
    const Link& link = model.links[i];
    const Eigen::Isometry3d& X_WP = link.parent < 0 ? Eigen::Isometry3d::Identity() : data.X_WL[link.parent];
    const Eigen::Isometry3d X_WJ = X_WP * link.X_PJ;
    Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
    if (link.type == JointType::kRevolute) {
      X_JL.linear() = Eigen::AngleAxisd(q[i], link.axis_J).toRotationMatrix();
    } else {
      X_JL.translation() = q[i] * link.axis_J;
    }
    data.X_WL[i] = X_WJ * X_JL;
    data.axis_W[i] = X_WJ.linear() * link.axis_J;
    data.p_WJ[i] = X_WJ.translation();
  }
}

void updateFrames(const ManikinModel& model, KinematicsData& data) {
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    data.X_WF[f] = data.X_WL[model.frames[f].link] * model.frames[f].X_LF;
  }
}

void updateShapes(const ManikinModel& model, KinematicsData& data) {
  for (std::size_t s = 0; s < model.body.shapes.size(); ++s) {
    const BodyShape& shape = model.body.shapes[s];
    data.X_WS[s] = data.X_WL[shape.link] * shape.X_LS;
  }
}

namespace {

// Writes the linear (and, when `angular`, the angular) velocity columns of a
// point p_W attached to `link` into J, rows 0-2 and 3-5.
void chainColumns(const ManikinModel& model, const KinematicsData& data, int link, const Eigen::Vector3d& p_W,
                  bool angular, Eigen::MatrixXd& J) {
  for (int j = link; j >= 0; j = model.links[j].parent) {
    const Eigen::Vector3d& a = data.axis_W[j];
    if (model.links[j].type == JointType::kRevolute) {
      J.block<3, 1>(0, j) = a.cross(p_W - data.p_WJ[j]);
      if (angular) J.block<3, 1>(3, j) = a;
    } else {
      J.block<3, 1>(0, j) = a;
    }
  }
}

}  // namespace

void frameJacobian(const ManikinModel& model, const KinematicsData& data, int frame, Eigen::MatrixXd& J) {
  J.setZero(6, model.dof());
  chainColumns(model, data, model.frames[frame].link, data.X_WF[frame].translation(), true, J);
}

void pointJacobian(const ManikinModel& model, const KinematicsData& data, int link, const Eigen::Vector3d& p_W,
                   Eigen::MatrixXd& J) {
  J.setZero(3, model.dof());
  chainColumns(model, data, link, p_W, false, J);
}

Eigen::Vector3d centerOfMass(const ManikinModel& model, const KinematicsData& data) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    sum += model.links[i].mass_kg * (data.X_WL[i] * model.links[i].com_L);
    mass += model.links[i].mass_kg;
  }
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

void centerOfMassJacobian(const ManikinModel& model, const KinematicsData& data, Eigen::MatrixXd& J) {
  J.setZero(3, model.dof());
  Eigen::MatrixXd Ji(3, model.dof());
  const double mass = model.totalMass();
  if (mass <= 0.0) return;
  for (int i = 0; i < model.dof(); ++i) {
    if (model.links[i].mass_kg == 0.0) continue;
    Ji.setZero();
    chainColumns(model, data, i, data.X_WL[i] * model.links[i].com_L, false, Ji);
    J += (model.links[i].mass_kg / mass) * Ji;
  }
}

Eigen::VectorXd clampToLimits(const ManikinModel& model, const Eigen::VectorXd& q) {
  Eigen::VectorXd out = q;
  for (int i = 0; i < model.dof(); ++i) out[i] = std::clamp(q[i], model.links[i].lower, model.links[i].upper);
  return out;
}

}  // namespace narrowgap
