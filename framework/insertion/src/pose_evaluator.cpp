#include "narrowgap/insertion/pose_evaluator.h"

#include <algorithm>
#include <cmath>

namespace narrowgap {

PoseEvaluator::PoseEvaluator(std::shared_ptr<const ManikinModel> model, CollisionWorld& world)
    : model_(std::move(model)), world_(&world), data_(*model_) {
  const int right_sole = model_->frames[model_->right_foot.sole].link;
  const int left_sole = model_->frames[model_->left_foot.sole].link;
  for (const BodyShape& shape : model_->body.shapes) {
    const bool right = model_->isAncestor(shape.link, right_sole), left = model_->isAncestor(shape.link, left_sole);
    leg_shape_.push_back(right != left);
  }
}

void PoseEvaluator::place(const Eigen::VectorXd& q) {
  forwardKinematics(*model_, data_, q);
  updateFrames(*model_, data_);
  updateShapes(*model_, data_);
  world_->setBodyPoses(data_.X_WS);
}

ShapeDistance PoseEvaluator::signedDistance(const Eigen::VectorXd& q, double max_distance_mm) {
  place(q);
  ++distance_queries_;
  DistanceQuery query;
  query.max_distance_mm = max_distance_mm;
  return world_->minBodyDistance(query);
}

double PoseEvaluator::selfDistance(const Eigen::VectorXd& q, double max_distance_mm, ShapeDistance* pair) {
  place(q);
  ++distance_queries_;
  world_->selfDistances(max_distance_mm, self_scratch_);
  ShapeDistance least;
  for (const ShapeDistance& d : self_scratch_) {
    if (leg_shape_[d.shape] && leg_shape_[d.obstacle]) continue;
    if (!arm_shape_.empty() && !arm_shape_[d.shape] && !arm_shape_[d.obstacle]) continue;
    if (d.distance_mm < least.distance_mm) least = d;
  }
  if (pair) *pair = least;
  return least.distance_mm;
}

void PoseEvaluator::planArm(Side side) {
  arm_shape_.clear();
  for (const BodyShape& shape : model_->body.shapes) {
    arm_shape_.push_back(model_->isAncestor(model_->hand(side).shoulder_root, shape.link));
  }
}

ShapeDistance PoseEvaluator::shapesDistance(std::span<const Eigen::Isometry3d> X_WS, std::span<const int> shapes,
                                            double max_distance_mm) {
  world_->setBodyPoses(X_WS);
  ++distance_queries_;
  DistanceQuery query;
  query.all = false;
  query.shapes = shapes;
  query.max_distance_mm = max_distance_mm;
  return world_->minBodyDistance(query);
}

double PoseEvaluator::interpolatedDistance(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int substeps,
                                           double max_distance_mm) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 1; k < substeps; ++k) {
    const double t = static_cast<double>(k) / substeps;
    least = std::min(least, signedDistance(qa + t * (qb - qa), max_distance_mm).distance_mm);
  }
  return least;
}

int PoseEvaluator::substepsFor(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, double max_step_mm) {
  place(qa);
  const std::vector<Eigen::Isometry3d> X_WS_a = data_.X_WS;
  place(qb);
  double travel = 0.0;
  for (std::size_t s = 0; s < X_WS_a.size(); ++s) {
    travel = std::max(travel, (X_WS_a[s].translation() - data_.X_WS[s].translation()).norm());
  }
  // A shape's far end moves more than its origin when it turns: bound that by
  // the largest revolute change times a lever of 1000 mm, capped by the
  // translation so that pure translations are not over-sampled.
  double turn = 0.0;
  for (int i = 0; i < model_->dof(); ++i) {
    if (model_->links[i].type == JointType::kRevolute) turn = std::max(turn, std::abs(qb[i] - qa[i]));
  }
  travel = std::max(travel, std::min(turn * 1000.0, travel + turn * 300.0));
  return std::max(1, static_cast<int>(std::ceil(travel / max_step_mm)));
}

Eigen::Isometry3d PoseEvaluator::framePose(const Eigen::VectorXd& q, int frame) {
  forwardKinematics(*model_, data_, q);
  return data_.X_WL[model_->frames[frame].link] * model_->frames[frame].X_LF;
}

Eigen::Vector3d PoseEvaluator::framePosition(const Eigen::VectorXd& q, int frame) {
  return framePose(q, frame).translation();
}

}  // namespace narrowgap
