#include "narrowgap/insertion/path_resampling.h"

#include <algorithm>
#include <cmath>

namespace narrowgap {

double polylineLength(const std::vector<Eigen::Vector3d>& polyline) {
  double length = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) length += (polyline[i] - polyline[i - 1]).norm();
  return length;
}

std::vector<Eigen::Vector3d> resampleByArcLength(const std::vector<Eigen::Vector3d>& polyline, double spacing_mm) {
  if (polyline.size() < 2) return polyline;
  const double length = polylineLength(polyline);
  const int segments = std::max(1, static_cast<int>(std::ceil(length / spacing_mm - 1e-9)));
  const double step = length / segments;
  std::vector<Eigen::Vector3d> out{polyline.front()};
  std::size_t edge = 1;
  double edge_start = 0.0;  // arc length at polyline[edge - 1]
  for (int k = 1; k < segments; ++k) {
    const double s = k * step;
    while (edge + 1 < polyline.size() && edge_start + (polyline[edge] - polyline[edge - 1]).norm() < s) {
      edge_start += (polyline[edge] - polyline[edge - 1]).norm();
      ++edge;
    }
    const double edge_length = (polyline[edge] - polyline[edge - 1]).norm();
    const double t = edge_length > 0.0 ? std::clamp((s - edge_start) / edge_length, 0.0, 1.0) : 0.0;
    out.push_back(polyline[edge - 1] + t * (polyline[edge] - polyline[edge - 1]));
  }
  out.push_back(polyline.back());
  return out;
}

}  // namespace narrowgap
