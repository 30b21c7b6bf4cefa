#include "narrowgap/scene/rpy.h"

#include <cmath>
#include <numbers>

namespace narrowgap {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}  // namespace

Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d rpy = rpy_deg * kDegToRad;
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& R) {
  // R(2,0) = -sin(pitch); R(2,1) = cos(pitch) sin(roll); R(2,2) = cos(pitch) cos(roll);
  // R(1,0) = cos(pitch) sin(yaw); R(0,0) = cos(pitch) cos(yaw).
  // atan2 rather than asin(-R(2,0)), which loses half the digits near +-90 degrees.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  double roll = 0.0;
  double yaw = 0.0;
  if (std::hypot(R(2, 1), R(2, 2)) > 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only yaw -+ roll is defined; put it all in yaw (R(0,1) = -sin(yaw) when roll = 0).
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) * kRadToDeg;
}

Eigen::Isometry3d poseFromPositionRpy(const Eigen::Vector3d& p_mm, const Eigen::Vector3d& rpy_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotationFromRpyDeg(rpy_deg);
  X.translation() = p_mm;
  return X;
}

}  // namespace narrowgap
