#include "narrowgap/manikin/body_setup.h"

#include <algorithm>
#include <cmath>

#include "narrowgap/closest_points.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap::manikin_detail {

std::pair<Eigen::Vector3d, Eigen::Vector3d> coreSegment(const Shape& shape, const Eigen::Isometry3d& X_WS) {
  const double half = shape.type == ShapeType::kCapsule ? 0.5 * shape.length_mm : 0.0;
  return {X_WS * Eigen::Vector3d(0.0, 0.0, -half), X_WS * Eigen::Vector3d(0.0, 0.0, half)};
}

double sweptSphereDistance(const Shape& a, const Eigen::Isometry3d& X_WA, const Shape& b,
                           const Eigen::Isometry3d& X_WB) {
  const auto [a0, a1] = coreSegment(a, X_WA);
  const auto [b0, b1] = coreSegment(b, X_WB);
  return std::sqrt(closestPointsOfSegments(a0, a1, b0, b1).distance_sq) - a.radius_mm - b.radius_mm;
}

int nearestShapedAncestor(const ManikinModel& model, int link) {
  std::vector<bool> shaped(model.links.size(), false);
  for (const auto& s : model.body.shapes) shaped[s.link] = true;
  for (int i = model.links[link].parent; i >= 0; i = model.links[i].parent) {
    if (shaped[i]) return i;
  }
  return -1;
}

void assignArmShapes(const ManikinModel& model, HandInfo& hand) {
  hand.hand_shapes.clear();
  hand.arm_shapes.clear();
  for (int s = 0; s < static_cast<int>(model.body.shapes.size()); ++s) {
    const int link = model.body.shapes[s].link;
    if (link != hand.wrist_rotation && model.isAncestor(hand.wrist_rotation, link)) {
      hand.hand_shapes.push_back(s);
    } else if (model.isAncestor(hand.shoulder_root, link)) {
      hand.arm_shapes.push_back(s);
    }
  }
}

std::vector<Eigen::VectorXd> referencePostures(const ManikinModel& model) {
  return {clampToLimits(model, Eigen::VectorXd::Zero(model.dof())), model.neutralConfiguration()};
}

std::vector<std::pair<int, int>> selfCollisionPairs(const ManikinModel& model,
                                                    const std::vector<Eigen::VectorXd>& postures, double margin_mm) {
  const int n = static_cast<int>(model.body.shapes.size());
  std::vector<int> segment_parent(model.links.size());
  for (int l = 0; l < model.dof(); ++l) segment_parent[l] = nearestShapedAncestor(model, l);
  const auto adjacent = [&](int la, int lb) {
    return la == lb || segment_parent[la] == lb || segment_parent[lb] == la;
  };

  std::vector<std::vector<bool>> apart(n, std::vector<bool>(n, true));
  KinematicsData data(model);
  for (const auto& q : postures) {
    forwardKinematics(model, data, q);
    updateShapes(model, data);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const auto& a = model.body.shapes[i];
        const auto& b = model.body.shapes[j];
        if (sweptSphereDistance(a.shape, data.X_WS[i], b.shape, data.X_WS[j]) <= margin_mm) apart[i][j] = false;
      }
    }
  }
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (apart[i][j] && !adjacent(model.body.shapes[i].link, model.body.shapes[j].link)) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

}  // namespace narrowgap::manikin_detail
