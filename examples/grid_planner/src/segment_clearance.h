// The sphere's clearance along a straight segment, from point queries only.
//
// The clearance c(p) = CollisionWorld::sphereDistance(p, r) is 1-Lipschitz in
// the centre p, so over a segment [a, b] of length L it is at least
// (c(a) + c(b) - L) / 2: when that is positive the whole segment is free, with
// no dense sampling. Where the bound is too weak, the segment is halved.
// Units: mm, world frame W.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace narrowgap::planner_grid {

// c(p): the sphere's signed clearance with its centre at p_W, mm.
using ClearanceFn = std::function<double(const Eigen::Vector3d& p_W)>;

// A lower bound on the least clearance along [a, b], at most `tolerance_mm`
// (and at most half the clearance) below the truth: positive for a free
// segment. c_a and c_b are the clearances at the ends.
double leastClearance(const ClearanceFn& clearance, const Eigen::Vector3d& a_W, double c_a, const Eigen::Vector3d& b_W,
                      double c_b, double tolerance_mm);

// True when the clearance is proven to be at least `threshold_mm` all along
// [a, b]; false as soon as a point below it is found (or the halving gets
// below a micrometre without a proof).
bool clearanceAtLeast(const ClearanceFn& clearance, const Eigen::Vector3d& a_W, double c_a, const Eigen::Vector3d& b_W,
                      double c_b, double threshold_mm);

}  // namespace narrowgap::planner_grid
