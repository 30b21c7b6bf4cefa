// The box the sphere planner searches in (SceneGeometry::workspace).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap {

// Union of the bounds of every obstacle and of `points_W` (the task's goal and
// start, the manikin's reach, in mm), grown by margin_mm on every side. With
// neither obstacles nor points it is the cube of half-side margin_mm about the
// origin.
Aabb workspaceBounds(const SceneGeometry& scene, const std::vector<Eigen::Vector3d>& points_W, double margin_mm);

// The smallest box holding both.
Aabb mergeBounds(const Aabb& a, const Aabb& b);

}  // namespace narrowgap
