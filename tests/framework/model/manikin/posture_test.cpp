// Placing the manikin (standingConfiguration) and what its joints mean: the
// paper's wrist rotation turns the palm up and down, the hand fits an 18 mm
// slot only flat.
#include <gtest/gtest.h>

#include <numbers>

#include "manikin_test_support.h"
#include "narrowgap/error.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

struct Placement {
  Eigen::Vector2d position;
  double yaw_deg;
};

class Standing : public ::testing::TestWithParam<Placement> {};

TEST_P(Standing, FeetOnTheFloorAtThePositionFacingYaw) {
  const auto model = buildDefaultManikin(1755.0);
  const Placement p = GetParam();
  const Eigen::VectorXd q = standingConfiguration(*model, p.position, p.yaw_deg * kDeg);
  ASSERT_EQ(q.size(), model->dof());
  EXPECT_LT((clampToLimits(*model, q) - q).norm(), 1e-12) << "within limits";

  KinematicsData data(*model);
  forwardKinematics(*model, data, q);
  updateFrames(*model, data);
  const Eigen::Vector3d right = data.X_WF[model->right_foot.sole].translation();
  const Eigen::Vector3d left = data.X_WF[model->left_foot.sole].translation();
  EXPECT_NEAR(right.z(), 0.0, 1e-9);
  EXPECT_NEAR(left.z(), 0.0, 1e-9);
  EXPECT_LT(((0.5 * (right + left)).head<2>() - p.position).norm(), 1e-9)
      << "midway between the ankles " << (0.5 * (right + left)).transpose();
  // Facing yaw: the left foot lies to the left of the right one.
  const Eigen::Vector2d facing(std::cos(p.yaw_deg * kDeg), std::sin(p.yaw_deg * kDeg));
  const Eigen::Vector2d leftward(-facing.y(), facing.x());
  EXPECT_GT((left - right).head<2>().dot(leftward), 50.0);
  EXPECT_NEAR((left - right).head<2>().dot(facing), 0.0, 1e-9);
  // Upright: the pelvis's z axis is vertical and its x axis is the facing.
  const Eigen::Matrix3d R = data.X_WL[model->linkIndex("Pelvis")].linear();
  EXPECT_NEAR(R.col(2).z(), 1.0, 1e-12);
  EXPECT_NEAR(R.col(0).head<2>().dot(facing), 1.0, 1e-12);
  // Arms by the sides: the fingertips hang beside the thighs, below the hips.
  for (const HandInfo* h : {&model->right_hand, &model->left_hand}) {
    const Eigen::Vector3d tip = data.X_WF[h->end_effector].translation();
    EXPECT_NEAR(tip.z() / 1755.0, 0.39, 0.03);
    EXPECT_LT(((tip - 0.5 * (right + left)).head<2>()).norm(), 0.15 * 1755.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Placements, Standing,
                         ::testing::Values(Placement{{0, 0}, 0}, Placement{{-350, 120}, 90},
                                           Placement{{1200, -800}, -135}, Placement{{10, 20}, 270},
                                           Placement{{4000, 0}, 540}, Placement{{0, 0}, -200}));

TEST(StandingPosture, IsTheModelsZeroConfigurationAtTheOrigin) {
  const auto model = buildDefaultManikin(1700.0);
  const Eigen::VectorXd q = standingConfiguration(*model, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_LT(q.norm(), 1e-9);
}

TEST(StandingPosture, OutOfReachOfTheRootIsAnInputError) {
  const auto model = buildDefaultManikin(1755.0);
  try {
    standingConfiguration(*model, Eigen::Vector2d(6000.0, 0.0), 0.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "manikin.position");
  }
}

// The palm normal (out of the palm), from the fingertip frames and the wrist.
Eigen::Vector3d palmNormal(const ManikinModel& m, Side side, const Eigen::VectorXd& q) {
  KinematicsData data(m);
  forwardKinematics(m, data, q);
  updateFrames(m, data);
  const HandInfo& h = m.hand(side);
  const Eigen::Vector3d distal = (data.X_WF[h.end_effector].translation() - data.p_WJ[h.wrist_rotation]).normalized();
  Eigen::Vector3d radial = data.X_WF[h.index_tip].translation() - data.X_WF[h.ring_tip].translation();
  radial = (radial - radial.dot(distal) * distal).normalized();
  // Right hand: radial x distal leaves the palm; the left hand is its mirror.
  return side == Side::kRight ? radial.cross(distal) : distal.cross(radial);
}

TEST(WristRotation, ZeroFacesThePalmInwardPositiveTurnsItUp) {
  const auto model = buildDefaultManikin(1755.0);
  for (Side side : {Side::kRight, Side::kLeft}) {
    const std::string prefix = side == Side::kRight ? "Right" : "Left";
    const double inward = side == Side::kRight ? 1.0 : -1.0;  // toward the midline, +y for the right hand
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model->dof());
    EXPECT_GT(palmNormal(*model, side, q).y() * inward, 0.99) << prefix << " hanging";
    // Arm raised forward: neutral faces inward, +90 up (supine), -90 down (prone).
    q[model->jointIndex("Joint" + prefix + "ShoulderFlexion")] = 90 * kDeg;
    const int theta = model->jointIndex("Joint" + prefix + "WristRotation");
    EXPECT_GT(palmNormal(*model, side, q).y() * inward, 0.99) << prefix << " forward";
    q[theta] = 90 * kDeg;
    EXPECT_GT(palmNormal(*model, side, q).z(), 0.99) << prefix << " supinated";
    q[theta] = -90 * kDeg;
    EXPECT_LT(palmNormal(*model, side, q).z(), -0.99) << prefix << " pronated";
  }
}

TEST(JointSigns, PositiveIsTheNamedMotion) {
  const auto model = buildDefaultManikin(1755.0);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model->dof());
  const auto moved = [&](const std::string& joint, double deg, const std::string& frame) {
    Eigen::VectorXd q = q0;
    q[model->jointIndex(joint)] = deg * kDeg;
    return Eigen::Vector3d(test::framePosition(*model, q, frame) - test::framePosition(*model, q0, frame));
  };
  // Shoulder flexion and elbow flexion bring the hand forward (+x).
  EXPECT_GT(moved("JointRightShoulderFlexion", 30, "RightMiddleTip").x(), 100.0);
  EXPECT_GT(moved("JointLeftElbow", 30, "LeftMiddleTip").x(), 100.0);
  // Abduction lifts each arm away from the midline.
  EXPECT_LT(moved("JointRightShoulderAbduction", 30, "RightMiddleTip").y(), -100.0);
  EXPECT_GT(moved("JointLeftShoulderAbduction", 30, "LeftMiddleTip").y(), 100.0);
  // Trunk flexion bends forward; hip flexion swings the foot forward.
  Eigen::VectorXd bent = q0;
  bent[model->jointIndex("JointLumbarFlexion")] = 20 * kDeg;
  EXPECT_GT(test::jointPosition(*model, bent, "RightShoulderFlexion").x(), 50.0);
  EXPECT_GT(moved("JointRightHipFlexion", 30, "RightSole").x(), 100.0);
  // Knee flexion takes the foot back.
  EXPECT_LT(moved("JointRightKnee", 30, "RightSole").x(), -100.0);
}

// Signed penetration of a hand capsule into the walls of a slot: the walls
// are the half-spaces |y| >= half_width of the hand's frame (y out of the
// palm, at the hand's mid-plane), beyond a depth `entry` back from the middle
// fingertip along the fingers. For a capsule whose core lies in a plane of
// constant y, the part at |y| = half_width is a flat stadium of radius rho
// around the core; it reaches the walls when it extends past the entry.
bool entersWalls(const Eigen::Vector3d& a_H, const Eigen::Vector3d& b_H, double radius, double half_width,
                 double entry_z) {
  EXPECT_NEAR(a_H.y(), b_H.y(), 1e-9) << "core not in a plane of constant y";
  const double y = std::abs(a_H.y());
  if (y + radius <= half_width) return false;
  const double rho = y >= half_width ? radius : std::sqrt(radius * radius - (half_width - y) * (half_width - y));
  // Fingers point to -z in the hand frame: depth past the entry is entry_z - z.
  return std::min(a_H.z(), b_H.z()) - rho < entry_z;
}

TEST(HandInSlot, FingertipEntersAn18mmSlotFlatButNotA12mmOne) {
  for (double H : {1600.0, 1755.0, 1870.0}) {
    const auto model = buildDefaultManikin(H);
    KinematicsData data(*model);
    forwardKinematics(*model, data, Eigen::VectorXd::Zero(model->dof()));
    updateFrames(*model, data);
    updateShapes(*model, data);
    for (Side side : {Side::kRight, Side::kLeft}) {
      const HandInfo& h = model->hand(side);
      // Hand frame H: origin at the wrist, z up the fingers (standing), y out of the palm.
      const double out = side == Side::kRight ? 1.0 : -1.0;
      Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
      X_WH.translation() = data.p_WJ[h.wrist_rotation];
      X_WH.linear() = Eigen::Vector3d(1, out, 1).asDiagonal();
      const Eigen::Vector3d tip_H = X_WH.inverse() * data.X_WF[h.end_effector].translation();
      const auto enters = [&](double slot_mm, double depth_mm) {
        bool hit = false;
        for (int s : h.hand_shapes) {
          const auto [a, b] = test::core(model->body.shapes[s].shape, data.X_WS[s]);
          hit = hit || entersWalls(X_WH.inverse() * a, X_WH.inverse() * b, model->body.shapes[s].shape.radius_mm,
                                   0.5 * slot_mm, tip_H.z() + depth_mm);
        }
        return !hit;
      };
      EXPECT_TRUE(enters(18.0, 25.0)) << H << ": 25 mm into an 18 mm slot, palm flat";
      EXPECT_FALSE(enters(18.0, 80.0)) << H << ": the palm does not follow";
      // Only the round cap of the fingertip (about 2.5 mm) gets into a 12 mm slot.
      EXPECT_FALSE(enters(12.0, 5.0)) << H << ": 5 mm into a 12 mm slot";
      // Edge-on (the slot across the fingers' row) the neighbouring fingertips
      // stand more than 9 mm to each side of the middle one within 25 mm.
      const Eigen::Vector3d index_H = X_WH.inverse() * data.X_WF[h.index_tip].translation();
      EXPECT_GT(std::abs(index_H.x() - tip_H.x()), 9.0);
      EXPECT_LT(index_H.z() - tip_H.z(), 25.0);
    }
  }
}

}  // namespace
}  // namespace narrowgap
