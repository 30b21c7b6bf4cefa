#include "segment_clearance.h"

#include <algorithm>
#include <vector>

namespace narrowgap::planner_grid {

namespace {

struct Interval {
  Eigen::Vector3d a;
  double c_a;
  Eigen::Vector3d b;
  double c_b;
};

// Below this length an interval is not halved again, mm.
constexpr double kShortestMm = 1e-3;

double lowerBound(const Interval& s) { return 0.5 * (s.c_a + s.c_b - (s.b - s.a).norm()); }

}  // namespace

double leastClearance(const ClearanceFn& clearance, const Eigen::Vector3d& a_W, double c_a, const Eigen::Vector3d& b_W,
                      double c_b, double tolerance_mm) {
  double sampled = std::min(c_a, c_b);  // least clearance actually seen
  double bound = sampled;               // least lower bound of the intervals settled
  std::vector<Interval> open{{a_W, c_a, b_W, c_b}};
  while (!open.empty()) {
    const Interval s = open.back();
    open.pop_back();
    const double lb = lowerBound(s);
    // Never more than half the clearance seen: a free segment gets a positive bound.
    const double slack = std::min(tolerance_mm, 0.5 * std::max(sampled, 0.0));
    if (lb >= sampled - slack || (s.b - s.a).norm() < kShortestMm) {
      bound = std::min(bound, lb);
      continue;
    }
    const Eigen::Vector3d m = 0.5 * (s.a + s.b);
    const double c_m = clearance(m);
    sampled = std::min(sampled, c_m);
    open.push_back({s.a, s.c_a, m, c_m});
    open.push_back({m, c_m, s.b, s.c_b});
  }
  return std::min(bound, sampled);
}

bool clearanceAtLeast(const ClearanceFn& clearance, const Eigen::Vector3d& a_W, double c_a, const Eigen::Vector3d& b_W,
                      double c_b, double threshold_mm) {
  if (c_a < threshold_mm || c_b < threshold_mm) return false;
  std::vector<Interval> open{{a_W, c_a, b_W, c_b}};
  while (!open.empty()) {
    const Interval s = open.back();
    open.pop_back();
    if (lowerBound(s) >= threshold_mm) continue;
    if ((s.b - s.a).norm() < kShortestMm) return false;
    const Eigen::Vector3d m = 0.5 * (s.a + s.b);
    const double c_m = clearance(m);
    if (c_m < threshold_mm) return false;
    open.push_back({s.a, s.c_a, m, c_m});
    open.push_back({m, c_m, s.b, s.c_b});
  }
  return true;
}

}  // namespace narrowgap::planner_grid
