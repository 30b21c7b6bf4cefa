#include "obstacle_tree.h"

#include <algorithm>
#include <numeric>

namespace narrowgap::collision_fcl {

ObstacleTree::ObstacleTree(const std::vector<Aabb>& boxes) {
  if (boxes.empty()) return;
  std::vector<int> ids(boxes.size());
  std::iota(ids.begin(), ids.end(), 0);
  nodes_.reserve(2 * boxes.size());
  build(boxes, ids, 0, static_cast<int>(ids.size()));
}

int ObstacleTree::build(const std::vector<Aabb>& boxes, std::vector<int>& ids, int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box = boxes[ids[first]];
  for (int i = first; i < first + count; ++i) {
    box.min_mm = box.min_mm.cwiseMin(boxes[ids[i]].min_mm);
    box.max_mm = box.max_mm.cwiseMax(boxes[ids[i]].max_mm);
  }
  nodes_[id].box = box;
  if (count == 1) {
    nodes_[id].obstacle = ids[first];
    return id;
  }
  // Median split of the box centres along the longest axis.
  int axis = 0;
  (box.max_mm - box.min_mm).maxCoeff(&axis);
  const auto centre = [&](int i) { return boxes[i].min_mm[axis] + boxes[i].max_mm[axis]; };
  const int half = count / 2;
  std::nth_element(ids.begin() + first, ids.begin() + first + half, ids.begin() + first + count,
                   [&](int a, int b) { return centre(a) < centre(b); });
  const int left = build(boxes, ids, first, half);
  const int right = build(boxes, ids, first + half, count - half);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

}  // namespace narrowgap::collision_fcl
