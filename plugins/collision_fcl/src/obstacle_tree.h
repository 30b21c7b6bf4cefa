// The broad phase: a static bounding-box tree over the obstacles' world
// boxes, searched nearest first with box-to-box distance as the lower bound.
// Obstacles never move, so the tree is built once and shared by clones.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap::fcl_backend {

// Distance between two boxes (0 when they overlap), mm.
inline double aabbDistance(const Aabb& a, const Aabb& b) {
  const Eigen::Vector3d gap = (a.min_mm - b.max_mm).cwiseMax(b.min_mm - a.max_mm).cwiseMax(0.0);
  return gap.norm();
}

class ObstacleTree {
 public:
  ObstacleTree() = default;
  explicit ObstacleTree(const std::vector<Aabb>& boxes);

  // Calls visit(obstacle, limit) for every obstacle whose box lies within
  // `limit` of `query`, nearer boxes first; visit may lower limit and returns
  // true to stop the search.
  template <typename Visit>
  void visit(const Aabb& query, double& limit, const Visit& visit) const {
    if (nodes_.empty()) return;
    thread_local std::vector<std::pair<int, double>> stack;
    stack.clear();
    stack.emplace_back(0, aabbDistance(query, nodes_[0].box));
    while (!stack.empty()) {
      const auto [id, bound] = stack.back();
      stack.pop_back();
      if (bound > limit) continue;
      const Node& node = nodes_[id];
      if (node.obstacle >= 0) {
        if (visit(node.obstacle, limit)) return;
        continue;
      }
      const double dl = aabbDistance(query, nodes_[node.left].box);
      const double dr = aabbDistance(query, nodes_[node.right].box);
      if (dl <= dr) {
        if (dr <= limit) stack.emplace_back(node.right, dr);
        if (dl <= limit) stack.emplace_back(node.left, dl);
      } else {
        if (dl <= limit) stack.emplace_back(node.left, dl);
        if (dr <= limit) stack.emplace_back(node.right, dr);
      }
    }
  }

 private:
  struct Node {
    Aabb box;
    int left = -1;
    int right = -1;
    int obstacle = -1;  // leaf when >= 0
  };
  int build(const std::vector<Aabb>& boxes, std::vector<int>& ids, int first, int count);

  std::vector<Node> nodes_;
};

}  // namespace narrowgap::fcl_backend
