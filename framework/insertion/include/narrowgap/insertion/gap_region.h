// The task's gap region: an oriented box that judges "hand inside the gap".
#pragma once

#include <Eigen/Core>

#include "narrowgap/insertion/parameters.h"
#include "narrowgap/scene/rpy.h"

namespace narrowgap {

inline bool gapContains(const GapRegion& gap, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_G = rotationFromRpyDeg(gap.rpy_deg).transpose() * (p_W - gap.center_mm);
  return (p_G.cwiseAbs().array() <= 0.5 * gap.size_mm.array()).all();
}

}  // namespace narrowgap
