// Dense checks of the sphere's path: validity and clearance along segments.
// Units: mm, frame W.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "sphere_probe.h"

namespace narrowgap::planner_ompl {

using Polyline = std::vector<Eigen::Vector3d>;

double pathLength(const Polyline& path);

struct PathReport {
  bool free = true;
  double min_clearance_mm = std::numeric_limits<double>::infinity();
  std::size_t bad_segment = static_cast<std::size_t>(-1);  // first segment that failed, if any
};

// Samples every segment at most spacing_mm apart, ends included. A sample is
// valid when it lies inside the bounds and its clearance exceeds the probe's
// margin; the path's two end points need only a positive clearance (the
// request's start and goal may sit closer than the margin).
PathReport checkPath(SphereProbe& probe, const Polyline& path, double spacing_mm);

// True when every point of [a, b] keeps clearance >= required_mm (less the
// probe's margin between samples) and is valid. Conservative advancement: where
// the clearance d exceeds required_mm + spacing, the next sample is d - required_mm
// ahead (the clearance is 1-Lipschitz), elsewhere spacing_mm ahead.
bool segmentKeepsClearance(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                           double required_mm, double spacing_mm);

// Validity of the motion a -> b (a assumed valid) by conservative advancement:
// from a sample of clearance d the next is max(d, spacing_mm) ahead (nothing
// within d of it can touch; closer samples are covered by the probe's margin).
// `b_is_end_point`: b is the request's start or goal and needs only d > 0.
// When not free, *last_valid_t (if given) receives the parameter in [0, 1) of
// the last sample found valid.
bool motionFree(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double spacing_mm,
                bool b_is_end_point, double* last_valid_t = nullptr);

// Least clearance over the samples of [a, b] taken at most spacing_mm apart.
double segmentMinClearance(SphereProbe& probe, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                           double spacing_mm);

// The path with vertices inserted so that none is more than spacing_mm from the next.
Polyline densify(const Polyline& path, double spacing_mm);

// String pulling: the path's vertices every spacing_mm, and from each kept
// vertex a straight segment to the farthest later one reached by a run of
// free segments; `passes` times, while the path gets shorter. The route keeps
// its way round the obstacles (through a hole, not round its wall) and
// becomes nearly taut: OMPL's random shortcuts rarely find the line through
// a narrow hole.
Polyline pullTaut(SphereProbe& probe, const Polyline& path, double spacing_mm, double resolution_mm, int passes);

}  // namespace narrowgap::planner_ompl
