#include "seeding.h"

#include <ompl/base/goals/GoalSampleableRegion.h>

namespace narrowgap::planner_ompl {
namespace ob = ompl::base;

std::uint32_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const auto value = static_cast<std::uint32_t>(z ^ (z >> 32));
  return value == 0 ? 1u : value;
}

ob::PlannerStatus RepeatablePrmStar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get()) == nullptr) {
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  while (const ob::State* st = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(st)));
  if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
  while (const ob::State* st = pis_.nextGoal()) goalM_.push_back(addMilestone(si_->cloneState(st)));
  if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
  if (!sampler_) sampler_ = si_->allocValidStateSampler();

  const auto joined = [&] {
    for (Vertex s : startM_) {
      for (Vertex g : goalM_) {
        if (sameComponent(s, g)) return true;
      }
    }
    return false;
  };
  bool connected = joined();
  unsigned int extra = 0;
  ob::State* work = si_->allocState();
  while (!ptc && !(connected && extra >= improvement_milestones_)) {
    if (!sampler_->sample(work)) continue;
    addMilestone(si_->cloneState(work));
    if (connected) {
      ++extra;
    } else {
      connected = joined();
    }
  }
  si_->freeState(work);
  if (!connected) return ob::PlannerStatus::TIMEOUT;

  ob::PathPtr solution;
  maybeConstructSolution(startM_, goalM_, solution);
  if (!solution) return ob::PlannerStatus::TIMEOUT;
  ob::PlannerSolution psol(solution);
  psol.setPlannerName(getName());
  pdef_->addSolutionPath(psol);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace narrowgap::planner_ompl
