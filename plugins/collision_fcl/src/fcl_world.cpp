#include "fcl_world.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "axis_distances.h"

namespace narrowgap::collision_fcl {
namespace {

// Measured by the conformance suite: closed forms agree to rounding, GJK
// (box against box, cylinder or mesh) to 1e-6 mm and below.
constexpr double kDistanceTolerance_mm = 1e-6;
// On the conformance poses (an axis end or a box corner poking in); see the
// header comment for the cases where the depth is only a lower bound.
constexpr double kPenetrationTolerance_mm = 1e-6;

}  // namespace

FclWorld::FclWorld(const CollisionSetup& setup, const PluginOptions& options)
    : FclWorld(setup, parseOptions(options)) {}

// FCL copes with non-finite poses (their distances are not finite), so they
// are not refused.
FclWorld::FclWorld(const CollisionSetup& setup, const Options& options)
    : CollisionBackend({"fcl", options.capabilities(kDistanceTolerance_mm, kPenetrationTolerance_mm),
                        /*finite_inputs=*/false},
                       setup),
      model_(buildModel(setup, options)) {
  makeObjects();
}

FclWorld::FclWorld(const FclWorld& other) : CollisionBackend(other), model_(other.model_) {
  makeObjects();
  body_ = other.body_;  // its FCL objects are stale and take these poses on first use
  body_boxes_finite_ = other.body_boxes_finite_;
}

void FclWorld::makeObjects() {
  body_.assign(model_->shapes.size(), BodyState{});
  body_objects_.clear();
  for (const auto& s : model_->shapes) body_objects_.push_back(std::make_unique<fcl::CollisionObjectd>(s.geometry));
  body_object_stale_.assign(model_->shapes.size(), 1);
  sweep_order_.resize(model_->shapes.size());
  std::iota(sweep_order_.begin(), sweep_order_.end(), 0);
  obstacle_objects_.clear();
  for (const auto& o : model_->obstacles) {  // meshes have no FCL geometry: our own queries read their trees
    obstacle_objects_.push_back(o.geometry ? std::make_unique<fcl::CollisionObjectd>(o.geometry, toFcl(o.X_WO))
                                           : nullptr);
  }
  std::vector<Eigen::Isometry3d> identity(model_->shapes.size(), Eigen::Isometry3d::Identity());
  moveBodyShapes(identity);
}

std::unique_ptr<CollisionBackend> FclWorld::cloneBackend() const {
  return std::unique_ptr<CollisionBackend>(new FclWorld(*this));
}

fcl::CollisionObjectd& FclWorld::bodyObject(int shape) {
  fcl::CollisionObjectd& object = *body_objects_[shape];
  if (body_object_stale_[shape]) {
    object.setTransform(toFcl(body_[shape].X_WS));
    body_object_stale_[shape] = 0;
  }
  return object;
}

void FclWorld::moveBodyShapes(std::span<const Eigen::Isometry3d> X_WS) {
  for (std::size_t i = 0; i < X_WS.size(); ++i) {
    const BodyShapeModel& m = model_->shapes[i];
    BodyState& s = body_[i];
    s.X_WS = X_WS[i];
    if (m.type == ShapeType::kBox) {
      s.p_W_a = s.p_W_b = s.X_WS.translation();
      s.box_W = orientedBoxAabb(s.X_WS, m.half_mm);
    } else {
      s.p_W_a = s.X_WS * Vec3(0.0, 0.0, -m.half_length_mm);
      s.p_W_b = s.X_WS * Vec3(0.0, 0.0, m.half_length_mm);
      s.box_W = boxAround(s.p_W_a, s.p_W_b, m.radius_mm);
    }
    body_object_stale_[i] = 1;
  }
  body_boxes_finite_ = std::all_of(body_.begin(), body_.end(), [](const BodyState& s) {
    return s.box_W.min_mm.allFinite() && s.box_W.max_mm.allFinite();
  });
}

template <typename Visit>
void FclWorld::forObstacles(const Aabb& box, double& limit, const Visit& visit) const {
  if (model_->broadphase) {
    model_->tree.visit(box, limit, visit);
    return;
  }
  for (int o = 0; o < static_cast<int>(model_->obstacles.size()); ++o) {
    if (visit(o, limit)) return;
  }
}

bool FclWorld::axisObstacle(const Vec3& a, const Vec3& b, double r, int obstacle, double limit,
                            ShapeDistance* out) const {
  const ObstacleModel& ob = model_->obstacles[obstacle];
  ShapeDistance d;
  switch (ob.type) {
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      d = axisVsAxis(a, b, r, ob.p_W_a, ob.p_W_b, ob.radius_mm);
      break;
    case ShapeType::kBox:
      if (convexLowerBound(a, b, r, ob) > limit + kBoundSlack_mm) return false;
      d = axisVsBox(a, b, r, ob.X_WO, ob.half_mm);
      break;
    case ShapeType::kCylinder:
      if (convexLowerBound(a, b, r, ob) > limit + kBoundSlack_mm) return false;
      d = axisVsCylinder(a, b, r, ob);
      break;
    case ShapeType::kMesh: {
      AxisDistance ad;
      if (!ob.mesh->axisDistance(ob.X_OW * a, ob.X_OW * b, limit + r, model_->solid_meshes, &ad)) return false;
      d = fromAxis(ad.phi, ob.X_WO * ad.p_axis, ob.X_WO * ad.q, ob.X_WO.linear() * ad.n, r);
      break;
    }
  }
  if (d.distance_mm > limit) return false;
  d.obstacle = obstacle;
  *out = d;
  return true;
}

bool FclWorld::boxObstacle(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  const BodyState& s = body_[shape];
  const ObstacleModel& ob = model_->obstacles[obstacle];
  ShapeDistance d;
  switch (ob.type) {
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      d = flipped(axisVsBox(ob.p_W_a, ob.p_W_b, ob.radius_mm, s.X_WS, m.half_mm));
      break;
    case ShapeType::kBox:
    case ShapeType::kCylinder:
      fclConvexPair(bodyObject(shape), *obstacle_objects_[obstacle], &d);
      break;
    case ShapeType::kMesh:
      return boxMesh(shape, obstacle, limit, out);
  }
  if (d.distance_mm > limit) return false;
  d.obstacle = obstacle;
  *out = d;
  return true;
}

bool FclWorld::shapeObstacle(int shape, int obstacle, double limit, ShapeDistance* out) {
  const BodyShapeModel& m = model_->shapes[shape];
  if (m.type == ShapeType::kBox) return boxObstacle(shape, obstacle, limit, out);
  const BodyState& s = body_[shape];
  return axisObstacle(s.p_W_a, s.p_W_b, m.radius_mm, obstacle, limit, out);
}

bool FclWorld::nearestObstacle(int shape, double limit, ShapeDistance* out) {
  bool found = false;
  // Box distances bound only separations from below, so the search limit stays
  // at 0 or above: a deeper overlap elsewhere must still be found.
  forObstacles(body_[shape].box_W, limit, [&](int obstacle, double& lim) {
    ShapeDistance d;
    if (shapeObstacle(shape, obstacle, lim, &d) && (!found || d.distance_mm < out->distance_mm)) {
      *out = d;
      found = true;
      lim = std::max(d.distance_mm, 0.0);
    }
    return false;
  });
  return found;
}

bool FclWorld::segmentTouches(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  bool hit = false;
  double limit = kTouch_mm;
  forObstacles(boxAround(a_W, b_W, 0.0), limit, [&](int obstacle, double&) {
    const ObstacleModel& ob = model_->obstacles[obstacle];
    switch (ob.type) {
      case ShapeType::kSphere:
      case ShapeType::kCapsule:
        hit = closestPointsOfSegments(a_W, b_W, ob.p_W_a, ob.p_W_b).distance_sq <=
              (ob.radius_mm + kTouch_mm) * (ob.radius_mm + kTouch_mm);
        break;
      case ShapeType::kBox:
        hit = segmentHitsBox(ob.X_OW * a_W, ob.X_OW * b_W, ob.half_mm);
        break;
      case ShapeType::kCylinder:
        hit = convexLowerBound(a_W, b_W, 0.0, ob) <= kTouch_mm + kBoundSlack_mm &&
              axisVsCylinder(a_W, b_W, 0.0, ob).distance_mm <= kTouch_mm;
        break;
      case ShapeType::kMesh: {
        const Vec3 a_M = ob.X_OW * a_W;
        hit = ob.mesh->touches(a_M, ob.X_OW * b_W) || (model_->solid_meshes && ob.mesh->contains(a_M));
        break;
      }
    }
    return hit;
  });
  return hit;
}

ShapeDistance FclWorld::sphereNearest(const Eigen::Vector3d& center_W, double radius_mm) {
  double limit = std::numeric_limits<double>::infinity();
  ShapeDistance best;
  forObstacles(boxAround(center_W, center_W, radius_mm), limit, [&](int o, double& lim) {
    ShapeDistance d;
    if (axisObstacle(center_W, center_W, radius_mm, o, lim, &d) && d.distance_mm < best.distance_mm) {
      best = d;
      lim = std::max(d.distance_mm, 0.0);
    }
    return false;
  });
  return best;
}

bool FclWorld::sphereTouchesNothing(const Eigen::Vector3d& center_W, double radius_mm) {
  bool touching = false;
  double limit = 0.0;
  forObstacles(boxAround(center_W, center_W, radius_mm), limit, [&](int o, double&) {
    ShapeDistance d;
    touching = axisObstacle(center_W, center_W, radius_mm, o, 0.0, &d);
    return touching;
  });
  return !touching;
}

}  // namespace narrowgap::collision_fcl
