#include "mesh_tree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "narrowgap/closest_points.h"

namespace narrowgap::collision_ode {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr int kLeafTriangles = 4;
constexpr std::size_t kMaxDepth = 128;  // a median split halves every node: about log2(n) levels

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision
// Detection, 5.1.5: the Voronoi regions of the vertices, edges and face).
// The triangle must not be degenerate.
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

}  // namespace

SegmentNearest segmentTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Disjoint, a segment and a triangle are nearest at an end of the segment
  // against the triangle, or at the segment against an edge (a nearest pair
  // interior to both means the segment is parallel to the face, and then an
  // end or an edge is as near). Crossing, the distance is 0.
  double best_sq = std::numeric_limits<double>::infinity();
  double best_t = 0.0;
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0) {
    const double dp = n.dot(p - a);
    const double dq = n.dot(q - a);
    if (((dp <= 0.0 && dq >= 0.0) || (dp >= 0.0 && dq <= 0.0)) && dp != dq) {
      const double t = dp / (dp - dq);
      const Vec3 x = p + t * (q - p);
      if (n.dot((b - a).cross(x - a)) >= 0.0 && n.dot((c - b).cross(x - b)) >= 0.0 &&
          n.dot((a - c).cross(x - c)) >= 0.0) {
        return {0.0, t, -1};
      }
    }
    best_sq = (p - closestOnTriangle(p, a, b, c)).squaredNorm();
    const double at_q = (q - closestOnTriangle(q, a, b, c)).squaredNorm();
    if (at_q < best_sq) {
      best_sq = at_q;
      best_t = 1.0;
    }
  }
  const std::array<std::pair<const Vec3*, const Vec3*>, 3> edges{{{&a, &b}, {&b, &c}, {&c, &a}}};
  for (const auto& [e0, e1] : edges) {
    const SegmentClosestPoints c = closestPointsOfSegments(p, q, *e0, *e1);
    if (c.distance_sq < best_sq) {
      best_sq = c.distance_sq;
      best_t = c.s;
    }
  }
  return {std::sqrt(best_sq), best_t, -1};
}

double segmentBoxLowerBound(const Vec3& p, const Vec3& q, const Vec3& center, const Vec3& half) {
  const Vec3 m = 0.5 * (p + q) - center;
  const Vec3 h = 0.5 * (q - p);
  // Along each box axis the segment's projection and the box's are apart by
  // at least gap_k for every point of the segment, so |gap| bounds the distance.
  const Vec3 gap = (m.cwiseAbs() - half - h.cwiseAbs()).cwiseMax(0.0);
  double bound_sq = gap.squaredNorm();
  // Across the segment, h x e_k: the segment projects to one point.
  auto across = [&bound_sq](double projection, double radius, double norm_sq) {
    const double g = std::abs(projection) - radius;
    if (g > 0.0 && norm_sq > 0.0) bound_sq = std::max(bound_sq, g * g / norm_sq);
  };
  across(m.y() * h.z() - m.z() * h.y(), half.y() * std::abs(h.z()) + half.z() * std::abs(h.y()),
         h.y() * h.y() + h.z() * h.z());
  across(m.z() * h.x() - m.x() * h.z(), half.x() * std::abs(h.z()) + half.z() * std::abs(h.x()),
         h.x() * h.x() + h.z() * h.z());
  across(m.x() * h.y() - m.y() * h.x(), half.x() * std::abs(h.y()) + half.y() * std::abs(h.x()),
         h.x() * h.x() + h.y() * h.y());
  return std::sqrt(bound_sq);
}

MeshTree::MeshTree(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  if (n == 0) return;
  std::vector<Vec3> centroids(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    centroids[i] = (mesh.vertices_mm[t[0]] + mesh.vertices_mm[t[1]] + mesh.vertices_mm[t[2]]) / 3.0;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * (static_cast<std::size_t>(n) / static_cast<std::size_t>(kLeafTriangles) + 1));
  build(mesh, centroids, order, 0, n);
  corners_.reserve(3 * order.size());
  for (int i : order) {
    for (int k = 0; k < 3; ++k) corners_.push_back(mesh.vertices_mm[mesh.triangles[i][k]]);
  }
  triangle_ids_ = std::move(order);
}

int MeshTree::build(const TriangleMesh& mesh, const std::vector<Vec3>& centroids, std::vector<int>& order, int begin,
                    int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  Vec3 c_lo = lo;
  Vec3 c_hi = hi;
  for (int i = begin; i < end; ++i) {
    const Eigen::Vector3i& t = mesh.triangles[order[i]];
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices_mm[t[k]]);
      hi = hi.cwiseMax(mesh.vertices_mm[t[k]]);
    }
    c_lo = c_lo.cwiseMin(centroids[order[i]]);
    c_hi = c_hi.cwiseMax(centroids[order[i]]);
  }
  nodes_[index].center = 0.5 * (lo + hi);
  nodes_[index].half = 0.5 * (hi - lo);
  nodes_[index].begin = begin;
  nodes_[index].end = end;
  if (end - begin <= kLeafTriangles) return index;
  int axis = 0;
  (c_hi - c_lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&centroids, axis](int u, int v) { return centroids[u][axis] < centroids[v][axis]; });
  build(mesh, centroids, order, begin, mid);
  const int right = build(mesh, centroids, order, mid, end);
  nodes_[index].right = right;
  return index;
}

bool MeshTree::nearest(const Vec3& a, const Vec3& b, double bound, SegmentNearest* out) const {
  if (nodes_.empty()) return false;
  double best = bound;
  bool found = false;
  std::array<std::pair<int, double>, kMaxDepth> stack;
  std::size_t top = 0;
  auto lower = [&](int i) { return segmentBoxLowerBound(a, b, nodes_[i].center, nodes_[i].half); };
  stack[top++] = {0, lower(0)};
  while (top > 0) {
    const auto [i, node_bound] = stack[--top];
    if (node_bound >= best) continue;
    const Node& node = nodes_[i];
    if (node.right < 0) {
      for (int k = node.begin; k < node.end; ++k) {
        const Vec3* corner = &corners_[3 * static_cast<std::size_t>(k)];
        const SegmentNearest s = segmentTriangle(a, b, corner[0], corner[1], corner[2]);
        if (s.distance_mm < best) {
          best = s.distance_mm;
          *out = s;
          out->triangle = triangle_ids_[k];
          found = true;
        }
      }
      continue;
    }
    const int left = i + 1;
    const int right = node.right;
    const double bound_left = lower(left);
    const double bound_right = lower(right);
    if (top + 2 > stack.size()) throw std::logic_error("ode: mesh tree deeper than its traversal stack");
    // The nearer child is popped first.
    const bool left_first = bound_left <= bound_right;
    const std::pair<int, double> first{left_first ? left : right, left_first ? bound_left : bound_right};
    const std::pair<int, double> second{left_first ? right : left, left_first ? bound_right : bound_left};
    if (second.second < best) stack[top++] = second;
    if (first.second < best) stack[top++] = first;
  }
  return found;
}

}  // namespace narrowgap::collision_ode
