#include "sphere_probe.h"

#include <cmath>

namespace narrowgap::planner_ompl {

double checkMargin(double radius_mm, double spacing_mm) {
  const double half = 0.5 * spacing_mm;
  return std::sqrt(radius_mm * radius_mm + half * half) - radius_mm;
}

Eigen::Vector3d SphereProbe::gradient(const Eigen::Vector3d& p_W, double h_mm) {
  Eigen::Vector3d g;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[axis] = h_mm;
    g[axis] = (clearance(p_W + step) - clearance(p_W - step)) / (2.0 * h_mm);
  }
  return g;
}

}  // namespace narrowgap::planner_ompl
