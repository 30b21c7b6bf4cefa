#include "sphere_motion_validator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace narrowgap::planner_ompl {
namespace ob = ompl::base;

namespace {
Eigen::Vector3d point(const ob::State* s) {
  const auto* values = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1], values[2]};
}
}  // namespace

bool SphereMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const Eigen::Vector3d b = point(s2);
  const bool ok = motionFree(probe_, point(s1), b, spacing_mm_, b == start_W_ || b == goal_W_);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool SphereMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& last_valid) const {
  const Eigen::Vector3d b = point(s2);
  double t = 0.0;
  const bool ok = motionFree(probe_, point(s1), b, spacing_mm_, b == start_W_ || b == goal_W_, &t);
  if (ok) {
    ++valid_;
    return true;
  }
  ++invalid_;
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
  last_valid.second = t;
  return false;
}

}  // namespace narrowgap::planner_ompl
