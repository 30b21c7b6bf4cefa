#include "path_check.h"

#include <algorithm>
#include <cmath>

namespace narrowgap::planner_ompl {

namespace {

// Probes along one segment past which it is refused, not walked: a segment
// that long, or at coordinates so large that a step no longer moves along
// it, is no path, and walking it would never end (a goal at 1e308 mm).
constexpr double kMaxSegmentSteps = 1e6;

// ceil(length / spacing), at least 1, or 0 when past kMaxSegmentSteps (or not finite).
int segmentSteps(double length_mm, double spacing_mm) {
  const double n = std::ceil(length_mm / spacing_mm);
  if (!(n <= kMaxSegmentSteps)) return 0;
  return std::max(1, static_cast<int>(n));
}

}  // namespace

double pathLength(const Polyline& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

PathReport checkPath(SphereProbe& probe, const Polyline& path, double spacing_mm) {
  PathReport report;
  if (path.empty()) {
    report.free = false;
    return report;
  }
  for (const auto& p : path) {
    if (!probe.inside(p)) {
      report.free = false;
      report.bad_segment = 0;
      return report;
    }
  }
  const auto sample = [&](const Eigen::Vector3d& p, bool end_point) {
    const double d = probe.clearance(p);
    report.min_clearance_mm = std::min(report.min_clearance_mm, d);
    return end_point ? d > 0.0 : d > probe.marginMm();
  };
  if (!sample(path.front(), true)) report.free = false;
  for (std::size_t s = 1; s < path.size() && report.free; ++s) {
    const Eigen::Vector3d& a = path[s - 1];
    const Eigen::Vector3d& b = path[s];
    const int n = segmentSteps((b - a).norm(), spacing_mm);
    if (n == 0) {
      report.free = false;
      report.bad_segment = s - 1;
      break;
    }
    for (int i = 1; i <= n; ++i) {
      const bool end_point = s + 1 == path.size() && i == n;
      const Eigen::Vector3d p = i == n ? b : Eigen::Vector3d(a + (b - a) * (static_cast<double>(i) / n));
      if (!sample(p, end_point)) {
        report.free = false;
        report.bad_segment = s - 1;
        break;
      }
    }
  }
  return report;
}

bool segmentKeepsClearance(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                           double required_mm, double spacing_mm) {
  if (!probe.inside(a_W) || !probe.inside(b_W)) return false;  // the region is convex
  const double length = (b_W - a_W).norm();
  const Eigen::Vector3d direction = length > 0.0 ? Eigen::Vector3d((b_W - a_W) / length) : Eigen::Vector3d::Zero();
  if (segmentSteps(length, spacing_mm) == 0) return false;
  const double floor_mm = std::max(required_mm - probe.marginMm(), probe.marginMm());
  double t = 0.0;
  for (double steps = 0.0; steps <= kMaxSegmentSteps; ++steps) {
    const double d = probe.clearance(a_W + direction * t);
    if (!(d > floor_mm)) return false;  // NaN included
    if (t >= length) return true;
    const double step = std::max(d - required_mm, spacing_mm);
    const double next = std::min(t + step, length);
    if (!(next > t)) return false;  // the step is lost in t's rounding
    t = next;
  }
  return false;
}

bool motionFree(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double spacing_mm,
                bool b_is_end_point, double* last_valid_t) {
  if (last_valid_t != nullptr) *last_valid_t = 0.0;
  if (!probe.inside(b_W)) return false;  // a is inside and the region is convex
  const double length = (b_W - a_W).norm();
  if (length == 0.0) return true;
  if (segmentSteps(length, spacing_mm) == 0) return false;
  const Eigen::Vector3d direction = (b_W - a_W) / length;
  double t = 0.0;
  double d = probe.clearance(a_W);
  for (double steps = 0.0; t < length; ++steps) {
    const double next = std::min(t + std::max(d, spacing_mm), length);
    if (!(next > t) || steps > kMaxSegmentSteps) {  // no progress, or NaN clearance
      if (last_valid_t != nullptr) *last_valid_t = t / length;
      return false;
    }
    d = probe.clearance(a_W + direction * next);
    const bool ok = next == length && b_is_end_point ? d > 0.0 : d > probe.marginMm();
    if (!ok) {
      if (last_valid_t != nullptr) *last_valid_t = t / length;
      return false;
    }
    t = next;
  }
  return true;
}

double segmentMinClearance(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                           double spacing_mm) {
  const int n = segmentSteps((b_W - a_W).norm(), spacing_mm);
  if (n == 0) return -std::numeric_limits<double>::infinity();  // not walked: counts as touching
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    least = std::min(least, probe.clearance(a_W + (b_W - a_W) * (static_cast<double>(i) / n)));
  }
  return least;
}

Polyline densify(const Polyline& path, double spacing_mm) {
  if (path.size() < 2) return path;
  Polyline out{path.front()};
  for (std::size_t s = 1; s < path.size(); ++s) {
    const int steps = segmentSteps((path[s] - path[s - 1]).norm(), spacing_mm);
    const int n = steps == 0 ? 1 : steps;  // a segment too long to walk stays whole
    for (int i = 1; i <= n; ++i) out.push_back(path[s - 1] + (path[s] - path[s - 1]) * (static_cast<double>(i) / n));
  }
  return out;
}

Polyline pullTaut(SphereProbe& probe, const Polyline& path, double spacing_mm, double resolution_mm, int passes) {
  Polyline current = path;
  for (int pass = 0; pass < passes && current.size() > 2; ++pass) {
    const Polyline dense = densify(current, spacing_mm);
    const std::size_t last = dense.size() - 1;
    Polyline out{dense.front()};
    for (std::size_t i = 0; i < last;) {
      // The farthest vertex reached by free segments from dense[i], scanning on
      // until the first one that is not (dense[i] -> dense[i + 1] lies on the
      // path, which is free).
      std::size_t j = i + 1;
      while (j < last && motionFree(probe, dense[i], dense[j + 1], resolution_mm, j + 1 == last)) ++j;
      out.push_back(dense[j]);
      i = j;
    }
    if (!(pathLength(out) < pathLength(current) - 1e-3)) break;
    current = std::move(out);
  }
  return current;
}

}  // namespace narrowgap::planner_ompl
