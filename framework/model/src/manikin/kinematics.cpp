#include "narrowgap/manikin/kinematics.h"

#include <algorithm>
#include <cmath>

namespace narrowgap {

KinematicsData::KinematicsData(const ManikinModel& model)
    : q(Eigen::VectorXd::Zero(model.dof())),
      X_WL(model.links.size(), Eigen::Isometry3d::Identity()),
      axis_W(model.links.size(), Eigen::Vector3d::UnitZ()),
      p_WJ(model.links.size(), Eigen::Vector3d::Zero()),
      X_WF(model.frames.size(), Eigen::Isometry3d::Identity()),
      X_WS(model.body.shapes.size(), Eigen::Isometry3d::Identity()) {}

namespace {

// X_A * X_B into out, through the 3 x 3 and 3 x 1 blocks: out's bottom row
// stays (0 0 0 1) from KinematicsData's construction. What every link, frame
// and shape pose costs, several hundred thousand times a plan.
void compose(const Eigen::Isometry3d& X_A, const Eigen::Isometry3d& X_B, Eigen::Isometry3d& out) {
  out.linear().noalias() = X_A.linear() * X_B.linear();
  out.translation().noalias() = X_A.linear() * X_B.translation();
  out.translation() += X_A.translation();
}

// The index k of the coordinate axis that `axis` is, +e_k or -e_k (sign
// set), or -1.
int coordinateAxis(const Eigen::Vector3d& axis, double* sign) {
  for (int k = 0; k < 3; ++k) {
    if (axis == Eigen::Vector3d::Unit(k) || axis == -Eigen::Vector3d::Unit(k)) {
      *sign = axis[k];
      return k;
    }
  }
  return -1;
}

// R := R * rotation(angle) about coordinate axis k (cosine c, sine s): the
// k-th column stays, the two others turn into each other.
void rotateAboutCoordinateAxis(Eigen::Matrix3d& R, int k, double c, double s) {
  const int i = (k + 1) % 3;
  const int j = (k + 2) % 3;
  const Eigen::Vector3d col_i = R.col(i);
  const Eigen::Vector3d col_j = R.col(j);
  R.col(i) = c * col_i + s * col_j;
  R.col(j) = c * col_j - s * col_i;
}

}  // namespace

void forwardKinematics(const ManikinModel& model, KinematicsData& data, const Eigen::VectorXd& q) {
  data.q = q;
  for (int i = 0; i < model.dof(); ++i) {
    const Link& link = model.links[i];
    // The joint frame J in W; X_WL shares its translation (a revolute joint
    // turns about J's origin) and starts from its rotation.
    Eigen::Isometry3d& X_WL = data.X_WL[i];
    if (link.parent < 0) {
      X_WL.linear() = link.X_PJ.linear();
      X_WL.translation() = link.X_PJ.translation();
    } else {
      compose(data.X_WL[link.parent], link.X_PJ, X_WL);
    }
    data.axis_W[i].noalias() = X_WL.linear() * link.axis_J;
    data.p_WJ[i] = X_WL.translation();
    if (link.type == JointType::kRevolute) {
      double sign = 1.0;
      const int k = coordinateAxis(link.axis_J, &sign);
      if (k >= 0) {
        // About -e_k by q is about e_k by -q.
        Eigen::Matrix3d R = X_WL.linear();
        rotateAboutCoordinateAxis(R, k, std::cos(q[i]), sign * std::sin(q[i]));
        X_WL.linear() = R;
      } else {
        const Eigen::Matrix3d R_WJ = X_WL.linear();
        X_WL.linear().noalias() = R_WJ * Eigen::AngleAxisd(q[i], link.axis_J).toRotationMatrix();
      }
    } else {
      X_WL.translation() += q[i] * data.axis_W[i];
    }
  }
}

void updateFrames(const ManikinModel& model, KinematicsData& data) {
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    compose(data.X_WL[model.frames[f].link], model.frames[f].X_LF, data.X_WF[f]);
  }
}

void updateShapes(const ManikinModel& model, KinematicsData& data) {
  for (std::size_t s = 0; s < model.body.shapes.size(); ++s) {
    const BodyShape& shape = model.body.shapes[s];
    compose(data.X_WL[shape.link], shape.X_LS, data.X_WS[s]);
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
