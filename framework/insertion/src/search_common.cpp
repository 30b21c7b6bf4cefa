#include "search_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace narrowgap::insertion_internal {

std::vector<double> sweepAngles(const StudyParameters& p) {
  std::vector<double> out;
  const int count = static_cast<int>(std::floor((p.theta_max_deg - p.theta_min_deg) / p.theta_step_deg + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) out.push_back(sweepAngleDeg(p, i) * kDegToRad);
  return out;
}

std::string mmText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", value);
  return buffer;
}

std::string shapePart(const RigidHand& hand, const ManikinModel& model, int shape) {
  for (std::size_t k = 0; k < hand.shapes.size(); ++k) {
    if (hand.shapes[k] == shape) return hand.part[k];
  }
  return shape >= 0 && shape < static_cast<int>(model.body.shapes.size()) ? model.body.shapes[shape].link_name : "body";
}

std::uint64_t angleSeed(std::uint64_t seed, Side side, int angle_index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(angle_index) * 0xBF58476D1CE4E5B9ull +
                    (side == Side::kLeft ? 0x94D049BB133111EBull : 0ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::pair<double, double> openingWidths(CollisionWorld& world, const Eigen::Vector3d& p_W,
                                        const Eigen::Vector3d& direction_W) {
  constexpr double kMaxChordMm = 500.0;
  const Eigen::Vector3d d = direction_W.normalized();
  const Eigen::Vector3d a = d.unitOrthogonal();
  const Eigen::Vector3d b = d.cross(a);
  const auto reach = [&](const Eigen::Vector3d& w) {
    double t = 0.0;
    for (int k = 0; k < 200 && t < kMaxChordMm; ++k) {
      const double clear = world.sphereDistance(p_W + t * w, 0.0);
      if (clear < 0.05) break;
      t += clear;
    }
    return std::min(t, kMaxChordMm);
  };
  double narrowest = std::numeric_limits<double>::infinity(), widest = 0.0;
  for (int k = 0; k < 12; ++k) {
    const double phi = k * std::numbers::pi / 12.0;
    const Eigen::Vector3d w = std::cos(phi) * a + std::sin(phi) * b;
    const double chord = reach(w) + reach(-w);
    narrowest = std::min(narrowest, chord);
    widest = std::max(widest, chord);
  }
  return {narrowest, widest};
}

}  // namespace narrowgap::insertion_internal
