// The optimisation objective of RRTstar, BITstar and PRMstar: path length with
// a surcharge where the sphere's clearance falls short of the preferred one,
// so that the optimum trades length for clearance up to that value and no
// further. Units: mm.
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "sphere_sampler.h"

namespace narrowgap::planner_ompl {

class ClearanceDeficitObjective : public ompl::base::OptimizationObjective {
 public:
  // clearance: the sphere's clearance at a state, mm. Costs:
  //   motion (a, b) = |b - a| * (1 + weight * mean penalty at a, the midpoint and b (Simpson)),
  //   penalty(s) = max(0, 1 - clearance(s) / preferred)^2.
  ClearanceDeficitObjective(const ompl::base::SpaceInformationPtr& si,
                            std::function<double(const Eigen::Vector3d&)> clearance, double preferred_clearance_mm,
                            double weight, std::function<std::uint32_t()> next_seed, SamplingBias bias);

  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // Length, a lower bound of the cost: admissible for BIT* and informed sampling.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // Rejection sampling of the prolate spheroid |x - start| + |x - goal| < cost with a
  // seeded SphereStateSampler (OMPL's own informed samplers hold unseedable RNGs).
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& probDefn,
                                                           unsigned int maxNumberCalls) const override;

 private:
  double penalty(const Eigen::Vector3d& p_W) const;

  std::function<double(const Eigen::Vector3d&)> clearance_;
  double preferred_mm_;
  double weight_;
  std::function<std::uint32_t()> next_seed_;
  SamplingBias bias_;
};

}  // namespace narrowgap::planner_ompl
