// Turning a validated Study into what the planner works on: the manikin, its
// initial configuration, the scene with its workspace, and the backends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "narrowgap/insertion/backends.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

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

}  // namespace narrowgap
