#include "sphere_sampler.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace narrowgap::planner_ompl {
namespace ob = ompl::base;

namespace {
constexpr double kGradientStepMm = 0.25;
constexpr double kClimbSlope = 0.9;  // clearance gained per mm walked while no other obstacle is as near
constexpr double kFirstStepMm = 1.0;
constexpr int kBisections = 6;
constexpr double kMinHintSigmaMm = 0.2;
constexpr double kHintPieceMm = 1.0;
constexpr double kMinWeightClearanceMm = 0.5;  // caps the weight of a piece at 2 per mm
constexpr double kLineSigmasMm[] = {10.0, 30.0, 90.0};
}  // namespace

PathHint::PathHint(const std::vector<Eigen::Vector3d>& path_W, SphereProbe& probe) {
  for (std::size_t i = 0; i < path_W.size(); ++i) {
    if (i == 0) {
      points_.push_back(path_W[0]);
      continue;
    }
    const Eigen::Vector3d& a = path_W[i - 1];
    const Eigen::Vector3d& b = path_W[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kHintPieceMm)));
    for (int k = 1; k <= n; ++k) points_.push_back(k == n ? b : Eigen::Vector3d(a + (b - a) * (double(k) / n)));
  }
  clearance_mm_.reserve(points_.size());
  for (const auto& p : points_) clearance_mm_.push_back(probe.clearance(p));
  double total = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double narrow = std::max(std::min(clearance_mm_[i - 1], clearance_mm_[i]), kMinWeightClearanceMm);
    total += (points_[i] - points_[i - 1]).norm() / narrow;
    cumulative_.push_back(total);
  }
}

Eigen::Vector3d PathHint::at(double u, double* clearance_mm) const {
  if (cumulative_.empty() || !(cumulative_.back() > 0.0)) {
    *clearance_mm = clearance_mm_.empty() ? 0.0 : clearance_mm_.front();
    return points_.empty() ? Eigen::Vector3d::Zero() : points_.front();
  }
  const double w = u * cumulative_.back();
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), w) - cumulative_.begin()),
      cumulative_.size() - 1);
  const double begin = i == 0 ? 0.0 : cumulative_[i - 1];
  const double t = std::clamp((w - begin) / (cumulative_[i] - begin), 0.0, 1.0);
  *clearance_mm = std::min(clearance_mm_[i], clearance_mm_[i + 1]);
  return points_[i] + t * (points_[i + 1] - points_[i]);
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
  } else if (bias_.line && u < bias_.hint_fraction + bias_.line_fraction) {
    sampleLine(p);
  } else if (u >= 1.0 - bias_.medial_fraction * (1.0 - bias_.hint_fraction)) {
    if (!retract(p)) return;
  } else {
    return;
  }
  for (int i = 0; i < 3; ++i) values[i] = p[i];
}

void SphereStateSampler::sampleHint(Eigen::Vector3d& p_W) {
  double clearance = 0.0;
  const Eigen::Vector3d on_path = bias_.hint->at(rng_.uniform01(), &clearance);
  const double sigma = 0.5 * std::max(clearance, kMinHintSigmaMm);
  Eigen::Vector3d q = on_path;
  for (int i = 0; i < 3; ++i) q[i] += rng_.gaussian(0.0, sigma);
  p_W = bias_.probe->inside(q) ? q : on_path;
}

void SphereStateSampler::sampleLine(Eigen::Vector3d& p_W) {
  double clearance = 0.0;
  const Eigen::Vector3d on_line = bias_.line->at(rng_.uniform01(), &clearance);
  const double sigma = kLineSigmasMm[rng_.uniformInt(0, static_cast<int>(std::size(kLineSigmasMm)) - 1)];
  Eigen::Vector3d q = on_line;
  for (int i = 0; i < 3; ++i) q[i] += rng_.gaussian(0.0, sigma);
  if (!bias_.probe->inside(q)) return;  // keep the uniform sample
  p_W = q;
  retract(p_W);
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
    if (!probe.inside(q)) return Walk::kLeft;
    return probe.clearance(q) >= d0 + kClimbSlope * s ? Walk::kClimbing : Walk::kStopped;
  };
  // Exponential search for a distance where the climb stops, then bisection.
  double lo = 0.0;
  double hi = kFirstStepMm;
  for (int doublings = 0;; ++doublings) {
    if (doublings > 1100 || !std::isfinite(hi)) return false;  // past any double: nothing stops the climb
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

}  // namespace narrowgap::planner_ompl
