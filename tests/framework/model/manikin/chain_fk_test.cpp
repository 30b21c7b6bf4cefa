// Forward kinematics, Jacobians and centre of mass of a 3-link chain against
// poses worked out by hand.
//
// The chain: Base turns about z at (0, 0, 100); Upper turns about y at 200 mm
// along Base's x; Slider slides along the x axis of a joint frame that sits
// 150 mm along Upper's x, turned 90 degrees about z (so it slides along
// Upper's y). Frame Tip is 10 mm along Slider's x.
#include <gtest/gtest.h>

#include <numbers>

#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap {
namespace {

constexpr double kPi = std::numbers::pi;

ManikinModel chain() {
  ManikinModel m;
  m.name = "chain";
  Link base;
  base.name = "Base";
  base.joint_name = "JointBase";
  base.X_PJ.translation() = Eigen::Vector3d(0, 0, 100);
  base.axis_J = Eigen::Vector3d::UnitZ();
  base.lower = -kPi;
  base.upper = kPi;
  base.mass_kg = 1.0;
  Link upper;
  upper.name = "Upper";
  upper.joint_name = "JointUpper";
  upper.parent = 0;
  upper.X_PJ.translation() = Eigen::Vector3d(200, 0, 0);
  upper.axis_J = Eigen::Vector3d::UnitY();
  upper.lower = -kPi;
  upper.upper = kPi;
  upper.mass_kg = 2.0;
  upper.com_L = Eigen::Vector3d(100, 0, 0);
  Link slider;
  slider.name = "Slider";
  slider.joint_name = "JointSlider";
  slider.parent = 1;
  slider.type = JointType::kPrismatic;
  slider.X_PJ = Eigen::Translation3d(150, 0, 0) * Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ());
  slider.axis_J = Eigen::Vector3d::UnitX();
  slider.lower = -100;
  slider.upper = 100;
  slider.mass_kg = 1.0;
  m.links = {base, upper, slider};
  Frame tip;
  tip.name = "Tip";
  tip.link = 2;
  tip.X_LF.translation() = Eigen::Vector3d(10, 0, 0);
  m.frames = {tip};
  return m;
}

struct Pose {
  Eigen::Vector3d tip;    // worked out by hand
  Eigen::Vector3d tip_x;  // Tip's x axis in W
  Eigen::Vector3d tip_z;  // Tip's z axis in W
};

Pose evaluate(const ManikinModel& m, const Eigen::Vector3d& q) {
  KinematicsData data(m);
  forwardKinematics(m, data, q);
  updateFrames(m, data);
  const Eigen::Isometry3d& X = data.X_WF[0];
  return {X.translation(), X.linear().col(0), X.linear().col(2)};
}

void expectNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LT((got - want).norm(), 1e-9) << what << ": got " << got.transpose() << ", want " << want.transpose();
}

TEST(ChainForwardKinematics, ZeroConfiguration) {
  const Pose p = evaluate(chain(), Eigen::Vector3d::Zero());
  // 200 + 150 along x, the tip 10 mm along the turned x = +y.
  expectNear(p.tip, {350, 10, 100}, "tip");
  expectNear(p.tip_x, {0, 1, 0}, "x axis");
  expectNear(p.tip_z, {0, 0, 1}, "z axis");
}

TEST(ChainForwardKinematics, BaseQuarterTurn) {
  const Pose p = evaluate(chain(), {kPi / 2, 0, 0});
  // (350, 10) turned 90 degrees about z -> (-10, 350).
  expectNear(p.tip, {-10, 350, 100}, "tip");
  expectNear(p.tip_x, {-1, 0, 0}, "x axis");
}

TEST(ChainForwardKinematics, UpperQuarterTurn) {
  const Pose p = evaluate(chain(), {0, kPi / 2, 0});
  // About y at (200, 0, 100): Upper's x goes to -z, so the 150 mm offset
  // points down; the tip's 10 mm along y is unchanged.
  expectNear(p.tip, {200, 10, -50}, "tip");
  expectNear(p.tip_x, {0, 1, 0}, "x axis");
  expectNear(p.tip_z, {1, 0, 0}, "z axis");
}

TEST(ChainForwardKinematics, SliderOut) {
  const Pose p = evaluate(chain(), {0, 0, 25});
  expectNear(p.tip, {350, 35, 100}, "tip");
}

TEST(ChainForwardKinematics, AllJointsMoved) {
  const Pose p = evaluate(chain(), {kPi / 2, -kPi / 2, 5});
  // In Upper: (150, 15, 0); about y by -90: x -> +z gives (0, 15, 150);
  // plus 200 along Base's x: (200, 15, 150); about z by 90: (-15, 200, 150);
  // lifted by 100.
  expectNear(p.tip, {-15, 200, 250}, "tip");
  // Tip's x: Upper's y = Base's y, turned to -x.
  expectNear(p.tip_x, {-1, 0, 0}, "x axis");
  // Tip's z: Upper's z, which the -90 about y turns to -x, then to -y.
  expectNear(p.tip_z, {0, -1, 0}, "z axis");
}

TEST(ChainForwardKinematics, JacobianColumnsAtZero) {
  const ManikinModel m = chain();
  KinematicsData data(m);
  forwardKinematics(m, data, Eigen::Vector3d::Zero());
  updateFrames(m, data);
  Eigen::MatrixXd J;
  frameJacobian(m, data, 0, J);
  ASSERT_EQ(J.rows(), 6);
  ASSERT_EQ(J.cols(), 3);
  // Base: z x (tip - (0, 0, 100)) = z x (350, 10, 0) = (-10, 350, 0).
  expectNear(J.block<3, 1>(0, 0), {-10, 350, 0}, "base linear");
  expectNear(J.block<3, 1>(3, 0), {0, 0, 1}, "base angular");
  // Upper: y x (tip - (200, 0, 100)) = y x (150, 10, 0) = (0, 0, -150).
  expectNear(J.block<3, 1>(0, 1), {0, 0, -150}, "upper linear");
  expectNear(J.block<3, 1>(3, 1), {0, 1, 0}, "upper angular");
  // Slider: along Upper's y, no rotation.
  expectNear(J.block<3, 1>(0, 2), {0, 1, 0}, "slider linear");
  expectNear(J.block<3, 1>(3, 2), {0, 0, 0}, "slider angular");
}

TEST(ChainForwardKinematics, CenterOfMassAtZero) {
  const ManikinModel m = chain();
  KinematicsData data(m);
  forwardKinematics(m, data, Eigen::Vector3d::Zero());
  // Masses 1 at (0, 0, 100), 2 at (300, 0, 100), 1 at (350, 0, 100).
  expectNear(centerOfMass(m, data), {(600.0 + 350.0) / 4.0, 0, 100}, "com");
  Eigen::MatrixXd J;
  centerOfMassJacobian(m, data, J);
  // Turning Base moves the masses at x = 300 and 350 along +y.
  expectNear(J.col(0), {0, (2 * 300.0 + 350.0) / 4.0, 0}, "com base column");
  expectNear(J.col(2), {0, 1.0 / 4.0, 0}, "com slider column");
}

TEST(ChainForwardKinematics, ChainAndAncestors) {
  const ManikinModel m = chain();
  EXPECT_EQ(m.chain(2), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(m.isAncestor(0, 2));
  EXPECT_FALSE(m.isAncestor(2, 0));
  EXPECT_EQ(m.jointIndex("JointSlider"), 2);
  EXPECT_EQ(m.linkIndex("Upper"), 1);
  EXPECT_EQ(m.frameIndex("Nope"), -1);
}

TEST(ChainForwardKinematics, ClampToLimits) {
  const ManikinModel m = chain();
  const Eigen::VectorXd q = clampToLimits(m, Eigen::Vector3d(4.0, -0.5, 250.0));
  expectNear(q, {kPi, -0.5, 100}, "clamped");
}

}  // namespace
}  // namespace narrowgap
