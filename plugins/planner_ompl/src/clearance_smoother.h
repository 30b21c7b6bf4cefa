// Post-processing of a feasible sphere path: pushes it toward the preferred
// clearance with distance gradients (an elastic band whose only force away
// from obstacles is the clearance deficit), then removes vertices where a
// straight segment keeps the clearance. Every accepted move is re-checked, so
// a valid input gives a valid output. Units: mm, frame W.
#pragma once

#include "deadline.h"
#include "path_check.h"
#include "sphere_probe.h"

namespace narrowgap::planner_ompl {

struct SmoothingSettings {
  double preferred_clearance_mm = 15.0;
  double spacing_mm = 4.0;        // waypoint spacing while smoothing
  int iterations = 60;            // sweeps over the waypoints
  double check_spacing_mm = 1.0;  // spacing of the dense segment checks
};

// Subdivides every segment into pieces at most spacing_mm long, keeping the
// original vertices (so that no chord cuts a corner of the valid input).
Polyline subdivide(const Polyline& path, double spacing_mm);

// `path` must be valid; the result starts and ends at the same points and is valid.
Polyline smoothForClearance(SphereProbe& probe, const Polyline& path, const SmoothingSettings& settings,
                            const Deadline& deadline);

// Moves a path that is valid for a smaller sphere (planned in dilated free
// space) until the probe's sphere is free along it: the path is subdivided
// every spacing_mm, each waypoint in collision climbs the clearance gradient,
// and segments still not free are split and retracted again. Start and goal
// stay. Empty when some point cannot be freed.
Polyline retractToFree(SphereProbe& probe, const Polyline& path, double spacing_mm, double check_spacing_mm,
                       const Deadline& deadline);

// Greedy vertex reduction: a run of vertices is replaced by one segment when that
// segment keeps min(preferred, least clearance at the run's vertices) less a small tolerance.
Polyline reduceKeepingClearance(SphereProbe& probe, const Polyline& path, const SmoothingSettings& settings,
                                const Deadline& deadline);

}  // namespace narrowgap::planner_ompl
