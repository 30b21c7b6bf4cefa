// The broad phase: a static bounding-box tree over the obstacles' world
// boxes, searched nearest first with box-to-box distance as the lower bound.
// Obstacles never move, so the tree is built once and shared by clones.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap::collision_fcl {

// Distance between two boxes (0 when they overlap), mm.
inline double aabbDistanceSq(const Aabb& a, const Aabb& b) {
  return (a.min_mm - b.max_mm).cwiseMax(b.min_mm - a.max_mm).cwiseMax(0.0).squaredNorm();
}
inline double aabbDistance(const Aabb& a, const Aabb& b) { return std::sqrt(aabbDistanceSq(a, b)); }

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
    // The tree is balanced (median splits), so a depth-first stack holds at
    // most depth + 1 <= 33 nodes for any count that fits an int: a fixed
    // array on the stack, with no allocation and no thread_local (which costs
    // a __tls_get_addr call per query in a plugin).
    std::array<std::pair<int, double>, 64> stack;
    int top = 0;
    stack[top++] = {0, aabbDistance(query, nodes_[0].box)};
    while (top > 0) {
      const auto [id, bound] = stack[--top];
      if (bound > limit) continue;
      const Node& node = nodes_[id];
      if (node.obstacle >= 0) {
        if (visit(node.obstacle, limit)) return;
        continue;
      }
      const double dl = aabbDistance(query, nodes_[node.left].box);
      const double dr = aabbDistance(query, nodes_[node.right].box);
      if (dl <= dr) {
        if (dr <= limit) stack[top++] = {node.right, dr};
        if (dl <= limit) stack[top++] = {node.left, dl};
      } else {
        if (dl <= limit) stack[top++] = {node.left, dl};
        if (dr <= limit) stack[top++] = {node.right, dr};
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

}  // namespace narrowgap::collision_fcl
