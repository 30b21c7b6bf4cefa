// The scene as report.html and result.glb draw it (display_scene.h): within
// the budget of triangles, the surface kept where it was, the ball around the
// gap untouched, and nothing changed when the scene fits.
#include "narrowgap/report/display_scene.h"

#include <gtest/gtest.h>

#include <memory>

namespace narrowgap {
namespace {

constexpr double kSide = 1000.0;  // mm

// A flat square of kSide x kSide in z = 0, n x n cells of two triangles,
// counter-clockwise seen from +z.
TriangleMesh grid(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices_mm.emplace_back(kSide * i / n, kSide * j / n, 0.0);
  const auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

// Signed area seen from +z: clustering moves the boundary inward by at most
// half a cell, and folds cancel out.
double signedArea(const TriangleMesh& m) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices_mm[t[0]];
    area += 0.5 * (m.vertices_mm[t[1]] - a).cross(m.vertices_mm[t[2]] - a).z();
  }
  return area;
}

void expectValidIndices(const TriangleMesh& m) {
  for (const Eigen::Vector3i& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(t[k], 0);
      ASSERT_LT(t[k], static_cast<int>(m.vertices_mm.size()));
    }
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
  }
}

SceneGeometry sceneWith(const TriangleMesh& mesh) {
  SceneGeometry scene;
  Obstacle plate;
  plate.name = "plate";
  plate.shape = Shape::triangleMesh(std::make_shared<const TriangleMesh>(mesh));
  plate.X_WO.translation() = Eigen::Vector3d(100, 200, 300);
  scene.obstacles.push_back(plate);
  Obstacle box;
  box.name = "box";
  box.shape = Shape::box({10, 20, 30});
  scene.obstacles.push_back(box);
  return scene;
}

TEST(DisplayScene, ClusteringKeepsTheSurfaceWithFarFewerTriangles) {
  const TriangleMesh fine = grid(200);  // 80,000 triangles, 5 mm apart
  const TriangleMesh coarse = clusterVertices(fine, Eigen::Isometry3d::Identity(), 50.0, Eigen::Vector3d::Zero(), 0.0);
  expectValidIndices(coarse);
  // About (1000 / 50)^2 cells of two triangles each.
  EXPECT_LE(coarse.triangles.size(), 2u * 21 * 21);
  EXPECT_GE(coarse.triangles.size(), 2u * 15 * 15);
  EXPECT_GT(signedArea(coarse), 0.85 * kSide * kSide);
  EXPECT_LE(signedArea(coarse), kSide * kSide + 1e-6);
  for (const Eigen::Vector3d& v : coarse.vertices_mm) {
    EXPECT_GE(v.minCoeff(), 0.0);
    EXPECT_LE(v.maxCoeff(), kSide);
    EXPECT_EQ(v.z(), 0.0);
  }
}

TEST(DisplayScene, VerticesAroundTheGapKeepTheirPlace) {
  const TriangleMesh fine = grid(100);  // 10 mm apart
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(-500, 0, 40);
  const Eigen::Vector3d keep_W(0, 500, 40);  // the mesh's (500, 500, 0)
  const double radius = 120.0;
  const TriangleMesh coarse = clusterVertices(fine, X_WO, 80.0, keep_W, radius);
  expectValidIndices(coarse);
  std::size_t inside_before = 0, inside_after = 0;
  const auto inside = [&](const TriangleMesh& m, const Eigen::Vector3i& t) {
    for (int k = 0; k < 3; ++k)
      if ((X_WO * m.vertices_mm[t[k]] - keep_W).norm() > radius) return false;
    return true;
  };
  for (const auto& t : fine.triangles) inside_before += inside(fine, t) ? 1 : 0;
  for (const auto& t : coarse.triangles) inside_after += inside(coarse, t) ? 1 : 0;
  EXPECT_GT(inside_before, 300u);
  EXPECT_EQ(inside_after, inside_before);
  for (const Eigen::Vector3d& v : fine.vertices_mm) {
    if ((X_WO * v - keep_W).norm() > radius) continue;
    bool found = false;
    for (const Eigen::Vector3d& w : coarse.vertices_mm) found = found || w == v;
    EXPECT_TRUE(found) << v.transpose();
  }
  EXPECT_LT(coarse.triangles.size(), fine.triangles.size() / 4);
}

TEST(DisplayScene, ASceneWithinTheBudgetIsDrawnAsItIs) {
  const SceneGeometry scene = sceneWith(grid(50));  // 5,000 triangles and a box
  for (std::size_t budget : {std::size_t{0}, std::size_t{5012}, std::size_t{1000000}}) {
    DisplayBudget b;
    b.triangles = budget;
    const DisplayScene d = displayScene(scene, b);
    EXPECT_EQ(d.scene_triangles, 5012u);
    EXPECT_EQ(d.drawn_triangles, 5012u);
    EXPECT_EQ(d.cell_mm, 0.0);
    EXPECT_EQ(d.scene.obstacles[0].shape.mesh, scene.obstacles[0].shape.mesh) << "copied or changed";
  }
}

TEST(DisplayScene, ABigSceneIsBroughtWithinTheBudget) {
  const SceneGeometry scene = sceneWith(grid(200));  // 80,000 triangles and a box
  DisplayBudget b;
  b.triangles = 5000;
  b.keep_center_W = Eigen::Vector3d(600, 700, 300);
  b.keep_radius_mm = 50.0;
  const DisplayScene d = displayScene(scene, b);
  EXPECT_EQ(d.scene_triangles, 80012u);
  EXPECT_LE(d.drawn_triangles, 5000u);
  EXPECT_GE(d.drawn_triangles, 1500u) << "simplified far more than the budget asks";
  EXPECT_GT(d.cell_mm, 5.0);
  ASSERT_EQ(d.scene.obstacles.size(), 2u);
  EXPECT_EQ(d.scene.obstacles[1].shape.type, ShapeType::kBox);
  const TriangleMesh& drawn = *d.scene.obstacles[0].shape.mesh;
  expectValidIndices(drawn);
  EXPECT_EQ(d.drawn_triangles, drawn.triangles.size() + 12);
  EXPECT_GT(signedArea(drawn), 0.8 * kSide * kSide);
  EXPECT_TRUE(d.scene.obstacles[0].X_WO.isApprox(scene.obstacles[0].X_WO));
  EXPECT_EQ(scene.obstacles[0].shape.mesh->triangles.size(), 80000u) << "the planned scene was changed";
}

TEST(DisplayScene, TheBallAroundTheGapIsKeptEvenAboveTheBudget) {
  const SceneGeometry scene = sceneWith(grid(100));  // 20,000 triangles
  DisplayBudget b;
  b.triangles = 100;
  b.keep_center_W = Eigen::Vector3d(600, 700, 300);
  b.keep_radius_mm = 5000.0;  // the whole plate
  const DisplayScene d = displayScene(scene, b);
  EXPECT_EQ(d.drawn_triangles, d.scene_triangles);
}

}  // namespace
}  // namespace narrowgap
