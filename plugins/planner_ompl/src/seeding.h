// Repeatable randomness for OMPL 1.5.
//
// ompl::RNG::setSeed() seeds one process-wide generator of instance seeds, and
// only before the first RNG exists; every RNG created afterwards takes the next
// seed from it, so a plan's outcome would depend on how many RNGs the process
// (or another thread) made before. Instead, every RNG that decides a plan is
// re-seeded locally (RNG::setLocalSeed) from the request's seed and a stream
// number: the state samplers (through the space's sampler allocator), the
// planners' own generators and the simplifier's. Nothing global is touched, so
// plans repeat exactly within a process, across processes and across threads.
// RNGs left alone: GNAT's pivot selection (exact nearest neighbours either way)
// and BIT*'s, which only just-in-time sampling uses (off).
#pragma once

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>

#include <cstdint>
#include <memory>

namespace narrowgap::planner_ompl {

// A non-zero 32-bit seed for one stream of one request (splitmix64).
std::uint32_t streamSeed(std::uint64_t seed, std::uint64_t stream);

// An OMPL planner whose own generator is seeded.
template <class Base>
class SeededPlanner : public Base {
 public:
  using Base::Base;
  void seed(std::uint32_t value) { this->rng_.setLocalSeed(value); }
};

class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  using ompl::geometric::PathSimplifier::PathSimplifier;
  void seed(std::uint32_t value) { rng_.setLocalSeed(value); }
};

// PRM* with a single-threaded solve(): OMPL's PRM checks for a solution in a
// second thread, so when it stops depends on timing. This one adds milestones
// one at a time, notes when start and goal join, adds `improvement_milestones`
// more and then extracts the best path; the time limit still ends it early.
class RepeatablePrmStar : public ompl::geometric::PRMstar {
 public:
  explicit RepeatablePrmStar(const ompl::base::SpaceInformationPtr& si) : PRMstar(si) {}
  void seed(std::uint32_t value) { rng_.setLocalSeed(value); }
  void setImprovementMilestones(unsigned int count) { improvement_milestones_ = count; }
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

 private:
  unsigned int improvement_milestones_ = 500;
};

}  // namespace narrowgap::planner_ompl
