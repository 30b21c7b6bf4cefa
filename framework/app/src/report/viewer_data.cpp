#include "narrowgap/report/viewer_data.h"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/report/tessellation.h"
#include "narrowgap/scene/rpy.h"

namespace narrowgap {
namespace {

using nlohmann::json;

// Rounded to keep the page small: 0.01 mm is far below what a screen shows.
double round(double v, double step) { return std::round(v / step) * step; }

json surfaceJson(const SurfaceMesh& m) {
  // Reserved: a scene's surfaces are most of the page, and grown by doubling
  // they would be copied and their memory touched afresh at every step.
  json positions = json::array(), indices = json::array();
  positions.get_ref<json::array_t&>().reserve(3 * m.positions_mm.size());
  indices.get_ref<json::array_t&>().reserve(m.indices.size());
  for (const auto& p : m.positions_mm)
    for (int c = 0; c < 3; ++c) positions.push_back(round(p[c], 0.01));
  for (std::uint32_t i : m.indices) indices.push_back(i);
  json out = json::object();
  out["positions"] = std::move(positions);
  out["indices"] = std::move(indices);
  return out;
}

json matrixJson(const Eigen::Isometry3d& X) {
  json out = json::array();
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) out.push_back(X.matrix()(row, col));
  return out;
}

bool isHandShape(const ManikinModel& model, int shape) {
  for (const HandInfo* hand : {&model.right_hand, &model.left_hand})
    for (int s : hand->hand_shapes)
      if (s == shape) return true;
  return false;
}

json motionJson(const ViewerContent& c, const ViewerMotion& motion) {
  const ManikinModel& model = *c.model;
  KinematicsData data(model);
  std::vector<ShapeDistance> distances;
  json poses = json::array(), clearance = json::array(), fingertip = json::array(), least = json::array();
  for (const Eigen::VectorXd& q : motion.configurations) {
    forwardKinematics(model, data, q);
    updateFrames(model, data);
    updateShapes(model, data);
    json pose = json::array();
    for (const Eigen::Isometry3d& X : data.X_WS) {
      const Eigen::Quaterniond r(X.linear());
      for (int i = 0; i < 3; ++i) pose.push_back(round(X.translation()[i], 0.01));
      for (double v : {r.x(), r.y(), r.z(), r.w()}) pose.push_back(round(v, 1e-6));
    }
    poses.push_back(std::move(pose));
    const Eigen::Vector3d tip = data.X_WF[model.hand(c.side).end_effector].translation();
    fingertip.push_back({round(tip.x(), 0.01), round(tip.y(), 0.01), round(tip.z(), 0.01)});
    if (c.world) {
      c.world->setBodyPoses(data.X_WS);
      DistanceQuery query;
      query.max_distance_mm = kViewerClearanceCutoffMm;
      c.world->bodyDistances(query, distances);
      json row = json::array();
      for (std::size_t s = 0; s < data.X_WS.size(); ++s) row.push_back(nullptr);
      double low = INFINITY;
      for (const ShapeDistance& d : distances) {
        if (d.shape < 0 || d.shape >= static_cast<int>(row.size()) || !std::isfinite(d.distance_mm)) continue;
        if (d.distance_mm > kViewerClearanceCutoffMm) continue;
        row[d.shape] = round(d.distance_mm, 0.01);
        low = std::min(low, d.distance_mm);
      }
      clearance.push_back(std::move(row));
      least.push_back(std::isfinite(low) ? json(round(low, 0.01)) : json(nullptr));
    }
  }
  json out = json::object();
  out["label"] = motion.label;
  out["poses"] = std::move(poses);
  out["clearance"] = std::move(clearance);
  out["least_clearance"] = std::move(least);
  out["fingertip"] = std::move(fingertip);
  return out;
}

}  // namespace

json viewerJson(const ViewerContent& c) {
  if (!c.model || !c.scene) throw std::invalid_argument("viewerJson: model and scene are required");
  if (c.motions.empty()) throw std::invalid_argument("viewerJson: no motion");
  json obstacles = json::array();
  for (const Obstacle& o : c.scene->obstacles) {
    json entry = surfaceJson(tessellate(o.shape, kObstacleSegments));
    entry["name"] = o.name;
    entry["shape"] = shapeTypeName(o.shape.type);
    entry["matrix"] = matrixJson(o.X_WO);
    obstacles.push_back(std::move(entry));
  }
  json shapes = json::array();
  for (std::size_t s = 0; s < c.model->body.shapes.size(); ++s) {
    const BodyShape& shape = c.model->body.shapes[s];
    json entry = surfaceJson(tessellate(shape.shape, 20));
    entry["link"] = shape.link_name;
    entry["shape"] = shapeTypeName(shape.shape.type);
    entry["hand"] = isHandShape(*c.model, static_cast<int>(s));
    shapes.push_back(std::move(entry));
  }
  json motions = json::array();
  for (const ViewerMotion& m : c.motions) {
    for (const auto& q : m.configurations) {
      if (q.size() != c.model->dof()) throw std::invalid_argument("viewerJson: a configuration has the wrong size");
    }
    if (!m.configurations.empty()) motions.push_back(motionJson(c, m));
  }
  json path = json::array();
  for (const auto& p : c.path_W) path.push_back({round(p.x(), 0.01), round(p.y(), 0.01), round(p.z(), 0.01)});
  // Moved in, not listed: an initializer list would copy the scene's
  // surfaces, most of the page.
  json out = json::object();
  out["obstacles"] = std::move(obstacles);
  out["shapes"] = std::move(shapes);
  out["motions"] = std::move(motions);
  out["path"] = std::move(path);
  out["clearance_cutoff"] = kViewerClearanceCutoffMm;
  out["gap"] = nullptr;
  if (c.gap) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotationFromRpyDeg(c.gap->rpy_deg);
    X.translation() = c.gap->center_mm;
    out["gap"] = {{"size", {c.gap->size_mm.x(), c.gap->size_mm.y(), c.gap->size_mm.z()}}, {"matrix", matrixJson(X)}};
  }
  return out;
}

}  // namespace narrowgap
