#include "narrowgap/scene/workspace.h"

#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {

Aabb mergeBounds(const Aabb& a, const Aabb& b) {
  return Aabb{a.min_mm.cwiseMin(b.min_mm), a.max_mm.cwiseMax(b.max_mm)};
}

Aabb workspaceBounds(const SceneGeometry& scene, const std::vector<Eigen::Vector3d>& points_W, double margin_mm) {
  bool empty = true;
  Aabb box;
  auto add = [&](const Aabb& b) {
    box = empty ? b : mergeBounds(box, b);
    empty = false;
  };
  for (const auto& obstacle : scene.obstacles) add(shapeBounds(obstacle.shape, obstacle.X_WO));
  for (const auto& p : points_W) add(Aabb{p, p});
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(margin_mm);
  return Aabb{box.min_mm - margin, box.max_mm + margin};
}

}  // namespace narrowgap
