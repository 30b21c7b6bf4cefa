// Scenes shared by the ompl planner's tests. Units: mm.
#pragma once

#include "narrowgap/conformance/obstacle_world.h"
#include "narrowgap/path_planner.h"

namespace narrowgap::test {

// A wall 20 mm thick across the bounds with a 12 mm square hole on the x axis
// (or none), start and goal 200 mm to either side, off the axis.
inline PathRequest holeScene(conformance::ObstacleWorld& world, bool with_hole = true) {
  const double t = 10.0;
  const double h = 6.0;
  const double far = 200.0;
  if (with_hole) {
    world.addBox({-t, h, -far}, {t, far, far});
    world.addBox({-t, -far, -far}, {t, -h, far});
    world.addBox({-t, -h, h}, {t, h, far});
    world.addBox({-t, -h, -far}, {t, h, -h});
  } else {
    world.addBox({-t, -far, -far}, {t, far, far});
  }
  PathRequest r;
  r.bounds.min_mm = {-250, -120, -120};
  r.bounds.max_mm = {250, 120, 120};
  r.start_W = {-200, 60, -40};
  r.goal_W = {200, 50, 45};
  r.sphere_radius_mm = 5.0;
  r.preferred_clearance_mm = 15.0;
  r.time_limit_s = 5.0;
  return r;
}

// An L-shaped duct 60 mm square.
inline PathRequest corridorScene(conformance::ObstacleWorld& world) {
  world.addBox({-300, -300, -100}, {300, 300, -30});
  world.addBox({-300, -300, 30}, {300, 300, 100});
  world.addBox({-300, -100, -100}, {300, -30, 100});
  world.addBox({30, -100, -100}, {100, 300, 100});
  world.addBox({-300, 30, -100}, {-30, 300, 100});
  PathRequest r;
  r.bounds.min_mm = {-210, -40, -40};
  r.bounds.max_mm = {40, 210, 40};
  r.start_W = {-180, 0, 0};
  r.goal_W = {0, 180, 0};
  r.sphere_radius_mm = 5.0;
  r.preferred_clearance_mm = 15.0;
  r.time_limit_s = 5.0;
  return r;
}

}  // namespace narrowgap::test
