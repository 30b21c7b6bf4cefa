// Discretising the sphere path (Fig. 4, line 1).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace narrowgap {

// Points along the polyline equally spaced by arc length, no farther apart
// than spacing_mm, first = polyline.front() (p_1 = p_I) and last =
// polyline.back() (p_N = p_G). A polyline of one point gives that point.
std::vector<Eigen::Vector3d> resampleByArcLength(const std::vector<Eigen::Vector3d>& polyline, double spacing_mm);

double polylineLength(const std::vector<Eigen::Vector3d>& polyline);

}  // namespace narrowgap
