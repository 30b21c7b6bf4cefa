// The built-in manikin against the published figures it is built from, at
// three statures: ANSUR II men P5 (1648 would do) to P95, taken as 1600, 1755
// and 1870 mm. The reference values are written here from the sources, not
// read from the library.
#include <gtest/gtest.h>

#include "manikin_test_support.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

// de Leva 1996, men of 1741 mm: joint-centre segment lengths (mm).
constexpr double kDeLevaStature = 1741.0;
constexpr double kDeLevaUpperArm = 281.7;
constexpr double kDeLevaForearm = 268.9;
constexpr double kDeLevaWristToFingertip = 187.9;
// ANSUR II men P50 at 1755 mm: hand length, breadth (mm).
constexpr double kAnsurStature = 1755.0;
constexpr double kAnsurHandLength = 193.0;
constexpr double kAnsurHandBreadth = 88.0;
// Garrett 1970: hand thickness at metacarpale III, men (mm).
constexpr double kGarrettHandThickness = 32.9;

class Anthropometry : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override {
    H_ = GetParam();
    model_ = buildDefaultManikin(H_);
    q_ = Eigen::VectorXd::Zero(model_->dof());  // standing
  }
  Eigen::Vector3d joint(const std::string& link) const { return test::jointPosition(*model_, q_, link); }
  Eigen::Vector3d frame(const std::string& name) const { return test::framePosition(*model_, q_, name); }

  double H_ = 0.0;
  std::shared_ptr<const ManikinModel> model_;
  Eigen::VectorXd q_;
};

// |got / want - 1| <= tolerance.
void expectRatio(double got, double want, double tolerance, const std::string& what) {
  EXPECT_NEAR(got / want, 1.0, tolerance) << what << ": got " << got << " mm, want " << want << " mm";
}

TEST_P(Anthropometry, ArmSegmentsFollowDeLeva) {
  for (const std::string side : {"Right", "Left"}) {
    const Eigen::Vector3d shoulder = joint(side + "ShoulderFlexion");
    const Eigen::Vector3d elbow = joint(side + "Forearm");
    const Eigen::Vector3d wrist = joint(side + "WristRotation");
    const double scale = H_ / kDeLevaStature;
    expectRatio((shoulder - elbow).norm(), kDeLevaUpperArm * scale, 0.01, side + " upper arm");
    expectRatio((elbow - wrist).norm(), kDeLevaForearm * scale, 0.01, side + " forearm");
    // The hand follows ANSUR II (193 mm at 1755), 2.7 % longer than de Leva's
    // 187.9 mm at 1741: the two surveys' wrist landmarks differ.
    const double hand = (frame(side + "MiddleTip") - wrist).norm();
    expectRatio(hand, kDeLevaWristToFingertip * scale, 0.04, side + " wrist to fingertip (de Leva)");
    expectRatio(hand, kAnsurHandLength * H_ / kAnsurStature, 0.01, side + " hand length (ANSUR II)");
  }
}

TEST_P(Anthropometry, HeightsAndWidthsFollowDrillisAndContini) {
  for (const std::string side : {"Right", "Left"}) {
    EXPECT_NEAR(joint(side + "ShoulderFlexion").z() / H_, 0.818, 0.818 * 0.02) << side << " shoulder";
    EXPECT_NEAR(joint(side + "HipFlexion").z() / H_, 0.530, 0.530 * 0.02) << side << " hip";
    EXPECT_NEAR(joint(side + "Shank").z() / H_, 0.285, 0.285 * 0.03) << side << " knee";
    // Middle fingertip with the arms hanging: 0.377 H [D&C]; 0.36-0.40 H.
    const double tip = frame(side + "MiddleTip").z() / H_;
    EXPECT_GE(tip, 0.36) << side;
    EXPECT_LE(tip, 0.40) << side;
  }
  const double width = (joint("RightShoulderFlexion") - joint("LeftShoulderFlexion")).norm();
  EXPECT_NEAR(width / H_, 0.259, 0.259 * 0.03) << "shoulder width";
}

TEST_P(Anthropometry, HeadTopIsTheStature) {
  KinematicsData data(*model_);
  forwardKinematics(*model_, data, q_);
  updateShapes(*model_, data);
  double top = 0.0;
  for (std::size_t s = 0; s < model_->body.shapes.size(); ++s) {
    const auto [a, b] = test::core(model_->body.shapes[s].shape, data.X_WS[s]);
    top = std::max(top, std::max(a.z(), b.z()) + model_->body.shapes[s].shape.radius_mm);
  }
  EXPECT_NEAR(top / H_, 1.0, 0.01);
}

// The breadth of the hand's cross-section, along its radial (thumb-side) axis,
// at a distance `depth` from the wrist along the fingers: found by sampling the
// section line through the hand's mid-plane every 0.05 mm.
double handBreadthAt(const ManikinModel& m, const HandInfo& hand, double depth) {
  KinematicsData data(m);
  forwardKinematics(m, data, Eigen::VectorXd::Zero(m.dof()));
  updateShapes(m, data);
  const Eigen::Vector3d wrist = data.p_WJ[hand.wrist_rotation];
  // Standing: fingers point down (-z), thumbs forward (+x).
  double lo = 1e9, hi = -1e9;
  for (double x = -150.0; x <= 150.0; x += 0.05) {
    const Eigen::Vector3d p = wrist + Eigen::Vector3d(x, 0, -depth);
    for (int s : hand.hand_shapes) {
      if (test::pointShapeDistance(p, m.body.shapes[s].shape, data.X_WS[s]) <= 0.0) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  return hi - lo;
}

TEST_P(Anthropometry, HandBreadthAndThicknessFollowAnsurAndGarrett) {
  const double s = H_ / kAnsurStature;
  for (const HandInfo* hand : {&model_->right_hand, &model_->left_hand}) {
    // Near the wrist (15 % of the palm), proximal to the thumb: the palm's
    // breadth, which its parallel capsules keep to the metacarpal heads.
    expectRatio(handBreadthAt(*model_, *hand, 0.15 * 116.0 * s), kAnsurHandBreadth * s, 0.01, "hand breadth");
    expectRatio(hand->hand_thickness_mm, kGarrettHandThickness * s, 0.01, "hand thickness");
    // The thickest shape of the hand is the palm, at the hand thickness.
    double thickest = 0.0;
    for (int i : hand->hand_shapes) thickest = std::max(thickest, 2 * model_->body.shapes[i].shape.radius_mm);
    expectRatio(thickest, kGarrettHandThickness * s, 0.01, "palm capsule diameter");
  }
}

TEST_P(Anthropometry, FingersCannotPassA12mmSlot) {
  for (const HandInfo* hand : {&model_->right_hand, &model_->left_hand}) {
    EXPECT_GT(hand->finger_thickness_mm, 12.0);
    for (int i : hand->hand_shapes) {
      EXPECT_GT(2 * model_->body.shapes[i].shape.radius_mm, 12.0) << "hand shape " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Statures, Anthropometry, ::testing::Values(1600.0, 1755.0, 1870.0));

}  // namespace
}  // namespace narrowgap
