#include "sphere_sampler.h"

#include <algorithm>
#include <cmath>

namespace narrowgap::ompl_planner {
namespace ob = ompl::base;

namespace {
constexpr double kGradientStepMm = 0.25;
constexpr double kClimbSlope = 0.9;  // clearance gained per mm walked while no other obstacle is as near
constexpr double kFirstStepMm = 1.0;
constexpr int kBisections = 6;
constexpr double kMinHintSigmaMm = 0.2;
}  // namespace

PathHint::PathHint(std::vector<Eigen::Vector3d> points_W) : points(std::move(points_W)) {
  cumulative_mm.reserve(points.size());
  double s = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) s += (points[i] - points[i - 1]).norm();
    cumulative_mm.push_back(s);
  }
}

Eigen::Vector3d PathHint::at(double s_mm) const {
  if (points.size() < 2) return points.empty() ? Eigen::Vector3d::Zero() : points.front();
  const auto it = std::upper_bound(cumulative_mm.begin(), cumulative_mm.end(), s_mm);
  if (it == cumulative_mm.begin()) return points.front();
  if (it == cumulative_mm.end()) return points.back();
  const std::size_t i = static_cast<std::size_t>(it - cumulative_mm.begin());
  const double span = cumulative_mm[i] - cumulative_mm[i - 1];
  const double t = span > 0.0 ? (s_mm - cumulative_mm[i - 1]) / span : 0.0;
  return points[i - 1] + t * (points[i] - points[i - 1]);
}

SphereStateSampler::SphereStateSampler(const ob::StateSpace* space, std::uint32_t seed, SamplingBias bias)
    : RealVectorStateSampler(space), bias_(std::move(bias)) {
  rng_.setLocalSeed(seed);
}

void SphereStateSampler::sampleUniform(ob::State* state) {
  RealVectorStateSampler::sampleUniform(state);
  if (bias_.probe == nullptr) return;
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Eigen::Vector3d p(values[0], values[1], values[2]);
  const double u = rng_.uniform01();
  if (bias_.hint && u < bias_.hint_fraction) {
    sampleHint(p);
  } else if (u >= 1.0 - bias_.medial_fraction * (1.0 - bias_.hint_fraction)) {
    if (!retract(p)) return;
  } else {
    return;
  }
  for (int i = 0; i < 3; ++i) values[i] = p[i];
}

void SphereStateSampler::sampleHint(Eigen::Vector3d& p_W) {
  const PathHint& hint = *bias_.hint;
  const Eigen::Vector3d on_path = hint.at(rng_.uniformReal(0.0, hint.length_mm()));
  const double sigma = 0.5 * std::max(bias_.probe->clearance(on_path), kMinHintSigmaMm);
  Eigen::Vector3d q = on_path;
  for (int i = 0; i < 3; ++i) q[i] += rng_.gaussian(0.0, sigma);
  p_W = bias_.probe->bounds().contains(q) ? q : on_path;
}

bool SphereStateSampler::retract(Eigen::Vector3d& p_W) {
  SphereProbe& probe = *bias_.probe;
  const double d0 = probe.clearance(p_W);
  if (!std::isfinite(d0)) return false;  // no obstacle at all
  const Eigen::Vector3d g = probe.gradient(p_W, kGradientStepMm);
  if (g.norm() < 0.5) return false;  // on a ridge already, or no obstacle in reach
  const Eigen::Vector3d u = g.normalized();
  enum class Walk { kClimbing, kStopped, kLeft };
  const auto walk = [&](double s) {
    const Eigen::Vector3d q = p_W + s * u;
    if (!probe.bounds().contains(q)) return Walk::kLeft;
    return probe.clearance(q) >= d0 + kClimbSlope * s ? Walk::kClimbing : Walk::kStopped;
  };
  // Exponential search for a distance where the climb stops, then bisection.
  double lo = 0.0;
  double hi = kFirstStepMm;
  while (true) {
    const Walk w = walk(hi);
    if (w == Walk::kLeft) return false;
    if (w == Walk::kStopped) break;
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (walk(mid) == Walk::kClimbing) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  p_W += 0.5 * (lo + hi) * u;
  return true;
}

}  // namespace narrowgap::ompl_planner
