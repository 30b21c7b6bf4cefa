#include "test_manikin.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace narrowgap::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

class Builder {
 public:
  explicit Builder(ManikinModel& model) : m_(model) {}

  int joint(const std::string& name, int parent, JointType type, const Eigen::Vector3d& axis,
            const Eigen::Vector3d& offset_mm, double lower, double upper, double neutral, double weight,
            double mass_kg = 0.0, const Eigen::Vector3d& com_L = Eigen::Vector3d::Zero()) {
    Link l;
    l.name = name;
    l.joint_name = "Joint" + name;
    l.parent = parent;
    l.type = type;
    l.X_PJ = Eigen::Isometry3d::Identity();
    l.X_PJ.translation() = offset_mm;
    l.axis_J = axis.normalized();
    l.lower = lower;
    l.upper = upper;
    l.neutral = neutral;
    l.comfort_weight = weight;
    l.mass_kg = mass_kg;
    l.com_L = com_L;
    m_.links.push_back(l);
    return static_cast<int>(m_.links.size()) - 1;
  }
  int rev(const std::string& name, int parent, const Eigen::Vector3d& axis, const Eigen::Vector3d& offset, double lower,
          double upper, double neutral = 0.0, double weight = 1.0, double mass = 0.0,
          const Eigen::Vector3d& com = Eigen::Vector3d::Zero()) {
    return joint(name, parent, JointType::kRevolute, axis, offset, lower, upper, neutral, weight, mass, com);
  }
  int frame(const std::string& name, int link, const Eigen::Vector3d& p_L) {
    Frame f;
    f.name = name;
    f.link = link;
    f.X_LF.translation() = p_L;
    m_.frames.push_back(f);
    return static_cast<int>(m_.frames.size()) - 1;
  }
  // A capsule from the link origin to p_L (link frame), radius r.
  int capsule(int link, const Eigen::Vector3d& p_L, double radius_mm) {
    BodyShape s;
    s.link = link;
    s.link_name = m_.links[link].name;
    const double length = p_L.norm();
    s.shape = Shape::capsule(radius_mm, length);
    s.X_LS = Eigen::Isometry3d::Identity();
    s.X_LS.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p_L / length).toRotationMatrix();
    s.X_LS.translation() = 0.5 * p_L;
    m_.body.shapes.push_back(s);
    return static_cast<int>(m_.body.shapes.size()) - 1;
  }

 private:
  ManikinModel& m_;
};

struct Arm {
  int clavicle, wrist_rotation, hand;
  int upper_arm_shape, forearm_shape, hand_shape;
  int tip, index_tip, ring_tip;
};

Arm addArm(Builder& b, int thorax, double side) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const std::string s = side < 0 ? "Right" : "Left";
  Arm a;
  a.clavicle = b.rev(s + "Clavicle", thorax, X, {0, side * 30, 200}, -0.3, 0.3, 0.0, 3.0, 1.0, {0, side * 70, 0});
  const int c2 = b.rev(s + "ClavicleElevation", a.clavicle, Y, {0, 0, 0}, -0.3, 0.3, 0.0, 3.0);
  const int sh1 = b.rev(s + "ShoulderFlexion", c2, Y, {0, side * 150, 0}, -1.0, 3.0, 0.0, 1.0);
  const int sh2 =
      b.rev(s + "ShoulderAbduction", sh1, X, {0, 0, 0}, side < 0 ? -2.5 : -0.3, side < 0 ? 0.3 : 2.5, side * 0.1, 1.0);
  const int upper = b.rev(s + "UpperArm", sh2, Z, {0, 0, 0}, -1.2, 1.2, 0.0, 1.0, 2.0, {0, 0, -140});
  const int fore = b.rev(s + "Forearm", upper, Y, {0, 0, -280}, -2.6, 0.0, -0.3, 1.0, 1.5, {0, 0, -130});
  a.wrist_rotation = b.rev(s + "WristRotation", fore, Z, {0, 0, -120}, -kPi / 2, kPi / 2, 0.0, 0.5);
  const int w1 = b.rev(s + "WristFlexion", a.wrist_rotation, Y, {0, 0, -150}, -1.2, 1.2, 0.0, 1.0);
  a.hand = b.rev(s + "Hand", w1, X, {0, 0, 0}, -0.4, 0.5, 0.0, 1.0, 0.5, {0, 0, -80});
  a.upper_arm_shape = b.capsule(upper, {0, 0, -280}, 45);
  a.forearm_shape = b.capsule(fore, {0, 0, -270}, 35);
  a.hand_shape = b.capsule(a.hand, {0, 0, -150}, 20);
  a.tip = b.frame(s + "MiddleTip", a.hand, {0, 0, -190});
  a.index_tip = b.frame(s + "IndexTip", a.hand, {20, 0, -180});
  a.ring_tip = b.frame(s + "RingTip", a.hand, {-18, 0, -175});
  return a;
}

struct Leg {
  int thigh, shank, foot, sole;
  int thigh_shape, shank_shape;
};

Leg addLeg(Builder& b, int pelvis, double side) {
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const std::string s = side < 0 ? "Right" : "Left";
  Leg l;
  const int h1 = b.rev(s + "HipFlexion", pelvis, Y, {0, side * 90, -50}, -2.0, 0.5, 0.0, 2.0);
  const int h2 = b.rev(s + "HipAbduction", h1, X, {0, 0, 0}, -0.6, 0.6, 0.0, 2.0);
  l.thigh = b.rev(s + "Thigh", h2, Z, {0, 0, 0}, -0.7, 0.7, 0.0, 2.0, 8.0, {0, 0, -180});
  l.shank = b.rev(s + "Shank", l.thigh, Y, {0, 0, -430}, 0.0, 2.4, 0.05, 2.0, 4.0, {0, 0, -180});
  const int a1 = b.rev(s + "AnkleFlexion", l.shank, Y, {0, 0, -420}, -0.7, 0.5, 0.0, 2.0);
  l.foot = b.rev(s + "Foot", a1, X, {0, 0, 0}, -0.4, 0.4, 0.0, 2.0, 1.0, {40, 0, -50});
  l.sole = b.frame(s + "Sole", l.foot, {0, 0, -80});
  l.thigh_shape = b.capsule(l.thigh, {0, 0, -430}, 70);
  l.shank_shape = b.capsule(l.shank, {0, 0, -420}, 50);
  return l;
}

}  // namespace

std::shared_ptr<const ManikinModel> buildTestManikin() {
  auto model = std::make_shared<ManikinModel>();
  model->name = "gradient-test";
  model->stature_mm = 1755.0;
  Builder b(*model);
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d O = Eigen::Vector3d::Zero();
  const int tx = b.joint("RootX", -1, JointType::kPrismatic, X, O, -5000, 5000, 0, 0);
  const int ty = b.joint("RootY", tx, JointType::kPrismatic, Y, O, -5000, 5000, 0, 0);
  const int tz = b.joint("RootZ", ty, JointType::kPrismatic, Z, O, -500, 3000, 0, 0);
  const int rz = b.rev("RootYaw", tz, Z, O, -kPi, kPi, 0.0, 0.0);
  const int ry = b.rev("RootPitch", rz, Y, O, -kPi, kPi, 0.0, 0.0);
  const int pelvis = b.rev("Pelvis", ry, X, O, -kPi, kPi, 0.0, 0.0, 10.0, {0, 0, 50});
  const int l1 = b.rev("LumbarFlexion", pelvis, Y, {0, 0, 100}, -0.5, 1.0, 0.0, 4.0);
  const int l2 = b.rev("LumbarBend", l1, X, O, -0.4, 0.4, 0.0, 4.0);
  const int thorax = b.rev("Thorax", l2, Z, {0, 0, 250}, -0.6, 0.6, 0.0, 4.0, 30.0, {0, 0, 150});
  const int thorax_shape = b.capsule(thorax, {0, 0, 300}, 130);
  const Arm right = addArm(b, thorax, -1.0);
  const Arm left = addArm(b, thorax, 1.0);
  const Leg right_leg = addLeg(b, pelvis, -1.0);
  const Leg left_leg = addLeg(b, pelvis, 1.0);
  for (const Arm* a : {&right, &left}) {
    model->body.self_pairs.push_back({thorax_shape, a->forearm_shape});
    model->body.self_pairs.push_back({thorax_shape, a->hand_shape});
  }
  model->body.self_pairs.push_back({right.hand_shape, right_leg.thigh_shape});
  model->body.self_pairs.push_back({left.hand_shape, left_leg.thigh_shape});
  for (auto& p : model->body.self_pairs) {
    if (p.first > p.second) std::swap(p.first, p.second);
  }
  const auto hand = [&](const Arm& a) {
    HandInfo h;
    h.end_effector = a.tip;
    h.index_tip = a.index_tip;
    h.ring_tip = a.ring_tip;
    h.wrist_rotation = a.wrist_rotation;
    h.shoulder_root = a.clavicle;
    h.hand_shapes = {a.hand_shape};
    h.arm_shapes = {a.upper_arm_shape, a.forearm_shape};
    h.hand_thickness_mm = 32.9;
    h.finger_thickness_mm = 20.1;
    return h;
  };
  model->right_hand = hand(right);
  model->left_hand = hand(left);
  model->right_foot.sole = right_leg.sole;
  model->left_foot.sole = left_leg.sole;
  std::string why;
  if (!model->isValid(&why)) throw std::logic_error("test manikin: " + why);
  return model;
}

Eigen::VectorXd testStandingConfiguration(const ManikinModel& model) {
  Eigen::VectorXd q = model.neutralConfiguration();
  // Pelvis height with straight legs, so both soles rest on the floor.
  q[model.linkIndex("RootZ")] = 50.0 + 430.0 + 420.0 + 80.0;
  for (const char* knee : {"RightShank", "LeftShank"}) q[model.linkIndex(knee)] = 0.0;
  return q;
}

std::vector<int> rightArmFreeJoints(const ManikinModel& model) {
  std::vector<int> free;
  const int wrist = model.right_hand.wrist_rotation;
  for (int j : model.chain(model.frames[model.right_hand.end_effector].link)) {
    if (j != wrist) free.push_back(j);
  }
  for (int j : model.chain(model.frames[model.right_foot.sole].link)) {
    if (std::find(free.begin(), free.end(), j) == free.end()) free.push_back(j);
  }
  return free;
}

}  // namespace narrowgap::testing
