// The analytic Jacobians of the built-in manikin against central finite
// differences at random configurations within the limits (seeded).
#include <gtest/gtest.h>

#include <random>

#include "manikin_test_support.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

constexpr double kStep = 1e-6;       // rad or mm
constexpr double kTolerance = 2e-5;  // mm per rad (per mm), or rad per rad

// The rotation vector of R: axis times angle.
Eigen::Vector3d logMap(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

class DefaultManikinJacobian : public ::testing::Test {
 protected:
  void SetUp() override { model_ = buildDefaultManikin(1755.0); }

  // Configurations within the limits; the root translation kept within 2 m.
  std::vector<Eigen::VectorXd> configurations(unsigned seed, int count) const {
    std::mt19937 rng(seed);
    std::vector<Eigen::VectorXd> out;
    for (int i = 0; i < count; ++i) out.push_back(test::randomConfiguration(*model_, rng));
    return out;
  }

  Eigen::VectorXd bumped(const Eigen::VectorXd& q, int j, double h) const {
    Eigen::VectorXd out = q;
    out[j] += h;
    return out;
  }

  std::shared_ptr<const ManikinModel> model_;
};

TEST_F(DefaultManikinJacobian, EveryFramePositionAndOrientation) {
  const ManikinModel& m = *model_;
  KinematicsData data(m), plus(m), minus(m);
  Eigen::MatrixXd J;
  for (const Eigen::VectorXd& q : configurations(7, 4)) {
    forwardKinematics(m, data, q);
    updateFrames(m, data);
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      frameJacobian(m, data, f, J);
      for (int j = 0; j < m.dof(); ++j) {
        forwardKinematics(m, plus, bumped(q, j, kStep));
        forwardKinematics(m, minus, bumped(q, j, -kStep));
        updateFrames(m, plus);
        updateFrames(m, minus);
        const Eigen::Vector3d v = (plus.X_WF[f].translation() - minus.X_WF[f].translation()) / (2 * kStep);
        const Eigen::Vector3d w = logMap(plus.X_WF[f].linear() * minus.X_WF[f].linear().transpose()) / (2 * kStep);
        EXPECT_LT((J.block<3, 1>(0, j) - v).norm(), kTolerance * (1.0 + v.norm()))
            << "frame " << m.frames[f].name << ", joint " << m.links[j].joint_name;
        EXPECT_LT((J.block<3, 1>(3, j) - w).norm(), kTolerance)
            << "frame " << m.frames[f].name << ", joint " << m.links[j].joint_name;
      }
    }
  }
}

TEST_F(DefaultManikinJacobian, PointJacobianOfPointsOnEveryShapedLink) {
  const ManikinModel& m = *model_;
  KinematicsData data(m), plus(m), minus(m);
  Eigen::MatrixXd J;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(-100.0, 100.0);
  for (const Eigen::VectorXd& q : configurations(13, 3)) {
    forwardKinematics(m, data, q);
    for (const BodyShape& shape : m.body.shapes) {
      const int link = shape.link;
      const Eigen::Vector3d p_L(offset(rng), offset(rng), offset(rng));
      const Eigen::Vector3d p_W = data.X_WL[link] * p_L;
      pointJacobian(m, data, link, p_W, J);
      ASSERT_EQ(J.rows(), 3);
      for (int j = 0; j < m.dof(); ++j) {
        forwardKinematics(m, plus, bumped(q, j, kStep));
        forwardKinematics(m, minus, bumped(q, j, -kStep));
        const Eigen::Vector3d v = (plus.X_WL[link] * p_L - minus.X_WL[link] * p_L) / (2 * kStep);
        EXPECT_LT((J.col(j) - v).norm(), kTolerance * (1.0 + v.norm()))
            << "link " << m.links[link].name << ", joint " << m.links[j].joint_name;
      }
    }
  }
}

TEST_F(DefaultManikinJacobian, CenterOfMass) {
  const ManikinModel& m = *model_;
  KinematicsData data(m), plus(m), minus(m);
  Eigen::MatrixXd J;
  for (const Eigen::VectorXd& q : configurations(17, 5)) {
    forwardKinematics(m, data, q);
    centerOfMassJacobian(m, data, J);
    ASSERT_EQ(J.rows(), 3);
    for (int j = 0; j < m.dof(); ++j) {
      forwardKinematics(m, plus, bumped(q, j, kStep));
      forwardKinematics(m, minus, bumped(q, j, -kStep));
      const Eigen::Vector3d v = (centerOfMass(m, plus) - centerOfMass(m, minus)) / (2 * kStep);
      EXPECT_LT((J.col(j) - v).norm(), kTolerance * (1.0 + v.norm())) << "joint " << m.links[j].joint_name;
    }
  }
}

TEST_F(DefaultManikinJacobian, ColumnsOffTheChainAreZero) {
  const ManikinModel& m = *model_;
  KinematicsData data(m);
  forwardKinematics(m, data, configurations(19, 1).front());
  updateFrames(m, data);
  Eigen::MatrixXd J;
  const int tip = m.right_hand.end_effector;
  frameJacobian(m, data, tip, J);
  const int tip_link = m.frames[tip].link;
  for (int j = 0; j < m.dof(); ++j) {
    if (!m.isAncestor(j, tip_link)) {
      EXPECT_EQ(J.col(j).norm(), 0.0) << m.links[j].joint_name;
    }
  }
  // The left arm's joints do not move the right fingertip; the right ones do.
  EXPECT_EQ(J.col(m.jointIndex("JointLeftElbow")).norm(), 0.0);
  EXPECT_GT(J.col(m.jointIndex("JointRightElbow")).norm(), 0.0);
}

}  // namespace
}  // namespace narrowgap
