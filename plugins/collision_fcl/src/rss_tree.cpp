#include "rss_tree.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace narrowgap::collision_fcl {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr int kAxisSample = 64;  // triangles whose vertices set a big node's axes
constexpr int kDrawInMax = 256;  // nodes of up to this many triangles get their rectangle drawn in

// A right-handed orthonormal frame whose first axis is x (unit).
Mat3 frameAlong(const Vec3& x, const Vec3& z_hint) {
  Vec3 z = z_hint - z_hint.dot(x) * x;
  if (!(z.norm() > 1e-12)) z = x.unitOrthogonal();
  z.normalize();
  Mat3 axes;
  axes.col(0) = x;
  axes.col(1) = z.cross(x);
  axes.col(2) = z;
  return axes;
}

// The principal axes of a node's corners (corner(i, k): vertex k of its
// triangle i), largest spread first, about the first corner (for rounding);
// of a big node, of an even sample of kAxisSample triangles (the axes only
// shape the volume; the extents take every vertex). A single triangle's are
// its longest edge and its normal.
template <typename Corner>
Mat3 nodeAxes(const Corner& corner, int count) {
  Mat3 axes = Mat3::Identity();
  if (count == 1) {
    const Vec3 e[3] = {corner(0, 1) - corner(0, 0), corner(0, 2) - corner(0, 1), corner(0, 0) - corner(0, 2)};
    int longest = 0;
    for (int k = 1; k < 3; ++k) {
      if (e[k].squaredNorm() > e[longest].squaredNorm()) longest = k;
    }
    const double length = e[longest].norm();
    if (length > 0.0) axes = frameAlong(e[longest] / length, e[0].cross(e[1]));
    return axes;
  }
  const Vec3& origin = corner(0, 0);
  Vec3 sum = Vec3::Zero();
  Mat3 moment = Mat3::Zero();
  const int stride = std::max(1, count / kAxisSample);
  int used = 0;
  for (int i = 0; i < count; i += stride, ++used) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 q = corner(i, k) - origin;
      sum += q;
      moment.noalias() += q * q.transpose();
    }
  }
  const double n = 3.0 * used;
  const Mat3 covariance = moment / n - (sum / n) * (sum / n).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(covariance);  // eigenvalues ascending
  const Vec3 x = solver.eigenvectors().col(2);
  if (solver.info() == Eigen::Success && x.allFinite() && x.norm() > 0.5) {
    axes = frameAlong(x.normalized(), solver.eigenvectors().col(0));
  }
  return axes;
}

// The corners' bounds in the frame `axes`, and the sum of their first coordinates.
struct Extent {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  double sum_x = 0.0;
};

// The corners' extent in the frame `axes`; key[i]: the sum of triangle i's
// three corners along the first axis (three times its centroid's).
template <typename Corner>
Extent extentIn(const Mat3& axes, const Corner& corner, int count, double* key) {
  Extent e;
  const Mat3 to_local = axes.transpose();
  for (int i = 0; i < count; ++i) {
    double x = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = to_local * corner(i, k);
      e.lo = e.lo.cwiseMin(p);
      e.hi = e.hi.cwiseMax(p);
      x += p.x();
    }
    key[i] = x;
    e.sum_x += x;
  }
  return e;
}

class TreeBuilder {
 public:
  TreeBuilder(const Vec3* vertices, const Eigen::Vector3i* triangles, int triangle_count, RssTree* tree)
      : vertices_(vertices),
        triangles_(triangles),
        count_(triangle_count),
        nodes_(tree->nodes),
        order_(tree->order.data()),
        key_(static_cast<std::size_t>(triangle_count)) {}

  // Every node, in pre-order: a node's left subtree is built right after
  // it, and its right subtree's root, numbered when it is reached, is
  // written into the node's first_child then.
  void build() {
    struct Task {
      int first, count;
      int parent;  // the node whose right child this is; -1 for a left child (the next node) and the root
    };
    // At most 2n - 1 nodes (every leaf holds a triangle); the reserve only
    // names address space, and the pages past the nodes made are never touched.
    nodes_.reserve(2 * static_cast<std::size_t>(count_) - 1);
    std::vector<Task> stack = {{0, count_, -1}};
    while (!stack.empty()) {
      const Task t = stack.back();
      stack.pop_back();
      const int id = static_cast<int>(nodes_.size());
      if (t.parent >= 0) nodes_[t.parent].first_child = id;
      RssNode& node = nodes_.emplace_back();  // no reallocation: the reserve holds every node
      double split = 0.0;
      node.bv = fit(t.first, t.count, &split);
      node.first_primitive = t.first;
      node.num_primitives = t.count;
      node.first_child = -1;
      if (t.count <= kLeafTriangles) continue;
      // In-place partition: those at or below the split move to the front.
      // A key is read once, at its own position, before anything is swapped
      // there, so the keys stay put.
      unsigned* primitives = order_ + t.first;
      const double* key = key_.data() + t.first;
      int left = 0;
      for (int i = 0; i < t.count; ++i) {
        if (key[i] > split) continue;
        std::swap(primitives[i], primitives[left]);
        ++left;
      }
      if (left == 0 || left == t.count) left = t.count / 2;
      stack.push_back({t.first + left, t.count - left, id});
      stack.push_back({t.first, left, -1});
    }
  }

 private:
  // The volume of the triangles order_[first, first + count); leaves their
  // keys in key_ and the split (the mean key) in *split.
  fcl::RSSd fit(int first, int count, double* split) {
    const unsigned* primitives = order_ + first;
    double* key = key_.data() + first;
    // A small node's corners are gathered once, so that its three passes
    // (axes, extents, draw-in) read them in order; a big node's are read in
    // place, by one full pass.
    const bool small = count <= kDrawInMax;
    Mat3 axes;
    Extent e;
    if (small) {
      corners_.resize(3 * static_cast<std::size_t>(count));
      for (int i = 0; i < count; ++i) {
        const Eigen::Vector3i& t = triangles_[primitives[i]];
        for (int k = 0; k < 3; ++k) corners_[3 * i + k] = vertices_[t[k]];
      }
      const auto corner = [this](int i, int k) -> const Vec3& { return corners_[3 * i + k]; };
      axes = nodeAxes(corner, count);
      e = extentIn(axes, corner, count, key);
    } else {
      const auto corner = [this, primitives](int i, int k) -> const Vec3& {
        return vertices_[triangles_[primitives[i]][k]];
      };
      axes = nodeAxes(corner, count);
      e = extentIn(axes, corner, count, key);
    }
    *split = e.sum_x / count;
    Vec3 lo = e.lo;
    Vec3 hi = e.hi;
    const double r = 0.5 * (hi.z() - lo.z());
    const double mid = 0.5 * (lo.z() + hi.z());
    if (count > 1 && small && r > 0.0) {
      // The rectangle drawn in: a vertex at height dz from it may lie outside
      // it by s = sqrt(r^2 - dz^2) in the plane, so s / sqrt(2) along each
      // axis. Where the bounds cross, every vertex is that near their middle.
      const Mat3 to_local = axes.transpose();
      Vec3 in_lo = Vec3::Constant(std::numeric_limits<double>::infinity());
      Vec3 in_hi = -in_lo;
      for (const Vec3& c : corners_) {
        const Vec3 p = to_local * c;
        const double dz = p.z() - mid;
        const double slack = std::sqrt(std::max(0.0, r * r - dz * dz)) * M_SQRT1_2;
        in_lo = in_lo.cwiseMin((p.array() + slack).matrix());
        in_hi = in_hi.cwiseMax((p.array() - slack).matrix());
      }
      for (int d = 0; d < 2; ++d) {
        if (in_lo[d] > in_hi[d]) in_lo[d] = in_hi[d] = 0.5 * (in_lo[d] + in_hi[d]);
        lo[d] = in_lo[d];
        hi[d] = in_hi[d];
      }
    }
    fcl::RSSd rss;
    rss.axis = axes;
    rss.l[0] = hi.x() - lo.x();
    rss.l[1] = hi.y() - lo.y();
    // The projections carry rounding of about 1e-16 of the coordinates: the
    // radius is padded by more, so that every vertex stays inside. A corner's
    // largest coordinate is at most sqrt(3) times the largest of its
    // projection (the axes are orthonormal).
    const double scale = std::max({1.0, e.lo.cwiseAbs().maxCoeff(), e.hi.cwiseAbs().maxCoeff()}) * std::sqrt(3.0);
    rss.r = r + 1e-12 * scale;
    rss.To = axes * Vec3(lo.x(), lo.y(), mid);
    return rss;
  }

  const Vec3* vertices_;
  const Eigen::Vector3i* triangles_;
  int count_;
  std::vector<RssNode>& nodes_;
  unsigned* order_;
  std::vector<double> key_;    // per position in order_: the triangle's key, left by the fit of its node
  std::vector<Vec3> corners_;  // a small node's corners, gathered once for its passes
};

}  // namespace

RssTree buildRssTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
  const int nt = static_cast<int>(triangles.size());
  if (nt < 1) throw std::invalid_argument("RSS tree: a mesh without triangles");
  RssTree tree;
  tree.order.resize(static_cast<std::size_t>(nt));
  std::iota(tree.order.begin(), tree.order.end(), 0U);
  TreeBuilder(vertices.data(), triangles.data(), nt, &tree).build();
  return tree;
}

}  // namespace narrowgap::collision_fcl
