// The backends one thread works with, and the IK problem that moves a hand.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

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

// The IK problem that moves the middle fingertip of `side`: the joints in
// play (root, stance legs, spine, that arm except the wrist rotation), the
// locked feet held where they are in q_feet, and balance over them.
IkProblem handIkProblem(const ManikinModel& model, Side side, const std::string& foot_lock,
                        const Eigen::VectorXd& q_feet);

}  // namespace narrowgap
