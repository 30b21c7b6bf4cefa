// Roll, pitch, yaw about fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll).
#include "narrowgap/scene/rpy.h"

#include <gtest/gtest.h>

#include <random>

namespace narrowgap {
namespace {

TEST(Rpy, PitchNinetyTurnsLocalZIntoWorldX) {
  // The contract's example pipe: a cylinder with rpy [0, 90, 0] lies along x.
  const Eigen::Vector3d z_W = rotationFromRpyDeg(Eigen::Vector3d(0, 90, 0)) * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(z_W.isApprox(Eigen::Vector3d::UnitX(), 1e-12)) << z_W.transpose();
}

TEST(Rpy, AppliedRollThenPitchThenYawAboutFixedAxes) {
  // Roll 90 about x takes y to z; pitch 90 about y then takes that z to x; yaw 90 about z takes x to y.
  const Eigen::Matrix3d R = rotationFromRpyDeg(Eigen::Vector3d(90, 90, 90));
  EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const Eigen::Matrix3d yaw_only = rotationFromRpyDeg(Eigen::Vector3d(0, 0, 30));
  EXPECT_TRUE(yaw_only.isApprox(Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

TEST(Rpy, InverseGivesTheSameRotation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-90.0, 90.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Eigen::Matrix3d R = rotationFromRpyDeg(rpy);
    const Eigen::Vector3d back = rpyDegFromRotation(R);
    EXPECT_TRUE(rotationFromRpyDeg(back).isApprox(R, 1e-9));
    EXPECT_TRUE(back.isApprox(rpy, 1e-7)) << rpy.transpose() << " -> " << back.transpose();
  }
}

TEST(Rpy, GimbalLockStillGivesTheSameRotation) {
  for (const double pitch : {90.0, -90.0}) {
    for (const double roll : {0.0, 25.0, -70.0}) {
      const Eigen::Matrix3d R = rotationFromRpyDeg(Eigen::Vector3d(roll, pitch, 40.0));
      const Eigen::Vector3d back = rpyDegFromRotation(R);
      EXPECT_NEAR(back.y(), pitch, 1e-6);
      EXPECT_TRUE(rotationFromRpyDeg(back).isApprox(R, 1e-9)) << back.transpose();
    }
  }
}

}  // namespace
}  // namespace narrowgap
