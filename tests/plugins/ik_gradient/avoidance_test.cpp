// The secondary objectives that need more than the joints: the obstacle
// potential of Eq. 3 (through the conformance suite's closed-form world), self-collision
// avoidance and balance, each solved in the null space of the hard targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gradient_ik.h"
#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/manikin/kinematics.h"
#include "test_manikin.h"

namespace narrowgap::ik_gradient {
namespace {

using conformance::AnalyticWorld;
using conformance::kinematicsAt;

class GradientIkAvoidance : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::buildTestManikin();
    body_ = std::shared_ptr<const BodyGeometry>(model_, &model_->body);
    home_ = testing::testStandingConfiguration(*model_);
    free_ = testing::rightArmFreeJoints(*model_);
    solver_ = std::make_unique<GradientIk>(model_, Options{});
  }

  IkProblem reachFromHome(const Eigen::Vector3d& offset_W) const {
    IkProblem p = conformance::reachProblem(*model_, kinematicsAt(*model_, home_), Side::kRight,
                                            FrameTarget::Orientation::kNone, free_);
    p.targets[0].p_W += offset_W;
    return p;
  }

  // Least distance from the listed shapes to the world's obstacles at q.
  static double nearest(const ManikinModel& model, CollisionWorld& world, const Eigen::VectorXd& q,
                        const std::vector<int>& shapes) {
    world.setBodyPoses(kinematicsAt(model, q).X_WS);
    DistanceQuery query;
    query.shapes = shapes;
    query.all = false;
    std::vector<ShapeDistance> out;
    world.bodyDistances(query, out);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& d : out) best = std::min(best, d.distance_mm);
    return best;
  }

  std::shared_ptr<const ManikinModel> model_;
  std::shared_ptr<const BodyGeometry> body_;
  Eigen::VectorXd home_;
  std::vector<int> free_;
  std::unique_ptr<GradientIk> solver_;
};

TEST_F(GradientIkAvoidance, ObstaclePotentialPushesTheArmAway) {
  IkProblem p = reachFromHome({250.0, 0.0, 250.0});
  Eigen::VectorXd q_off = home_;
  ASSERT_TRUE(solver_->solve(p, q_off).converged());
  // A ball beside the forearm, 5 mm off it along the normal of the arm's
  // plane (the way the elbow can swing while the hand is held).
  const KinematicsData d = kinematicsAt(*model_, q_off);
  const int forearm = model_->right_hand.arm_shapes[1];
  const Eigen::Vector3d p_ee = d.X_WF[model_->right_hand.end_effector].translation();
  const Eigen::Vector3d p_elbow = d.X_WL[model_->linkIndex("RightForearm")].translation();
  const Eigen::Vector3d p_shoulder = d.X_WL[model_->linkIndex("RightShoulderFlexion")].translation();
  const Eigen::Vector3d n = (p_shoulder - p_elbow).cross(p_ee - p_elbow).normalized();
  const double ball = 30.0, gap = 5.0;
  const Eigen::Vector3d mid = d.X_WS[forearm].translation();
  AnalyticWorld world(body_, {{mid + (model_->body.shapes[forearm].shape.radius_mm + ball + gap) * n, ball}});
  const std::vector<int>& arm = model_->right_hand.arm_shapes;
  const double d_off = nearest(*model_, world, q_off, arm);
  ASSERT_NEAR(d_off, gap, 0.5);

  for (const double sign : {1.0, -1.0}) {  // the ball on either side: the push follows it
    AnalyticWorld side(body_, {{mid + sign * (model_->body.shapes[forearm].shape.radius_mm + ball + gap) * n, ball}});
    p.world = &side;
    p.avoid_shapes = arm;
    Eigen::VectorXd q_on = q_off;
    const IkResult r = solver_->solve(p, q_on);
    EXPECT_TRUE(r.converged()) << r.message;
    EXPECT_TRUE(conformance::allTargetsMet(*model_, q_on, p));
    EXPECT_GT(side.queries(), 0);
    const double d_on = nearest(*model_, side, q_on, arm);
    EXPECT_GT(d_on, gap + 2.0) << "sign " << sign;
    EXPECT_TRUE(conformance::withinLimits(*model_, q_on));
  }
}

TEST_F(GradientIkAvoidance, ThePotentialActsOnlyWithinDStar) {
  IkProblem p = reachFromHome({250.0, 0.0, 250.0});
  Eigen::VectorXd q_off = home_;
  ASSERT_TRUE(solver_->solve(p, q_off).converged());
  // A ball 40 mm off the hand: beyond d* = 20 mm, so the solution is the same.
  const KinematicsData d = kinematicsAt(*model_, q_off);
  const int hand = model_->right_hand.hand_shapes[0];
  AnalyticWorld world(body_, {{d.X_WS[hand].translation() + Eigen::Vector3d(0, 0, 20.0 + 40.0 + 30.0), 30.0}});
  p.world = &world;
  p.avoid_shapes = model_->right_hand.hand_shapes;
  Eigen::VectorXd q_on = q_off;
  const IkResult r = solver_->solve(p, q_on);
  EXPECT_TRUE(r.converged());
  EXPECT_LE((q_on - q_off).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(GradientIkAvoidance, PenetratingArmIsPushedOutWithoutBlowingUp) {
  IkProblem p = reachFromHome({250.0, 0.0, 250.0});
  Eigen::VectorXd q0 = home_;
  ASSERT_TRUE(solver_->solve(p, q0).converged());
  const KinematicsData d = kinematicsAt(*model_, q0);
  const int forearm = model_->right_hand.arm_shapes[1];
  const Eigen::Vector3d p_ee = d.X_WF[model_->right_hand.end_effector].translation();
  const Eigen::Vector3d p_elbow = d.X_WL[model_->linkIndex("RightForearm")].translation();
  const Eigen::Vector3d p_shoulder = d.X_WL[model_->linkIndex("RightShoulderFlexion")].translation();
  const Eigen::Vector3d n = (p_shoulder - p_elbow).cross(p_ee - p_elbow).normalized();
  // 4 mm into the forearm.
  AnalyticWorld world(body_, {{d.X_WS[forearm].translation() + (35.0 + 20.0 - 4.0) * n, 20.0}});
  ASSERT_LT(nearest(*model_, world, q0, model_->right_hand.arm_shapes), 0.0);
  p.world = &world;
  p.avoid_shapes = model_->right_hand.arm_shapes;
  Eigen::VectorXd q = q0;
  const IkResult r = solver_->solve(p, q);
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_TRUE(std::isfinite(r.objective));
  EXPECT_GT(nearest(*model_, world, q, model_->right_hand.arm_shapes), 0.0);
}

TEST_F(GradientIkAvoidance, SelfCollisionAvoidanceKeepsTheHandOffTheBody) {
  // The right fingertip pulled in and down beside the thigh: the hand shape
  // comes near the thigh shape.
  IkProblem p = reachFromHome({0.0, 150.0, -110.0});
  AnalyticWorld world(body_, {});
  const int hand = model_->right_hand.hand_shapes[0];
  const auto selfNearest = [&](const Eigen::VectorXd& q) {
    world.setBodyPoses(kinematicsAt(*model_, q).X_WS);
    std::vector<ShapeDistance> out;
    world.selfDistances(std::numeric_limits<double>::infinity(), out);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& d : out) {
      if (d.shape == hand || d.obstacle == hand) best = std::min(best, d.distance_mm);
    }
    return best;
  };
  Eigen::VectorXd q_off = home_;
  ASSERT_TRUE(solver_->solve(p, q_off).converged());
  const double d_off = selfNearest(q_off);
  ASSERT_LT(d_off, p.repulsive.d_star_mm) << "the setup must bring the hand near the body";
  p.world = &world;
  p.self_collision_avoidance = true;
  Eigen::VectorXd q_on = home_;
  const IkResult r = solver_->solve(p, q_on);
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_TRUE(conformance::allTargetsMet(*model_, q_on, p));
  EXPECT_GT(world.queries(), 0);
  EXPECT_GT(selfNearest(q_on), d_off + 1.0) << "off " << d_off;
}

TEST_F(GradientIkAvoidance, BalanceKeepsTheCentreOfMassOverTheSupport) {
  IkProblem p = reachFromHome({450.0, 0.0, 250.0});
  const KinematicsData home = kinematicsAt(*model_, home_);
  p.support_center_W = home.X_WF[model_->right_foot.sole].translation().head<2>();
  p.support_radius_mm = 40.0;
  const auto excursion = [&](const Eigen::VectorXd& q) {
    return (centerOfMass(*model_, kinematicsAt(*model_, q)).head<2>() - p.support_center_W).norm();
  };
  Eigen::VectorXd q_off = home_;
  ASSERT_TRUE(solver_->solve(p, q_off).converged());
  ASSERT_GT(excursion(q_off), p.support_radius_mm + 5.0) << "the setup must upset the balance";
  p.balance = true;
  Eigen::VectorXd q_on = home_;
  const IkResult r = solver_->solve(p, q_on);
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_LE(excursion(q_on), p.support_radius_mm + 1.0) << "off " << excursion(q_off);
}

TEST_F(GradientIkAvoidance, WorldIsLeftAtTheReturnedConfiguration) {
  IkProblem p = reachFromHome({250.0, 0.0, 250.0});
  AnalyticWorld world(body_, {{kinematicsAt(*model_, home_).X_WF[model_->right_hand.end_effector].translation() +
                                   Eigen::Vector3d(150.0, 60.0, 150.0),
                               25.0}});
  p.world = &world;
  p.avoid_shapes = model_->right_hand.hand_shapes;
  Eigen::VectorXd q = home_;
  solver_->solve(p, q);
  DistanceQuery query;
  query.shapes = p.avoid_shapes;
  query.all = false;
  std::vector<ShapeDistance> now, expected;
  world.bodyDistances(query, now);
  AnalyticWorld fresh(body_, {{kinematicsAt(*model_, home_).X_WF[model_->right_hand.end_effector].translation() +
                                   Eigen::Vector3d(150.0, 60.0, 150.0),
                               25.0}});
  fresh.setBodyPoses(kinematicsAt(*model_, q).X_WS);
  fresh.bodyDistances(query, expected);
  ASSERT_EQ(now.size(), expected.size());
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_DOUBLE_EQ(now[i].distance_mm, expected[i].distance_mm);
}

}  // namespace
}  // namespace narrowgap::ik_gradient
