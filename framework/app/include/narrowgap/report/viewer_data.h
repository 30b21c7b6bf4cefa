// The data report.html draws: the scene's and the manikin's shapes as
// triangle surfaces, and each motion as the world poses of the manikin's
// shapes per configuration, with each shape's clearance.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/collision_world.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

struct ViewerMotion {
  std::string label;                            // e.g. "theta 15 (best)"
  std::vector<Eigen::VectorXd> configurations;  // at least one
};

struct ViewerContent {
  const ManikinModel* model = nullptr;   // required
  const SceneGeometry* scene = nullptr;  // required
  // For each shape's clearance; null leaves them out. Its body is moved.
  CollisionWorld* world = nullptr;
  Side side = Side::kRight;             // whose fingertip is traced
  std::vector<ViewerMotion> motions;    // the reported motion first; at least one
  std::vector<Eigen::Vector3d> path_W;  // the discretised sphere path p_1..p_N, mm
  std::optional<GapRegion> gap;
};

// Clearances above this are not computed and read as "far" (null), mm.
inline constexpr double kViewerClearanceCutoffMm = 100.0;

// Keys: obstacles [{name, shape, positions, indices, matrix}], shapes [{link,
// shape, hand, positions, indices}], motions [{label, poses, clearance,
// fingertip}], path, gap. Positions are mm in the shape's frame, flat xyz;
// matrix is 4x4 column-major; poses[k] holds per shape x, y, z, qx, qy, qz, qw.
// Appended to `out` as JSON text, the scene's surfaces written straight as
// text (coordinates as hundredths) instead of built as a JSON document
// first: they are most of a big scene's page (bench/scale.py at 984,800
// triangles, 200,000 drawn: writing the result folder 0.31 -> 0.23 s,
// report.html 12.4 -> 10.2 MB).
void appendViewerJson(std::string& out, const ViewerContent& content);

// The same, read back as a document (for tests and tools).
nlohmann::json viewerJson(const ViewerContent& content);

}  // namespace narrowgap
