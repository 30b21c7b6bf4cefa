// The small helpers that the insertion's parts share (insertion_planner.cpp,
// angle_search.cpp, angle_sampling.cpp, trim_and_improve.cpp,
// failure_reasons.cpp): angles, clocks, the stop flag, how distances and
// parts are named in messages, the width of an opening. Private to
// framework/insertion/src: nothing here is part of the layer's interface.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "narrowgap/collision_world.h"
#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/insertion/insertion_steps.h"

namespace narrowgap::insertion_internal {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Whether the caller asked the plan to stop (InsertionInputs::stop_requested).
inline bool stopRequested(const InsertionInputs& in) { return in.stop_requested && in.stop_requested(); }

// The i-th roll angle of the sweep, degrees (computed from the index, so
// that the reported angles are the study's round numbers).
inline double sweepAngleDeg(const StudyParameters& p, int i) { return p.theta_min_deg + i * p.theta_step_deg; }

// Without task.gap, how far past p_T toward p_G the fingertip must end:
// depth_without_gap_mm, or, when p_G itself lies nearer p_T than that (a
// goal just past the opening, or in the open), p_G's own depth less the
// reached tolerance: a hand whose fingertip is at the goal has arrived.
inline double depthWithoutGapMm(const InsertionOptions& opt, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_G) {
  return std::min(opt.depth_without_gap_mm, (p_G - p_T).norm() - opt.reached_tolerance_mm);
}

// Every roll angle of the sweep, radians.
std::vector<double> sweepAngles(const StudyParameters& p);

// A distance in whole millimetres, as messages print it.
std::string mmText(double value);

// Which part of the hand, or which link, a body shape is.
std::string shapePart(const RigidHand& hand, const ManikinModel& model, int shape);

// A seed for one angle's random stream: independent of the thread that runs
// it, so the search gives the same result for any thread count.
std::uint64_t angleSeed(std::uint64_t seed, Side side, int angle_index);

// The free width of the opening across `direction_W` at p_W: for chords
// through p_W in the plane normal to the direction, every 15 degrees, the
// distance to the obstacles either way (sphere tracing); the narrowest and
// the widest chord, mm (capped at 500 mm each way).
std::pair<double, double> openingWidths(CollisionWorld& world, const Eigen::Vector3d& p_W,
                                        const Eigen::Vector3d& direction_W);

}  // namespace narrowgap::insertion_internal
