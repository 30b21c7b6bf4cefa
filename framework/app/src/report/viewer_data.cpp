#include "narrowgap/report/viewer_data.h"

#include <Eigen/Geometry>
#include <charconv>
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

// v rounded to 0.01 as JSON text: the integer of hundredths written out,
// the way JSON reads back the same value as round(v, 0.01) to the last bit
// or two (a tenth of what nlohmann's shortest-double printer costs).
void appendCentis(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  long long n = std::llround(v * 100.0);
  if (n < 0) {
    out += '-';
    n = -n;
  }
  char digits[24];
  const auto [end, ec] = std::to_chars(digits, digits + sizeof(digits), n / 100);
  out.append(digits, end);
  const int frac = static_cast<int>(n % 100);
  if (frac == 0) return;
  out += '.';
  out += static_cast<char>('0' + frac / 10);
  if (frac % 10 != 0) out += static_cast<char>('0' + frac % 10);
}

void appendSurfaceText(std::string& out, const SurfaceMesh& m) {
  out += "\"positions\":[";
  bool first = true;
  for (const auto& p : m.positions_mm) {
    for (int c = 0; c < 3; ++c) {
      if (!first) out += ',';
      first = false;
      appendCentis(out, p[c]);
    }
  }
  out += "],\"indices\":[";
  char digits[16];
  for (std::size_t i = 0; i < m.indices.size(); ++i) {
    if (i) out += ',';
    const auto [end, ec] = std::to_chars(digits, digits + sizeof(digits), m.indices[i]);
    out.append(digits, end);
  }
  out += ']';
}

// A body shape's surface as a document, from the same text: one writer.
json surfaceJson(const SurfaceMesh& m) {
  std::string text = "{";
  appendSurfaceText(text, m);
  text += '}';
  return json::parse(text);
}

void checkContent(const ViewerContent& c) {
  if (!c.model || !c.scene) throw std::invalid_argument("viewerJson: model and scene are required");
  if (c.motions.empty()) throw std::invalid_argument("viewerJson: no motion");
}

// Every key of the viewer's data but "obstacles".
json viewerJsonWithoutObstacles(const ViewerContent& c) {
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
  // Moved in, not listed: an initializer list would copy them.
  json out = json::object();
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

}  // namespace

json viewerJson(const ViewerContent& c) {
  std::string text;
  appendViewerJson(text, c);
  return json::parse(text);
}

void appendViewerJson(std::string& out, const ViewerContent& c) {
  checkContent(c);
  out += "{\"obstacles\":[";
  for (std::size_t i = 0; i < c.scene->obstacles.size(); ++i) {
    const Obstacle& o = c.scene->obstacles[i];
    if (i) out += ',';
    out += '{';
    appendSurfaceText(out, tessellate(o.shape, kObstacleSegments));
    out += ",\"name\":";
    out += json(o.name).dump(-1, ' ', false, json::error_handler_t::replace);
    out += ",\"shape\":";
    out += json(shapeTypeName(o.shape.type)).dump();
    out += ",\"matrix\":";
    out += matrixJson(o.X_WO).dump();
    out += '}';
  }
  out += "],";
  const std::string rest = viewerJsonWithoutObstacles(c).dump(-1, ' ', false, json::error_handler_t::replace);
  out.append(rest, 1, std::string::npos);  // its members after ours: past its '{'
}

}  // namespace narrowgap
