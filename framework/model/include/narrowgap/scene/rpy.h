// Roll, pitch, yaw as written in study files: degrees about the fixed world
// axes x, y, z, applied in that order, so R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace narrowgap {

// rpy_deg = [roll, pitch, yaw] in degrees.
Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg);

// The inverse, with pitch in [-90, 90] degrees and roll, yaw in (-180, 180].
// At pitch = +-90 (gimbal lock) roll is 0 and yaw carries the whole rotation
// about the vertical, which gives back the same matrix.
Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& R);

// The pose of position p_mm and orientation rpy_deg.
Eigen::Isometry3d poseFromPositionRpy(const Eigen::Vector3d& p_mm, const Eigen::Vector3d& rpy_deg);

}  // namespace narrowgap
