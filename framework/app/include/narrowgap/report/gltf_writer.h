// result.glb: the scene, the manikin's collision shapes and the returned
// motion as a glTF 2.0 binary, for Blender or any glTF viewer.
//
// Layout: one root node turns the project's frame (mm, z up) into glTF's
// (metres, y up); under it, one node per obstacle, the manikin's links as a
// node tree (a link's node is a child of its parent link's node, its shapes
// are child nodes holding meshes), the sphere path as a line strip and the gap
// region as a translucent box. The motion is one animation, "motion": a
// translation and a rotation sampler per link node, one key per configuration.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/geometry.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

struct GltfContent {
  const SceneGeometry* scene = nullptr;  // required
  const ManikinModel* model = nullptr;   // required
  // The manikin's configurations in order (q as in model.h); one is a still
  // pose without animation. Must not be empty.
  std::vector<Eigen::VectorXd> motion;
  double seconds_per_configuration = 0.05;
  std::vector<Eigen::Vector3d> path_W;  // sphere path waypoints, mm; fewer than 2: no line
  std::optional<GapRegion> gap;
};

// The bytes of the .glb file. Throws std::invalid_argument for missing
// inputs or a configuration of the wrong size.
std::string glbFile(const GltfContent& content);

}  // namespace narrowgap
