// The initial configuration of a study: the model's standing posture (q = 0,
// by the convention of the built-in manikin and of manikin files) placed on
// the floor and turned by the root joints.
#include <cmath>
#include <numbers>
#include <sstream>

#include "narrowgap/error.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

std::string text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// yaw_rad or an equivalent angle (+-2 pi) within the joint's limits.
double yawWithinLimits(const ManikinModel& model, int joint, double yaw_rad) {
  const Link& link = model.links[joint];
  const double two_pi = 2.0 * std::numbers::pi;
  const double wrapped = std::remainder(yaw_rad, two_pi);
  for (double candidate : {wrapped, wrapped + two_pi, wrapped - two_pi}) {
    if (candidate >= link.lower && candidate <= link.upper) return candidate;
  }
  throw InputError("", 0, "manikin.yaw",
                   "expected a yaw within the limits of RootRotationZ of manikin '" + model.name + "', got " +
                       text(yaw_rad * 180.0 / std::numbers::pi) + " degrees");
}

}  // namespace

Eigen::VectorXd standingConfiguration(const ManikinModel& model, const Eigen::Vector2d& position_mm, double yaw_rad) {
  Eigen::VectorXd q = clampToLimits(model, Eigen::VectorXd::Zero(model.dof()));
  const int yaw = model.jointIndex("RootRotationZ");
  if (yaw >= 0) {
    q[yaw] = yawWithinLimits(model, yaw, yaw_rad);
  } else if (std::abs(std::remainder(yaw_rad, 2.0 * std::numbers::pi)) > 1e-12) {
    throw InputError("", 0, "manikin.yaw",
                     "expected a manikin with a RootRotationZ joint, got manikin '" + model.name + "' without one");
  }

  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateFrames(model, data);
  const int right = model.right_foot.sole, left = model.left_foot.sole;
  const Eigen::Vector3d p_mid = 0.5 * (data.X_WF[right].translation() + data.X_WF[left].translation());
  const Eigen::Vector3d delta(position_mm.x() - p_mid.x(), position_mm.y() - p_mid.y(), -p_mid.z());

  // Sole positions are linear in the root translations: solve for the shift.
  std::vector<int> joints;
  for (const char* name : {"RootTranslationX", "RootTranslationY", "RootTranslationZ"}) {
    const int j = model.jointIndex(name);
    if (j >= 0 && model.links[j].type == JointType::kPrismatic && model.isAncestor(j, model.frames[right].link) &&
        model.isAncestor(j, model.frames[left].link)) {
      joints.push_back(j);
    }
  }
  Eigen::MatrixXd A(3, joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) A.col(k) = data.axis_W[joints[k]];
  const Eigen::VectorXd shift =
      joints.empty() ? Eigen::VectorXd() : Eigen::VectorXd(A.colPivHouseholderQr().solve(delta));
  const double residual = joints.empty() ? delta.norm() : (A * shift - delta).norm();
  if (residual > 1e-6) {
    throw InputError("", 0, "manikin.position",
                     "expected root translation joints able to put the soles of manikin '" + model.name +
                         "' on the floor at the position, got " + text(residual) + " mm out");
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const int j = joints[k];
    q[j] += shift[k];
    if (q[j] < model.links[j].lower || q[j] > model.links[j].upper) {
      throw InputError(
          "", 0, "manikin.position",
          "expected a position within the limits of " + model.links[j].joint_name + ", got " + text(q[j]) + " mm");
    }
  }
  return q;
}

}  // namespace narrowgap
