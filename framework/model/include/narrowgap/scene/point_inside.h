// Whether a point lies inside an obstacle, so that a study whose goal (or
// start) is inside one can be rejected before planning, naming the obstacle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "narrowgap/geometry.h"

namespace narrowgap {

// True when p_W lies inside or on the boundary of `shape` placed at X_WS.
// Primitives are solids and tested exactly. A mesh is taken as the solid that
// its surface encloses: a ray-parity test (majority of three rays), which is
// right for closed, consistently meshed surfaces only; for an open mesh the
// answer is not meaningful.
bool pointInsideShape(const Shape& shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& p_W);

// Index of the first obstacle of `scene` that contains p_W, if any.
std::optional<std::size_t> obstacleContaining(const SceneGeometry& scene, const Eigen::Vector3d& p_W);

}  // namespace narrowgap
