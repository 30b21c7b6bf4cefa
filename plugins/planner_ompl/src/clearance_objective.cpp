#include "clearance_objective.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace narrowgap::planner_ompl {
namespace ob = ompl::base;

namespace {

constexpr unsigned int kMaxRejections = 1000;  // per informed sample

Eigen::Vector3d point(const ob::State* s) {
  const auto* values = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1], values[2]};
}

// Uniform (and medial) samples kept when they fall inside the informed set.
class SpheroidRejectionSampler : public ob::InformedSampler {
 public:
  SpheroidRejectionSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls, std::uint32_t seed,
                           SamplingBias bias)
      : InformedSampler(pdef, max_calls), base_(space_.get(), seed, std::move(bias)) {
    start_ = point(pdef->getStartState(0));
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef->getGoal().get());
    goal_ = goal != nullptr ? point(goal->getState()) : start_;
    focal_distance_ = (goal_ - start_).norm();
  }

  bool sampleUniform(ob::State* s, const ob::Cost& max_cost) override {
    return sampleUniform(s, ob::Cost(0.0), max_cost);
  }
  bool sampleUniform(ob::State* s, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    const unsigned int attempts = std::min(numIters_, kMaxRejections);
    for (unsigned int i = 0; i < attempts; ++i) {
      base_.sampleUniform(s);
      const Eigen::Vector3d p = point(s);
      const double h = (p - start_).norm() + (p - goal_).norm();
      if (h >= min_cost.value() && h < max_cost.value()) return true;
    }
    return false;
  }
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ob::Cost& cost) const override {
    const double whole = space_->getMeasure();
    const double c = cost.value();
    if (!std::isfinite(c)) return whole;
    if (c <= focal_distance_) return 0.0;
    const double a = 0.5 * c;
    const double b = 0.5 * std::sqrt(c * c - focal_distance_ * focal_distance_);
    return std::min(whole, 4.0 / 3.0 * M_PI * a * b * b);
  }

 private:
  SphereStateSampler base_;
  Eigen::Vector3d start_;
  Eigen::Vector3d goal_;
  double focal_distance_ = 0.0;
};

}  // namespace

ClearanceDeficitObjective::ClearanceDeficitObjective(const ob::SpaceInformationPtr& si,
                                                     std::function<double(const Eigen::Vector3d&)> clearance,
                                                     double preferred_clearance_mm, double weight,
                                                     std::function<std::uint32_t()> next_seed, SamplingBias bias)
    : ob::OptimizationObjective(si),
      clearance_(std::move(clearance)),
      preferred_mm_(preferred_clearance_mm),
      weight_(weight),
      next_seed_(std::move(next_seed)),
      bias_(std::move(bias)) {
  description_ = "length with a clearance deficit surcharge";
  // Never "satisfied": the planners stop on their iteration budget or the time limit.
  setCostThreshold(ob::Cost(0.0));
  setCostToGoHeuristic(&ob::goalRegionCostToGo);
}

double ClearanceDeficitObjective::penalty(const Eigen::Vector3d& p_W) const {
  if (preferred_mm_ <= 0.0) return 0.0;
  const double deficit = std::max(0.0, 1.0 - clearance_(p_W) / preferred_mm_);
  return deficit * deficit;
}

ob::Cost ClearanceDeficitObjective::stateCost(const ob::State* s) const { return ob::Cost(penalty(point(s))); }

ob::Cost ClearanceDeficitObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const Eigen::Vector3d a = point(s1);
  const Eigen::Vector3d b = point(s2);
  const double length = (b - a).norm();
  if (weight_ <= 0.0 || length == 0.0) return ob::Cost(length);
  const double mean = (penalty(a) + 4.0 * penalty(0.5 * (a + b)) + penalty(b)) / 6.0;
  return ob::Cost(length * (1.0 + weight_ * mean));
}

ob::Cost ClearanceDeficitObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((point(s2) - point(s1)).norm());
}

ob::InformedSamplerPtr ClearanceDeficitObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr& probDefn,
                                                                            unsigned int maxNumberCalls) const {
  return std::make_shared<SpheroidRejectionSampler>(probDefn, maxNumberCalls, next_seed_(), bias_);
}

}  // namespace narrowgap::planner_ompl
