// The task's gap region: an oriented box that judges "hand inside the gap".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>

#include "narrowgap/study/study.h"

namespace narrowgap {

// Roll, pitch, yaw in degrees about the fixed x, y, z axes, applied in that
// order: R = Rz(yaw) Ry(pitch) Rx(roll) (the study format's convention).
inline Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d r = rpy_deg * (std::numbers::pi / 180.0);
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline bool gapContains(const GapRegion& gap, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_G = rotationFromRpyDeg(gap.rpy_deg).transpose() * (p_W - gap.center_mm);
  return (p_G.cwiseAbs().array() <= 0.5 * gap.size_mm.array()).all();
}

}  // namespace narrowgap
