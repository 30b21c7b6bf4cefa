#include "narrowgap/planner/study_runner.h"

#include <stdexcept>

#include "narrowgap/error.h"

namespace narrowgap {

// Placeholder until the insertion planner lands: checks the plugin names only.
void validateStudy(const Study& study, const PluginRegistry& registry) {
  registry.require(PluginKind::kCollision, study.stack.collision.plugin, study.stack.collision.where);
  registry.require(PluginKind::kIk, study.stack.ik.plugin, study.stack.ik.where);
  registry.require(PluginKind::kPlanner, study.stack.planner.plugin, study.stack.planner.where);
}

RunOutcome runStudy(const Study& study, const PluginRegistry& registry, const RunSettings&) {
  validateStudy(study, registry);
  throw std::runtime_error("no planner stack is available yet");
}

void compareStacks(const Study&, const PluginRegistry&, const CompareSettings&) {
  throw std::runtime_error("no planner stack is available yet");
}

}  // namespace narrowgap
