// Eq. 3 as a least-squares residual: h = -eta/2 (1/d - 1/d*)^2 for d <= d* is
// -r^2 / 2 with r = sqrt(eta) (1/d - 1/d*), so minimising r^2 / 2 maximises h.
// Below d_min (contact, penetration, where 1/d breaks down) r continues along
// its tangent, so the push out of an obstacle stays finite and keeps its sign.
#pragma once

#include <algorithm>
#include <cmath>

namespace narrowgap::ik_gradient {

struct RepulsiveResidual {
  double r = 0.0;      // residual, sqrt(eta) per mm
  double dr_dd = 0.0;  // its derivative with respect to the signed distance d
};

// d, d_star, d_min in mm; zero residual for d >= d_star.
inline RepulsiveResidual repulsiveResidual(double d_mm, double eta, double d_star_mm, double d_min_mm) {
  RepulsiveResidual out;
  if (!(d_mm < d_star_mm) || eta <= 0.0 || d_star_mm <= 0.0) return out;
  const double s = std::sqrt(eta);
  const double d_min = std::min(d_min_mm, 0.5 * d_star_mm);
  if (d_mm >= d_min) {
    out.r = s * (1.0 / d_mm - 1.0 / d_star_mm);
    out.dr_dd = -s / (d_mm * d_mm);
  } else {
    out.dr_dd = -s / (d_min * d_min);
    out.r = s * (1.0 / d_min - 1.0 / d_star_mm) + out.dr_dd * (d_mm - d_min);
  }
  return out;
}

}  // namespace narrowgap::ik_gradient
