// The fcl backend's tree builder (plugins/collision_fcl/src/rss_tree.h),
// compiled into the test: the tree is laid out as FCL's traversals read it
// (2n - 1 nodes, children side by side, each triangle in one leaf, a node's
// primitives its children's), and every node holds every vertex of every
// triangle below it, on a torus (curved, big enough for sampled axes), a
// flat grid (zero radii) and a soup with degenerate triangles.
#include "rss_tree.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "narrowgap/conformance/collision_reference.h"

namespace narrowgap::collision_fcl {
namespace {

using Eigen::Vector3d;
using Model = fcl::BVHModel<fcl::RSSd>;

double pointRssDistance(const Vector3d& p, const fcl::RSSd& rss) {
  const Vector3d local = rss.axis.transpose() * (p - rss.To);
  const double dx = local.x() - std::clamp(local.x(), 0.0, rss.l[0]);
  const double dy = local.y() - std::clamp(local.y(), 0.0, rss.l[1]);
  return std::sqrt(dx * dx + dy * dy + local.z() * local.z()) - rss.r;
}

std::shared_ptr<Model> build(const TriangleMesh& mesh) {
  auto model = std::make_shared<Model>();
  buildRssTree(mesh.vertices_mm, mesh.triangles, model.get());
  EXPECT_EQ(model->build_state, fcl::BVH_BUILD_STATE_PROCESSED);
  EXPECT_EQ(model->num_vertices, static_cast<int>(mesh.vertices_mm.size()));
  EXPECT_EQ(model->num_tris, static_cast<int>(mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(model->tri_indices[i][k], static_cast<std::size_t>(mesh.triangles[i][k]));
  }
  for (std::size_t i = 0; i < mesh.vertices_mm.size(); ++i) EXPECT_EQ(model->vertices[i], mesh.vertices_mm[i]);
  return model;
}

// The triangles below node `id`, and the worst excess of their vertices
// over every node's volume on the way (<= 0 when contained).
std::vector<int> checkSubtree(const Model& model, const TriangleMesh& mesh, int id, double* worst) {
  const auto& node = model.getBV(id);
  std::vector<int> below;
  if (node.isLeaf()) {
    EXPECT_EQ(node.num_primitives, 1) << "leaf " << id;
    below.push_back(node.primitiveId());
  } else {
    const auto& left_node = model.getBV(node.leftChild());
    const auto& right_node = model.getBV(node.rightChild());
    EXPECT_GT(node.leftChild(), id) << "children come after their parent";
    EXPECT_EQ(left_node.first_primitive, node.first_primitive) << "node " << id;
    EXPECT_EQ(right_node.first_primitive, left_node.first_primitive + left_node.num_primitives) << "node " << id;
    EXPECT_EQ(left_node.num_primitives + right_node.num_primitives, node.num_primitives) << "node " << id;
    below = checkSubtree(model, mesh, node.leftChild(), worst);
    const std::vector<int> right = checkSubtree(model, mesh, node.rightChild(), worst);
    below.insert(below.end(), right.begin(), right.end());
  }
  for (int t : below) {
    for (int k = 0; k < 3; ++k)
      *worst = std::max(*worst, pointRssDistance(mesh.vertices_mm[mesh.triangles[t][k]], node.bv));
  }
  return below;
}

void expectContained(const TriangleMesh& mesh) {
  const auto model = build(mesh);
  ASSERT_EQ(model->getNumBVs(), 2 * static_cast<int>(mesh.triangles.size()) - 1);
  double worst = -std::numeric_limits<double>::infinity();
  std::vector<int> all = checkSubtree(*model, mesh, 0, &worst);
  EXPECT_EQ(all.size(), mesh.triangles.size());
  std::sort(all.begin(), all.end());
  for (std::size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], static_cast<int>(i)) << "each triangle in one leaf";
  EXPECT_LE(worst, 0.0) << "a vertex lies outside its node's volume";
  for (int i = 0; i < model->getNumBVs(); ++i) {
    const fcl::RSSd& bv = model->getBV(i).bv;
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

// The conformance library linked for its reference shapes also holds the
// backend suite, which the backends' own conformance tests instantiate;
// whether the linker brings its object in here depends on the build type.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CollisionConformance);

}  // namespace
}  // namespace narrowgap::collision_fcl
