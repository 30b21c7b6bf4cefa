// Making manikins: the built-in anthropometric one and the initial
// configuration of a study. (Manikin files: narrowgap/manikin/manikin_file.h.)
#pragma once

#include <Eigen/Core>
#include <memory>

#include "narrowgap/manikin/model.h"

namespace narrowgap {

// The built-in `default` manikin scaled to a stature (mm), from published
// anthropometry (sources cited in default_manikin.cpp). Throws InputError for
// a stature outside [1400, 2100] mm.
std::shared_ptr<const ManikinModel> buildDefaultManikin(double stature_mm = 1755.0);

// The standing posture (feet together, arms by the sides) with the point
// midway between the ankles at (x, y) on the floor and the manikin facing
// `yaw_rad` (0 faces +x, its left hand side is +y).
Eigen::VectorXd standingConfiguration(const ManikinModel& model, const Eigen::Vector2d& position_mm, double yaw_rad);

}  // namespace narrowgap
