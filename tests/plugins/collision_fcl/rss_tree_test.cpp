// The fcl backend's tree builder (plugins/collision_fcl/src/rss_tree.h),
// compiled into the test: the tree is laid out as the traversals read it
// (pre-order: a node's left child next, its right child after the left
// subtree; leaves of 1 to kLeafTriangles triangles, each triangle in one
// leaf, a node's primitives its children's; fewer than one node a
// triangle), and every node holds every vertex of every triangle below it,
// on a torus (curved, big enough for sampled axes), a flat grid (zero radii),
// a soup with degenerate triangles, and meshes of one to a few triangles.
#include "rss_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "narrowgap/conformance/collision_reference.h"

namespace narrowgap::collision_fcl {
namespace {

using Eigen::Vector3d;

double pointRssDistance(const Vector3d& p, const fcl::RSSd& rss) {
  const Vector3d local = rss.axis.transpose() * (p - rss.To);
  const double dx = local.x() - std::clamp(local.x(), 0.0, rss.l[0]);
  const double dy = local.y() - std::clamp(local.y(), 0.0, rss.l[1]);
  return std::sqrt(dx * dx + dy * dy + local.z() * local.z()) - rss.r;
}

// The triangles below node `id`, in the primitive order, and the worst
// excess of their vertices over every node's volume on the way (<= 0 when
// contained); *end: the node after the subtree.
std::vector<int> checkSubtree(const RssTree& tree, const TriangleMesh& mesh, int id, double* worst, int* end) {
  const RssNode& node = tree.nodes.at(id);
  std::vector<int> below;
  if (node.first_child < 0) {
    EXPECT_EQ(node.first_child, -1) << "leaf " << id;
    EXPECT_GE(node.num_primitives, 1) << "leaf " << id;
    EXPECT_LE(node.num_primitives, kLeafTriangles) << "leaf " << id;
    for (int i = 0; i < node.num_primitives; ++i)
      below.push_back(static_cast<int>(tree.order.at(node.first_primitive + i)));
    *end = id + 1;
  } else {
    EXPECT_GT(node.num_primitives, kLeafTriangles) << "node " << id << " could have been a leaf";
    const int left = id + 1;
    int left_end = 0;
    below = checkSubtree(tree, mesh, left, worst, &left_end);
    EXPECT_EQ(node.first_child, left_end) << "node " << id << ": the right child follows the left subtree";
    const RssNode& left_node = tree.nodes.at(left);
    const RssNode& right_node = tree.nodes.at(node.first_child);
    EXPECT_EQ(left_node.first_primitive, node.first_primitive) << "node " << id;
    EXPECT_EQ(right_node.first_primitive, left_node.first_primitive + left_node.num_primitives) << "node " << id;
    EXPECT_EQ(left_node.num_primitives + right_node.num_primitives, node.num_primitives) << "node " << id;
    const std::vector<int> right = checkSubtree(tree, mesh, node.first_child, worst, end);
    below.insert(below.end(), right.begin(), right.end());
  }
  for (int t : below) {
    for (int k = 0; k < 3; ++k)
      *worst = std::max(*worst, pointRssDistance(mesh.vertices_mm[mesh.triangles[t][k]], node.bv));
  }
  return below;
}

void expectContained(const TriangleMesh& mesh) {
  const RssTree tree = buildRssTree(mesh.vertices_mm, mesh.triangles);
  const int nt = static_cast<int>(mesh.triangles.size());
  ASSERT_EQ(tree.order.size(), mesh.triangles.size());
  double worst = -std::numeric_limits<double>::infinity();
  int end = 0;
  std::vector<int> all = checkSubtree(tree, mesh, 0, &worst, &end);
  EXPECT_EQ(end, static_cast<int>(tree.nodes.size())) << "every node is in the root's tree";
  EXPECT_EQ(tree.nodes[0].first_primitive, 0);
  EXPECT_EQ(tree.nodes[0].num_primitives, nt);
  if (nt >= 100) {
    EXPECT_LT(tree.nodes.size(), mesh.triangles.size()) << "leaves of several triangles";
  }
  for (int i = 0; i < nt; ++i) EXPECT_EQ(static_cast<int>(tree.order[i]), all[i]) << "leaves in the primitive order";
  std::sort(all.begin(), all.end());
  for (std::size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], static_cast<int>(i)) << "each triangle in one leaf";
  EXPECT_LE(worst, 0.0) << "a vertex lies outside its node's volume";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const fcl::RSSd& bv = tree.nodes[i].bv;
    EXPECT_TRUE((bv.axis.transpose() * bv.axis).isIdentity(1e-9)) << "node " << i;
    EXPECT_NEAR(bv.axis.determinant(), 1.0, 1e-9) << "node " << i;
    EXPECT_GE(bv.r, 0.0);
    EXPECT_GE(bv.l[0], 0.0);
    EXPECT_GE(bv.l[1], 0.0);
  }
}

TEST(RssTree, EveryNodeHoldsItsTrianglesOnATorus) {
  expectContained(*conformance::makeTorusMesh(400.0, 90.0, 160, 64));  // 20,480 triangles, far from the origin
}

TEST(RssTree, EveryNodeHoldsItsTrianglesOnAFlatGrid) {
  TriangleMesh grid;
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) grid.vertices_mm.emplace_back(1000.0 + 2.5 * i, -300.0 + 2.5 * j, 42.0);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j;
      grid.triangles.emplace_back(a, a + n + 1, a + 1);
      grid.triangles.emplace_back(a + 1, a + n + 1, a + n + 2);
    }
  }
  expectContained(grid);
}

TEST(RssTree, EveryNodeHoldsItsTrianglesInASoupWithDegenerateOnes) {
  TriangleMesh soup;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-500.0, 500.0);
  for (int k = 0; k < 3000; ++k) {
    const int base = static_cast<int>(soup.vertices_mm.size());
    const Vector3d a(u(rng), u(rng), u(rng));
    const Vector3d b = k % 7 == 0 ? a : Vector3d(a + 0.02 * Vector3d(u(rng), u(rng), u(rng)));
    const Vector3d c =
        k % 11 == 0 ? Vector3d(a + 2.0 * (b - a)) : Vector3d(a + 0.02 * Vector3d(u(rng), u(rng), u(rng)));
    soup.vertices_mm.insert(soup.vertices_mm.end(), {a, b, c});
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  expectContained(soup);
}

TEST(RssTree, MeshesOfUpToALeafsTrianglesAreOneLeaf) {
  for (int n = 1; n <= 2 * kLeafTriangles + 1; ++n) {
    TriangleMesh strip;
    for (int i = 0; i <= n; ++i) {
      strip.vertices_mm.emplace_back(10.0 * i, 0.0, 0.0);
      strip.vertices_mm.emplace_back(10.0 * i, 10.0, 1.0 * i);
    }
    for (int i = 0; i < n; ++i) strip.triangles.emplace_back(2 * i, 2 * i + 2, 2 * i + 1);
    SCOPED_TRACE(n);
    expectContained(strip);
    const std::size_t nodes = buildRssTree(strip.vertices_mm, strip.triangles).nodes.size();
    if (n <= kLeafTriangles) {
      EXPECT_EQ(nodes, 1u);
    } else {
      EXPECT_GE(nodes, 3u);
    }
  }
}

// The conformance library linked for its reference shapes also holds the
// backend suite, which the backends' own conformance tests instantiate;
// whether the linker brings its object in here depends on the build type.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CollisionConformance);

}  // namespace
}  // namespace narrowgap::collision_fcl
