// The built-in manikin as a model: validity, joint names and limits, mass and
// centre of mass, collision shapes, self-collision pairs, hands and feet.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "manikin_test_support.h"
#include "narrowgap/error.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class DefaultModel : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override {
    H_ = GetParam();
    model_ = buildDefaultManikin(H_);
  }
  const ManikinModel& m() const { return *model_; }
  double H_ = 0.0;
  std::shared_ptr<const ManikinModel> model_;
};

TEST_P(DefaultModel, IsValid) {
  std::string why;
  EXPECT_TRUE(m().isValid(&why)) << why;
  EXPECT_EQ(m().name, "default");
  EXPECT_DOUBLE_EQ(m().stature_mm, H_);
  // Topological order and every joint within its limits at q = 0 (standing).
  for (int i = 0; i < m().dof(); ++i) {
    EXPECT_LT(m().links[i].parent, i);
    EXPECT_LE(m().links[i].lower, 0.0) << m().links[i].joint_name;
    EXPECT_GE(m().links[i].upper, 0.0) << m().links[i].joint_name;
  }
}

TEST_P(DefaultModel, JointNamesInThePapersStyle) {
  const char* required[] = {"RootTranslationX",
                            "RootTranslationY",
                            "RootTranslationZ",
                            "RootRotationZ",
                            "RootRotationY",
                            "RootRotationX",
                            "JointLumbarFlexion",
                            "JointThoracicFlexion",
                            "JointNeckFlexion",
                            "JointRightShoulderFlexion",
                            "JointRightShoulderAbduction",
                            "JointRightShoulderRotation",
                            "JointRightElbow",
                            "JointRightWristRotation",
                            "JointLeftWristRotation",
                            "JointRightWristFlexion",
                            "JointRightWristDeviation",
                            "JointRightClavicleElevation",
                            "JointRightHipFlexion",
                            "JointRightKnee",
                            "JointRightAnkleFlexion",
                            "JointLeftKnee"};
  for (const char* name : required) EXPECT_GE(m().jointIndex(name), 0) << name;
  std::set<std::string> names, links;
  for (const Link& l : m().links) {
    EXPECT_TRUE(l.joint_name.rfind("Joint", 0) == 0 || l.joint_name.rfind("Root", 0) == 0) << l.joint_name;
    EXPECT_TRUE(names.insert(l.joint_name).second) << "duplicate joint " << l.joint_name;
    EXPECT_TRUE(links.insert(l.name).second) << "duplicate link " << l.name;
  }
  for (const char* wrist : {"JointRightWristRotation", "JointLeftWristRotation"}) {
    const Link& l = m().links[m().jointIndex(wrist)];
    EXPECT_EQ(l.type, JointType::kRevolute);
    EXPECT_NEAR(l.lower, -90 * kDeg, 1e-12) << wrist;
    EXPECT_NEAR(l.upper, 90 * kDeg, 1e-12) << wrist;
    EXPECT_EQ(l.neutral, 0.0);
  }
  EXPECT_EQ(m().right_hand.wrist_rotation, m().jointIndex("JointRightWristRotation"));
  EXPECT_EQ(m().left_hand.wrist_rotation, m().jointIndex("JointLeftWristRotation"));
}

TEST_P(DefaultModel, RootJoints) {
  const char* translations[] = {"RootTranslationX", "RootTranslationY", "RootTranslationZ"};
  for (int k = 0; k < 3; ++k) {
    const int j = m().jointIndex(translations[k]);
    ASSERT_EQ(j, k) << "the root comes first";
    EXPECT_EQ(m().links[j].type, JointType::kPrismatic);
    EXPECT_NEAR(m().links[j].axis_J[k], 1.0, 1e-12);
    EXPECT_GT(m().links[j].comfort_weight, 0.0);
    EXPECT_LT(m().links[j].comfort_weight, 0.1) << "small per mm";
  }
  EXPECT_EQ(m().links[m().jointIndex("RootTranslationX")].upper, 5000.0);
  EXPECT_EQ(m().links[m().jointIndex("RootTranslationY")].lower, -5000.0);
  for (const char* r : {"RootRotationZ", "RootRotationY", "RootRotationX"}) {
    EXPECT_EQ(m().links[m().jointIndex(r)].type, JointType::kRevolute) << r;
  }
}

TEST_P(DefaultModel, ComfortWeightsStifferInSpineAndLegsThanArm) {
  const auto w = [&](const char* joint) { return m().links[m().jointIndex(joint)].comfort_weight; };
  for (const char* stiff : {"JointLumbarFlexion", "JointThoracicRotation", "JointRightHipFlexion", "JointRightKnee"}) {
    for (const char* arm : {"JointRightShoulderFlexion", "JointRightElbow", "JointRightShoulderAbduction"}) {
      EXPECT_GT(w(stiff), w(arm)) << stiff << " vs " << arm;
    }
  }
  for (const Link& l : m().links) EXPECT_GT(l.comfort_weight, 0.0) << l.joint_name;
}

TEST_P(DefaultModel, MassAndCenterOfMass) {
  const double total = m().totalMass();
  // Body mass grows with the cube of stature; 60-95 kg at 1755 mm is a man.
  const double at_reference = total * std::pow(1755.0 / H_, 3);
  EXPECT_GT(at_reference, 60.0);
  EXPECT_LT(at_reference, 95.0);
  // de Leva 1996 fractions: hand 0.61 %, forearm 1.62 %, thigh 14.16 %.
  const auto fraction = [&](const char* link) { return m().links[m().linkIndex(link)].mass_kg / total; };
  EXPECT_NEAR(fraction("RightHand"), 0.0061, 1e-4);
  EXPECT_NEAR(fraction("LeftForearm"), 0.0162, 1e-4);
  EXPECT_NEAR(fraction("RightThigh"), 0.1416, 1e-4);

  KinematicsData data(m());
  forwardKinematics(m(), data, Eigen::VectorXd::Zero(m().dof()));
  const Eigen::Vector3d com = centerOfMass(m(), data);
  EXPECT_GE(com.z() / H_, 0.55);
  EXPECT_LE(com.z() / H_, 0.58);
  // Symmetric about the sagittal plane, above the feet.
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  EXPECT_LT(std::abs(com.x()), 0.03 * H_);
}

TEST_P(DefaultModel, ShapesAreSweptSpheresOfModestCount) {
  EXPECT_LE(m().body.shapes.size(), 50u);
  EXPECT_GE(m().body.shapes.size(), 20u);
  for (const BodyShape& s : m().body.shapes) {
    EXPECT_TRUE(s.shape.type == ShapeType::kCapsule || s.shape.type == ShapeType::kSphere) << s.link_name;
    EXPECT_GT(s.shape.radius_mm, 0.0);
    EXPECT_EQ(m().links[s.link].name, s.link_name);
  }
}

// The trunk at human size: each level's capsule as deep as the body
// (diameter about 0.12-0.14 H) and, end to end, as broad as hips or chest.
TEST_P(DefaultModel, TrunkShapesHaveTheBodysDepthAndBreadth) {
  int trunk_shapes = 0;
  for (const BodyShape& s : m().body.shapes) {
    if (s.link_name != "Pelvis" && s.link_name != "Abdomen" && s.link_name != "Thorax") continue;
    ++trunk_shapes;
    const double depth = 2.0 * s.shape.radius_mm;
    EXPECT_GT(depth, 0.10 * H_) << s.link_name;
    EXPECT_LT(depth, 0.16 * H_) << s.link_name;
    const double breadth = s.shape.length_mm + depth;
    EXPECT_GT(breadth, 0.15 * H_) << s.link_name;
    EXPECT_LT(breadth, 0.21 * H_) << s.link_name;
    if (s.link_name == "Pelvis") {
      EXPECT_NEAR(breadth, 0.191 * H_, 0.005 * H_) << "hip breadth [D&C]";
    }
  }
  EXPECT_EQ(trunk_shapes, 4);
}

TEST_P(DefaultModel, SelfPairsSkipNeighboursAndAreApartStanding) {
  const ManikinModel& model = m();
  ASSERT_FALSE(model.body.self_pairs.empty());
  KinematicsData data(model);
  for (const Eigen::VectorXd& q : {Eigen::VectorXd(Eigen::VectorXd::Zero(model.dof())), model.neutralConfiguration()}) {
    forwardKinematics(model, data, q);
    updateShapes(model, data);
    for (const auto& [i, j] : model.body.self_pairs) {
      ASSERT_LT(i, j);
      const BodyShape& a = model.body.shapes[i];
      const BodyShape& b = model.body.shapes[j];
      EXPECT_NE(a.link, b.link);
      EXPECT_NE(model.links[a.link].parent, b.link) << a.link_name << " / " << b.link_name;
      EXPECT_NE(model.links[b.link].parent, a.link) << a.link_name << " / " << b.link_name;
      EXPECT_GT(test::shapeDistance(a.shape, data.X_WS[i], b.shape, data.X_WS[j]), 0.0)
          << a.link_name << " / " << b.link_name << " touch";
    }
  }
  // The pairs the planner cares about are in: hand vs thigh, forearm vs trunk.
  const auto has_pair = [&](const std::string& la, const std::vector<std::string>& lb) {
    for (const auto& [i, j] : model.body.self_pairs) {
      for (const auto& other : lb) {
        const std::string &x = model.body.shapes[i].link_name, &y = model.body.shapes[j].link_name;
        if ((x == la && y == other) || (y == la && x == other)) return true;
      }
    }
    return false;
  };
  for (const std::string side : {"Right", "Left"}) {
    EXPECT_TRUE(has_pair(side + "Hand", {"RightThigh", "LeftThigh"})) << side;
    EXPECT_TRUE(has_pair(side + "Forearm", {"Pelvis", "Abdomen", "Thorax"})) << side;
    EXPECT_TRUE(has_pair(side + "Hand", {"Head"})) << side;
  }
  EXPECT_TRUE(has_pair("RightHand", {"LeftHand"}));
}

TEST_P(DefaultModel, HandAndArmShapes) {
  for (Side side : {Side::kRight, Side::kLeft}) {
    const HandInfo& h = m().hand(side);
    const std::string prefix = side == Side::kRight ? "Right" : "Left";
    EXPECT_EQ(m().frames[h.end_effector].name, prefix + "MiddleTip");
    EXPECT_EQ(m().frames[h.index_tip].name, prefix + "IndexTip");
    EXPECT_EQ(m().frames[h.ring_tip].name, prefix + "RingTip");
    EXPECT_EQ(m().links[h.shoulder_root].joint_name, "Joint" + prefix + "ClavicleElevation");
    ASSERT_FALSE(h.hand_shapes.empty());
    ASSERT_FALSE(h.arm_shapes.empty());
    std::set<std::string> arm_links;
    for (int s : h.hand_shapes) EXPECT_EQ(m().body.shapes[s].link_name, prefix + "Hand");
    for (int s : h.arm_shapes) {
      const int link = m().body.shapes[s].link;
      EXPECT_TRUE(m().isAncestor(h.shoulder_root, link));
      EXPECT_FALSE(m().isAncestor(h.wrist_rotation, link) && link != h.wrist_rotation);
      arm_links.insert(m().body.shapes[s].link_name);
    }
    EXPECT_EQ(arm_links, (std::set<std::string>{prefix + "Clavicle", prefix + "UpperArm", prefix + "Forearm"}));
    EXPECT_GT(h.hand_thickness_mm, h.finger_thickness_mm);
  }
}

TEST_P(DefaultModel, FingertipFramesLieOnTheHandSurface) {
  KinematicsData data(m());
  forwardKinematics(m(), data, Eigen::VectorXd::Zero(m().dof()));
  updateFrames(m(), data);
  updateShapes(m(), data);
  for (Side side : {Side::kRight, Side::kLeft}) {
    const HandInfo& h = m().hand(side);
    for (int f : {h.end_effector, h.index_tip, h.ring_tip}) {
      double nearest = 1e9;
      for (int s : h.hand_shapes) {
        nearest = std::min(
            nearest, test::pointShapeDistance(data.X_WF[f].translation(), m().body.shapes[s].shape, data.X_WS[s]));
      }
      EXPECT_NEAR(nearest, 0.0, 1e-9) << m().frames[f].name;
    }
    // The middle finger reaches farthest.
    const double z_middle = data.X_WF[h.end_effector].translation().z();
    EXPECT_LT(z_middle, data.X_WF[h.index_tip].translation().z());
    EXPECT_LT(z_middle, data.X_WF[h.ring_tip].translation().z());
  }
}

TEST_P(DefaultModel, SolesUnderTheAnklesOnTheFloor) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m().dof());
  for (const std::string side : {"Right", "Left"}) {
    const Eigen::Vector3d sole = test::framePosition(m(), q, side + "Sole");
    const Eigen::Vector3d ankle = test::jointPosition(m(), q, side + "AnkleFlexion");
    EXPECT_NEAR(sole.z(), 0.0, 1e-9);
    EXPECT_NEAR(sole.x(), ankle.x(), 1e-9);
    EXPECT_NEAR(sole.y(), ankle.y(), 1e-9);
  }
  EXPECT_EQ(m().frames[m().right_foot.sole].name, "RightSole");
  EXPECT_EQ(m().frames[m().left_foot.sole].name, "LeftSole");
  // Feet together: the ankles closer than the hips.
  const double ankles =
      (test::jointPosition(m(), q, "RightAnkleFlexion") - test::jointPosition(m(), q, "LeftAnkleFlexion")).norm();
  const double hips =
      (test::jointPosition(m(), q, "RightHipFlexion") - test::jointPosition(m(), q, "LeftHipFlexion")).norm();
  EXPECT_LT(ankles, hips);
  // No body shape goes below the floor standing.
  KinematicsData data(m());
  forwardKinematics(m(), data, q);
  updateShapes(m(), data);
  for (std::size_t s = 0; s < m().body.shapes.size(); ++s) {
    const auto [a, b] = test::core(m().body.shapes[s].shape, data.X_WS[s]);
    EXPECT_GT(std::min(a.z(), b.z()) - m().body.shapes[s].shape.radius_mm, 0.0) << m().body.shapes[s].link_name;
  }
}

TEST(DefaultModelStature, OutsideTheRangeIsAnInputError) {
  for (double bad : {1399.0, 2101.0, 0.0, -1755.0, std::nan("")}) {
    EXPECT_THROW(buildDefaultManikin(bad), InputError) << bad;
  }
  EXPECT_NO_THROW(buildDefaultManikin(1400.0));
  EXPECT_NO_THROW(buildDefaultManikin(2100.0));
  try {
    buildDefaultManikin(2500.0);
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "manikin.stature");
    EXPECT_NE(std::string(e.what()).find("2500"), std::string::npos) << e.what();
  }
}

TEST(DefaultModelStature, LengthsScaleWithStature) {
  const auto small = buildDefaultManikin(1500.0);
  const auto tall = buildDefaultManikin(2000.0);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(small->dof());
  for (const char* frame : {"RightMiddleTip", "LeftIndexTip", "LeftSole"}) {
    const Eigen::Vector3d a = test::framePosition(*small, q, frame);
    const Eigen::Vector3d b = test::framePosition(*tall, q, frame);
    EXPECT_LT((a * (2000.0 / 1500.0) - b).norm(), 1e-9) << frame;
  }
}

INSTANTIATE_TEST_SUITE_P(Statures, DefaultModel, ::testing::Values(1400.0, 1600.0, 1755.0, 1870.0, 2100.0));

}  // namespace
}  // namespace narrowgap
