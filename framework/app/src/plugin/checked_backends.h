// The wrappers the registry puts around every backend instance it creates, so
// that a misbehaving plugin is reported in one place instead of at every call
// site: each call is forwarded unchanged, an exception escaping the plugin
// becomes PluginError naming it, and results are checked against the
// interface's contract where a wrong value would otherwise travel on silently
// or make the host index out of range:
//
//   collision  distances NaN or -infinity (+infinity means "nothing within
//              range" and passes); for a finite distance, non-finite witness
//              points or normal, or a shape / obstacle index out of range
//   IK         a finite warm start coming back with non-finite values or
//              another size; NaN errors unless the status is kFailed; an
//              unknown status
//   planner    an unknown status; a solved path with fewer than two waypoints,
//              a non-finite waypoint or length, or a NaN clearance
//
// A PluginError already thrown by another wrapped backend (the collision world
// an IK solver or planner calls) passes through unchanged, so the message
// names the plugin that failed first. clone() returns a wrapped clone.
//
// Threading: as the wrapped interface; a wrapper adds no shared state.
#pragma once

#include <memory>
#include <string>

#include "narrowgap/collision_world.h"
#include "narrowgap/ik_solver.h"
#include "narrowgap/path_planner.h"

namespace narrowgap::detail {

// `plugin` is the plugin's name as written in a study ("fcl").
std::unique_ptr<CollisionWorld> checkedCollision(std::unique_ptr<CollisionWorld> inner, std::string plugin,
                                                 const CollisionSetup& setup);
std::unique_ptr<IkSolver> checkedIk(std::unique_ptr<IkSolver> inner, std::string plugin);
std::unique_ptr<PathPlanner> checkedPlanner(std::unique_ptr<PathPlanner> inner, std::string plugin);

}  // namespace narrowgap::detail
