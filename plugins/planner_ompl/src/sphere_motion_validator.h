// OMPL motion validation for the sphere by conservative advancement on the
// clearance (motionFree): in open space a motion costs a few distance queries
// instead of one collision query per check_resolution.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>

#include "path_check.h"
#include "sphere_probe.h"

namespace narrowgap::planner_ompl {

class SphereMotionValidator : public ompl::base::MotionValidator {
 public:
  // start_W and goal_W are the request's end points, valid with any positive clearance.
  SphereMotionValidator(const ompl::base::SpaceInformationPtr& si, SphereProbe& probe, double spacing_mm,
                        const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W)
      : MotionValidator(si), probe_(probe), spacing_mm_(spacing_mm), start_W_(start_W), goal_W_(goal_W) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  SphereProbe& probe_;
  double spacing_mm_;
  Eigen::Vector3d start_W_;
  Eigen::Vector3d goal_W_;
};

}  // namespace narrowgap::planner_ompl
