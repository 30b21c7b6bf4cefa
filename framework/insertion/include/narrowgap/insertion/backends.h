// The backends one thread works with, and the IK problem that moves a hand.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/path_planner.h"

namespace narrowgap {

// One thread's instances of the three backends.
struct Backends {
  std::unique_ptr<CollisionWorld> collision;
  std::unique_ptr<IkSolver> ik;
  std::unique_ptr<PathPlanner> planner;

  Backends clone() const;
};

// How the manikin stands: the study's manikin.foot_lock, balance_margin and
// slide_radius.
struct Stance {
  std::string foot_lock = "right";  // right | left | both | none: the feet held where they stand
  double balance_margin_mm = 20.0;  // the centre of mass at least this far inside the support polygon
  double slide_radius_mm = 0.0;     // how far an unlocked sole may slide on the floor (0: it stays, turning)
  bool floor = true;                // the plane z = 0 is solid: no body shape but the feet's may go below it
};

// Balance is a soft term in the IK, and ends a little short of where its
// hinge starts: the IK aims this much deeper than the stance's margin, so
// that what it reaches holds the margin itself (the planner checks it).
inline constexpr double kBalanceCushionMm = 5.0;

// The feet a stance locks.
std::vector<Side> lockedFeet(const Stance& stance);

// The IK problem that moves the middle fingertip of `side`: the joints in
// play (root, both legs, spine, that arm except the wrist rotation); the
// locked feet held where they are in q_feet, free to turn about the vertical;
// the other soles flat on the floor at their height in q_feet, free to slide
// within the stance's radius and to turn about the vertical; and balance:
// the centre of mass over the support polygon of both soles (the disc about
// the locked soles for a manikin without sole outlines).
IkProblem handIkProblem(const ManikinModel& model, Side side, const Stance& stance, const Eigen::VectorXd& q_feet);

}  // namespace narrowgap
