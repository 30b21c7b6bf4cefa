// Placing the manikin at a configuration and asking the collision backend
// about it: one per thread, owning that thread's kinematics workspace.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include "narrowgap/collision_world.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap {

class PoseEvaluator {
 public:
  PoseEvaluator(std::shared_ptr<const ManikinModel> model, CollisionWorld& world);

  const ManikinModel& model() const { return *model_; }
  CollisionWorld& world() { return *world_; }
  const KinematicsData& data() const { return data_; }

  // Forward kinematics, frames and shape poses at q; the collision world's
  // body is moved there.
  void place(const Eigen::VectorXd& q);

  // Least signed distance between the manikin at q and the obstacles, mm
  // (infinity when nothing is within max_distance_mm).
  ShapeDistance signedDistance(const Eigen::VectorXd& q,
                               double max_distance_mm = std::numeric_limits<double>::infinity());

  // Least signed distance between two body shapes of a self-collision pair
  // (BodyGeometry::self_pairs) at q, mm; `pair` receives the two shapes'
  // indices (shape, obstacle of the ShapeDistance) when given. Pairs of two
  // leg shapes are left out, and after planArm(side) every pair without a
  // shape of that arm: the insertion plans the arm that reaches, and the
  // other limbs only follow the trunk (the free leg hangs from the pelvis as
  // it turns over the locked foot, the other arm from the thorax), so their
  // contacts say nothing about the hand's access.
  double selfDistance(const Eigen::VectorXd& q, double max_distance_mm = std::numeric_limits<double>::infinity(),
                      ShapeDistance* pair = nullptr);

  // Least signed distance of the listed body shapes placed at the poses X_WS
  // (one per body shape; the others are ignored), mm: a rigid hand, say, away
  // from any configuration.
  ShapeDistance shapesDistance(std::span<const Eigen::Isometry3d> X_WS, std::span<const int> shapes,
                               double max_distance_mm = std::numeric_limits<double>::infinity());

  // Self-contact counts only for pairs with a shape of `side`'s arm (from
  // its first arm joint to the fingertips).
  void planArm(Side side);

  // The least signed distance over the states strictly between qa and qb,
  // interpolated linearly in joint space in `substeps` equal steps (substeps
  // - 1 interior states; none when substeps < 2).
  double interpolatedDistance(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int substeps,
                              double max_distance_mm = std::numeric_limits<double>::infinity());

  // How many steps keep every body shape's motion between qa and qb under
  // `max_step_mm` (from the displacement of the shapes' origins and the joint
  // change times a 1 m lever): the resolution of a dense motion check.
  int substepsFor(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, double max_step_mm);

  // Position of frame `frame` at q, mm.
  Eigen::Vector3d framePosition(const Eigen::VectorXd& q, int frame);
  Eigen::Isometry3d framePose(const Eigen::VectorXd& q, int frame);

  long distanceQueries() const { return distance_queries_; }

 private:
  std::shared_ptr<const ManikinModel> model_;
  CollisionWorld* world_;
  KinematicsData data_;
  long distance_queries_ = 0;
  std::vector<ShapeDistance> self_scratch_;
  std::vector<char> leg_shape_;  // per body shape: on a leg (below the links both legs hang from)
  std::vector<char> arm_shape_;  // per body shape: on the planned arm; empty before planArm()
};

}  // namespace narrowgap
