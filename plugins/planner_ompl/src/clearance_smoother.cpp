#include "clearance_smoother.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace narrowgap::planner_ompl {
namespace {

constexpr double kGradientStepMm = 0.25;    // finite-difference step of the clearance gradient
constexpr double kPushGain = 0.5;           // share of the clearance deficit corrected per sweep
constexpr double kSmoothGain = 0.5;         // share of the distance to the neighbours' midpoint
constexpr double kSettleMm = 0.01;          // a smaller move counts as converged
constexpr int kBacktracks = 4;              // halvings of a rejected move
constexpr double kReduceToleranceMm = 0.1;  // clearance a shortcut may lose
constexpr int kRetractSteps = 40;           // gradient steps to free one waypoint
constexpr int kRetractSplits = 4;           // halvings of a segment that stays blocked

// [a, b] is free: proven by the 1-Lipschitz clearance when the end clearances
// are large enough for the length, else checked densely.
bool segmentFree(SphereProbe& probe, const Eigen::Vector3d& a, double d_a, const Eigen::Vector3d& b, double d_b,
                 double check_spacing_mm) {
  if (0.5 * (d_a + d_b - (b - a).norm()) > probe.marginMm()) return true;
  return segmentKeepsClearance(probe, a, b, 0.0, check_spacing_mm);
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

// Climbs the clearance gradient from p until the clearance d exceeds target.
bool climbAbove(SphereProbe& probe, Eigen::Vector3d& p, double& d, double target) {
  for (int k = 0; k < kRetractSteps && d <= target; ++k) {
    Eigen::Vector3d g = probe.gradient(p, kGradientStepMm);
    if (!(g.norm() > 1e-6)) return false;
    g.normalize();
    bool moved = false;
    for (double step = std::clamp(target - d + 0.05, 0.02, 1.0); step > 1e-3 && !moved; step *= 0.5) {
      const Eigen::Vector3d c = p + step * g;
      if (!probe.inside(c)) continue;
      const double d_c = probe.clearance(c);
      if (d_c > d) {
        p = c;
        d = d_c;
        moved = true;
      }
    }
    if (!moved) return false;
  }
  return d > target;
}

}  // namespace

Polyline subdivide(const Polyline& path, double spacing_mm) {
  Polyline out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t s = 1; s < path.size(); ++s) {
    const Eigen::Vector3d& a = path[s - 1];
    const Eigen::Vector3d& b = path[s];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_mm)));
    for (int i = 1; i <= n; ++i) out.push_back(i == n ? b : Eigen::Vector3d(a + (b - a) * (double(i) / n)));
  }
  return out;
}

Polyline smoothForClearance(SphereProbe& probe, const Polyline& path, const SmoothingSettings& settings,
                            const Deadline& deadline) {
  Polyline q = subdivide(path, settings.spacing_mm);
  const std::size_t n = q.size();
  if (n < 3 || settings.iterations <= 0) return path;
  const double preferred = settings.preferred_clearance_mm;
  const double max_step = 0.5 * settings.spacing_mm;

  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = probe.clearance(q[i]);
  std::vector<char> active(n, 1);
  active.front() = active.back() = 0;

  for (int sweep = 0; sweep < settings.iterations && !deadline.passed(); ++sweep) {
    std::vector<char> next_active(n, 0);
    bool any = false;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (!active[i]) continue;
      Eigen::Vector3d tangent = q[i + 1] - q[i - 1];
      if (tangent.norm() < 1e-9) continue;
      tangent.normalize();
      // Only moves across the path: along it they would just bunch the waypoints.
      Eigen::Vector3d smooth = 0.5 * (q[i - 1] + q[i + 1]) - q[i];
      smooth -= smooth.dot(tangent) * tangent;
      const double deficit = preferred - d[i];
      Eigen::Vector3d push = Eigen::Vector3d::Zero();
      if (deficit > 0.0) {
        Eigen::Vector3d g = probe.gradient(q[i], kGradientStepMm);
        g -= g.dot(tangent) * tangent;
        push = kPushGain * deficit * g;
      }
      // Candidate moves: with a deficit, smoothing and push together, then the
      // push alone, halved (the two may cancel where the band bends round an
      // obstacle); without one, the smoothing, halved.
      Eigen::Vector3d candidates[kBacktracks + 2];
      int count = 0;
      if (deficit > 0.0) {
        candidates[count++] = clampNorm(kSmoothGain * smooth + push, max_step);
        for (Eigen::Vector3d p = clampNorm(push, max_step); count < kBacktracks + 2; p *= 0.5) candidates[count++] = p;
      } else {
        for (Eigen::Vector3d p = clampNorm(kSmoothGain * smooth, max_step); count < kBacktracks + 1; p *= 0.5) {
          candidates[count++] = p;
        }
      }
      for (int k = 0; k < count; ++k) {
        if (candidates[k].norm() < kSettleMm) continue;
        const Eigen::Vector3d c = q[i] + candidates[k];
        const double d_c = probe.clearance(c);
        // A point short of the preferred clearance may only gain clearance; one
        // that has it may move (to straighten the path) as long as it keeps it.
        const bool better = deficit > 0.0 ? d_c > d[i] + 1e-6 : d_c >= preferred;
        if (better && d_c > probe.marginMm() && probe.inside(c) &&
            segmentFree(probe, q[i - 1], d[i - 1], c, d_c, settings.check_spacing_mm) &&
            segmentFree(probe, c, d_c, q[i + 1], d[i + 1], settings.check_spacing_mm)) {
          q[i] = c;
          d[i] = d_c;
          next_active[i - 1] = next_active[i] = next_active[i + 1] = 1;
          any = true;
          break;
        }
      }
    }
    if (!any) break;
    next_active.front() = next_active.back() = 0;
    active.swap(next_active);
  }
  return q;
}

Polyline retractToFree(SphereProbe& probe, const Polyline& path, double spacing_mm, double check_spacing_mm,
                       const Deadline& deadline) {
  const Polyline q = subdivide(path, spacing_mm);
  if (q.size() < 2) return q;
  const double target = 2.0 * probe.marginMm();
  std::vector<Eigen::Vector3d> p(q.begin(), q.end());
  std::vector<double> d(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    d[i] = probe.clearance(p[i]);
    const bool end_point = i == 0 || i + 1 == p.size();
    if (!end_point && d[i] <= target && !climbAbove(probe, p[i], d[i], target)) return {};
  }
  Polyline out{p.front()};
  // Appends b after a, splitting [a, b] while it is not free.
  const std::function<bool(const Eigen::Vector3d&, double, const Eigen::Vector3d&, double, int)> append =
      [&](const Eigen::Vector3d& a, double d_a, const Eigen::Vector3d& b, double d_b, int splits) {
        if (segmentFree(probe, a, d_a, b, d_b, check_spacing_mm)) {
          out.push_back(b);
          return true;
        }
        if (splits == 0 || deadline.passed()) return false;
        Eigen::Vector3d m = 0.5 * (a + b);
        double d_m = probe.clearance(m);
        if (d_m <= target && !climbAbove(probe, m, d_m, target)) return false;
        return append(a, d_a, m, d_m, splits - 1) && append(m, d_m, b, d_b, splits - 1);
      };
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (!append(p[i - 1], d[i - 1], p[i], d[i], kRetractSplits)) return {};
  }
  return out;
}

Polyline reduceKeepingClearance(SphereProbe& probe, const Polyline& path, const SmoothingSettings& settings,
                                const Deadline& deadline) {
  const std::size_t n = path.size();
  if (n < 3) return path;
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = probe.clearance(path[i]);

  Polyline out{path.front()};
  std::size_t i = 0;
  const auto shortcutOk = [&](std::size_t j) {
    const double least = *std::min_element(d.begin() + i, d.begin() + j + 1);
    const double required = std::min(settings.preferred_clearance_mm, least) - kReduceToleranceMm;
    return segmentKeepsClearance(probe, path[i], path[j], required, settings.check_spacing_mm);
  };
  while (i + 1 < n) {
    if (deadline.passed()) {
      out.insert(out.end(), path.begin() + i + 1, path.end());
      break;
    }
    // Exponential then binary search for the farthest vertex a shortcut reaches.
    std::size_t good = i + 1;
    std::size_t bad = n;
    for (std::size_t stride = 2;; stride *= 2) {
      const std::size_t j = std::min(i + stride, n - 1);
      if (j <= good) break;
      if (shortcutOk(j)) {
        good = j;
        if (j == n - 1) break;
      } else {
        bad = j;
        break;
      }
    }
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      if (shortcutOk(mid)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    out.push_back(path[good]);
    i = good;
  }
  return out;
}

}  // namespace narrowgap::planner_ompl
