#include "ompl_search.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <memory>

#include "clearance_objective.h"
#include "options.h"
#include "seeding.h"
#include "sphere_motion_validator.h"

namespace narrowgap::planner_ompl {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Seed streams of one request: per attempt, the planner, the simplifier, then the samplers.
constexpr std::uint64_t kStreamsPerAttempt = 1000;
constexpr std::uint64_t kPlannerStream = 1;
constexpr std::uint64_t kSimplifierStream = 2;
constexpr std::uint64_t kFirstSamplerStream = 100;

Eigen::Vector3d point(const ob::State* s) {
  const auto* values = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1], values[2]};
}

Polyline toPolyline(const og::PathGeometric& path) {
  Polyline out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(point(path.getState(i)));
  return out;
}

// What one OMPL problem needs: the space with seeded samplers, the validity
// checker and resolution, the problem definition and the objective.
struct Problem {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::OptimizationObjectivePtr objective;  // null for RRTConnect
  std::function<std::uint32_t()> next_seed;
};

Problem makeProblem(SphereProbe& probe, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                    const SearchSettings& settings, bool optimizing) {
  Problem p;
  p.space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int axis = 0; axis < 3; ++axis) {
    bounds.setLow(axis, probe.bounds().min_mm[axis]);
    bounds.setHigh(axis, probe.bounds().max_mm[axis]);
  }
  p.space->setBounds(bounds);

  // Every sampler the planners allocate gets the next seed of this attempt.
  const std::uint64_t base = settings.attempt * kStreamsPerAttempt;
  auto counter = std::make_shared<std::uint64_t>(base + kFirstSamplerStream);
  const std::uint64_t seed = settings.seed;
  p.next_seed = [counter, seed] { return streamSeed(seed, (*counter)++); };
  SamplingBias bias;
  bias.probe = &probe;
  bias.medial_fraction = settings.medial_fraction;
  bias.hint = settings.hint;
  bias.hint_fraction = settings.hint ? settings.hint_fraction : 0.0;
  bias.line = settings.line;
  bias.line_fraction = settings.line ? settings.line_fraction : 0.0;
  p.space->setStateSamplerAllocator([next_seed = p.next_seed, bias](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SphereStateSampler>(s, next_seed(), bias);
  });

  p.si = std::make_shared<ob::SpaceInformation>(p.space);
  p.si->setStateValidityChecker([&probe, start_W, goal_W](const ob::State* s) {
    const Eigen::Vector3d q = point(s);
    return q == start_W || q == goal_W || probe.valid(q);
  });
  // OMPL takes the resolution as a fraction of the space's extent; ours is in mm.
  p.si->setStateValidityCheckingResolution(std::min(1.0, settings.check_resolution_mm / p.space->getMaximumExtent()));
  p.si->setMotionValidator(
      std::make_shared<SphereMotionValidator>(p.si, probe, settings.check_resolution_mm, start_W, goal_W));
  p.si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(p.space);
  ob::ScopedState<ob::RealVectorStateSpace> goal(p.space);
  for (int axis = 0; axis < 3; ++axis) {
    start[axis] = start_W[axis];
    goal[axis] = goal_W[axis];
  }
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  p.pdef->setStartAndGoalStates(start, goal);
  if (optimizing) {
    p.objective = std::make_shared<ClearanceDeficitObjective>(
        p.si, [&probe](const Eigen::Vector3d& q) { return probe.clearance(q); }, settings.preferred_clearance_mm,
        settings.clearance_weight, p.next_seed, bias);
    p.pdef->setOptimizationObjective(p.objective);
  }
  return p;
}

ob::PlannerPtr makePlanner(const SearchSettings& settings, const ob::SpaceInformationPtr& si) {
  const std::uint32_t seed = streamSeed(settings.seed, settings.attempt * kStreamsPerAttempt + kPlannerStream);
  if (settings.algorithm == "RRTConnect") {
    auto p = std::make_shared<SeededPlanner<og::RRTConnect>>(si);
    p->seed(seed);
    if (settings.range_mm > 0.0) p->setRange(settings.range_mm);
    return p;
  }
  if (settings.algorithm == "RRTstar") {
    auto p = std::make_shared<SeededPlanner<og::RRTstar>>(si);
    p->seed(seed);
    if (settings.range_mm > 0.0) p->setRange(settings.range_mm);
    return p;
  }
  if (settings.algorithm == "BITstar") return std::make_shared<og::BITstar>(si);
  auto p = std::make_shared<RepeatablePrmStar>(si);
  p->seed(seed);
  p->setImprovementMilestones(static_cast<unsigned int>(settings.improvement_iterations));
  return p;
}

}  // namespace

SearchOutcome searchWithOmpl(SphereProbe& probe, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                             const SearchSettings& settings, const Deadline& deadline) {
  SearchOutcome outcome;
  const bool optimizing = isOptimizingAlgorithm(settings.algorithm);
  Problem problem = makeProblem(probe, start_W, goal_W, settings, optimizing);

  // Repeatable stopping: a budget of iterations for the first solution, then
  // (optimizing planners) a budget of improvement iterations; the deadline ends
  // either early, and only then does the outcome depend on timing.
  bool first_found = false;
  std::uint64_t at_first = 0;
  problem.pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (!first_found) {
          first_found = true;
          at_first = outcome.iterations;
        }
      });
  const bool count_improvement = optimizing && settings.algorithm != "PRMstar";  // PRMstar counts milestones itself
  bool out_of_iterations = false;
  const ob::PlannerTerminationCondition ptc([&] {
    ++outcome.iterations;
    if (deadline.passed()) {
      outcome.stopped_by_time = true;
      return true;
    }
    if (first_found) return count_improvement && outcome.iterations - at_first >= settings.improvement_iterations;
    out_of_iterations =
        settings.first_solution_iterations > 0 && outcome.iterations >= settings.first_solution_iterations;
    return out_of_iterations;
  });

  ob::PlannerPtr planner = makePlanner(settings, problem.si);
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !problem.pdef->hasExactSolution()) {
    outcome.reason = settings.algorithm + " found no path (" + status.asString() + ")";
    return outcome;
  }
  outcome.path = toPolyline(*problem.pdef->getSolutionPath()->as<og::PathGeometric>());
  if (outcome.path.front() != start_W) outcome.path.insert(outcome.path.begin(), start_W);
  if (outcome.path.back() != goal_W) outcome.path.push_back(goal_W);
  outcome.solved = true;
  return outcome;
}

Polyline simplifyWithOmpl(SphereProbe& probe, const Polyline& path, const SearchSettings& settings, int rounds,
                          bool optimizing, const Deadline& deadline) {
  if (rounds <= 0 || path.size() < 3) return path;
  Problem problem = makeProblem(probe, path.front(), path.back(), settings, optimizing);
  og::PathGeometric geometric(problem.si);
  ob::ScopedState<ob::RealVectorStateSpace> state(problem.space);
  for (const auto& p : path) {
    for (int axis = 0; axis < 3; ++axis) state[axis] = p[axis];
    geometric.append(state.get());
  }
  SeededSimplifier simplifier(problem.si, ob::GoalPtr(), problem.objective);
  simplifier.seed(streamSeed(settings.seed, settings.attempt * kStreamsPerAttempt + kSimplifierStream));
  for (int round = 0; round < rounds && !deadline.passed(); ++round) {
    bool changed = simplifier.reduceVertices(geometric);
    changed = simplifier.shortcutPath(geometric) || changed;
    changed = simplifier.collapseCloseVertices(geometric) || changed;
    if (!changed) break;
  }
  Polyline out = toPolyline(geometric);
  if (out.front() != path.front() || out.back() != path.back()) return path;
  return out;
}

}  // namespace narrowgap::planner_ompl
