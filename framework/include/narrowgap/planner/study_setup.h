// Turning a validated Study into what the planner works on: the manikin, its
// initial configuration, the scene with its workspace, and the backends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/path_planner.h"
#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

// One thread's instances of the three backends.
struct Backends {
  std::unique_ptr<CollisionWorld> collision;
  std::unique_ptr<IkSolver> ik;
  std::unique_ptr<PathPlanner> planner;

  Backends clone() const;
};

struct StackInfo {
  std::string collision, collision_version;
  std::string ik, ik_version;
  std::string planner, planner_version;
};

struct PreparedStudy {
  std::shared_ptr<const ManikinModel> model;
  std::shared_ptr<const SceneGeometry> scene;  // workspace filled in
  Eigen::VectorXd q_standing;                  // the study's posture, placed, joint overrides applied
  std::vector<Side> hands;                     // one, or both for hand: auto
  Backends backends;                           // the calling thread's instances
  StackInfo stack;
};

// Builds the manikin (InputError for a bad stature, manikin file or joint
// override), the scene workspace, and the backends (InputError for an unknown
// plugin or bad options); checks that the sphere S fits at the goal and that
// the manikin's initial configuration is collision free (InputError naming
// the obstacle).
PreparedStudy prepareStudy(const Study& study, const PluginRegistry& registry);

// The IK problem that moves the middle fingertip of `side`: the joints in
// play (root, stance legs, spine, that arm except the wrist rotation), the
// locked feet held where they are in q_feet, and balance over them.
IkProblem handIkProblem(const ManikinModel& model, Side side, const std::string& foot_lock,
                        const Eigen::VectorXd& q_feet);

}  // namespace narrowgap
