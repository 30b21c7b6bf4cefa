#include "narrowgap/conformance/ik_test_manikin.h"

#include <cmath>
#include <stdexcept>

#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/manikin/kinematics.h"

namespace narrowgap::conformance {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Builder {
  ManikinModel m;

  // Adds a link moved by a 1-DoF joint; returns its index.
  int joint(const std::string& name, int parent, JointType type, const Eigen::Vector3d& axis,
            const Eigen::Vector3d& origin_mm, double lower, double upper, double comfort, double mass_kg = 0.0,
            const Eigen::Vector3d& com_mm = Eigen::Vector3d::Zero(), double neutral = 0.0) {
    Link l;
    l.name = name;
    l.joint_name = "Joint" + name;
    l.parent = parent;
    l.type = type;
    l.X_PJ = Eigen::Isometry3d(Eigen::Translation3d(origin_mm));
    l.axis_J = axis.normalized();
    l.lower = lower;
    l.upper = upper;
    l.neutral = neutral;
    l.comfort_weight = comfort;
    l.mass_kg = mass_kg;
    l.com_L = com_mm;
    m.links.push_back(l);
    return m.dof() - 1;
  }
  int revolute(const std::string& name, int parent, const Eigen::Vector3d& axis, const Eigen::Vector3d& origin,
               double lower, double upper, double comfort, double mass = 0.0,
               const Eigen::Vector3d& com = Eigen::Vector3d::Zero(), double neutral = 0.0) {
    return joint(name, parent, JointType::kRevolute, axis, origin, lower, upper, comfort, mass, com, neutral);
  }
  int frame(const std::string& name, int link, const Eigen::Vector3d& p_L) {
    Frame f;
    f.name = name;
    f.link = link;
    f.X_LF = Eigen::Isometry3d(Eigen::Translation3d(p_L));
    m.frames.push_back(f);
    return static_cast<int>(m.frames.size()) - 1;
  }
  // A capsule along the link's z axis, centred at centre_L.
  int capsule(int link, const Eigen::Vector3d& centre_L, double radius, double length) {
    BodyShape s;
    s.link = link;
    s.link_name = m.links[link].name;
    s.shape = Shape::capsule(radius, length);
    s.X_LS = Eigen::Isometry3d(Eigen::Translation3d(centre_L));
    m.body.shapes.push_back(s);
    return static_cast<int>(m.body.shapes.size()) - 1;
  }
  int sphere(int link, const Eigen::Vector3d& centre_L, double radius) {
    BodyShape s;
    s.link = link;
    s.link_name = m.links[link].name;
    s.shape = Shape::sphere(radius);
    s.X_LS = Eigen::Isometry3d(Eigen::Translation3d(centre_L));
    m.body.shapes.push_back(s);
    return static_cast<int>(m.body.shapes.size()) - 1;
  }

  void leg(const std::string& side, double y, int pelvis) {
    // Mirror the abduction axis so positive abduction moves the foot outward.
    const double out = y < 0 ? -1.0 : 1.0;
    const int flex = revolute(side + "HipFlexion", pelvis, -Eigen::Vector3d::UnitY(), {0, y, 0}, -0.5, 2.0, 2.0);
    const int abd = revolute(side + "HipAbduction", flex, out * Eigen::Vector3d::UnitX(), {0, 0, 0}, -0.5, 0.8, 2.0);
    const int rot =
        revolute(side + "HipRotation", abd, Eigen::Vector3d::UnitZ(), {0, 0, 0}, -0.7, 0.7, 2.0, 10.0, {0, 0, -190});
    const int knee =
        revolute(side + "Knee", rot, Eigen::Vector3d::UnitY(), {0, 0, -430}, 0.0, 2.4, 2.0, 3.4, {0, 0, -180});
    const int ankle = revolute(side + "AnkleFlexion", knee, Eigen::Vector3d::UnitY(), {0, 0, -420}, -0.8, 0.4, 2.0);
    const int foot = revolute(side + "AnkleInversion", ankle, Eigen::Vector3d::UnitX(), {0, 0, 0}, -0.4, 0.4, 2.0, 1.0,
                              {40, 0, -50});
    capsule(rot, {0, 0, -215}, 60.0, 310.0);
    capsule(knee, {0, 0, -210}, 45.0, 330.0);
    BodyShape& toe = m.body.shapes[capsule(foot, {40, 0, -50}, 30.0, 160.0)];
    toe.X_LS.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const int sole = frame(side + "Sole", foot, {0, 0, -80});
    (y < 0 ? m.right_foot : m.left_foot).sole = sole;
  }

  void arm(const std::string& side, double y, int thorax) {
    const double out = y < 0 ? -1.0 : 1.0;
    HandInfo& hand = y < 0 ? m.right_hand : m.left_hand;
    const int elev = revolute(side + "ClavicleElevation", thorax, -out * Eigen::Vector3d::UnitX(), {0, 20 * out, 200},
                              -0.2, 0.4, 4.0);
    const int prot = revolute(side + "ClavicleProtraction", elev, out * Eigen::Vector3d::UnitZ(), {0, 0, 0}, -0.3, 0.3,
                              4.0, 0.2, {0, 80 * out, 0});
    const int flex =
        revolute(side + "ShoulderFlexion", prot, -Eigen::Vector3d::UnitY(), {0, 160 * out, 0}, -1.0, 3.1, 0.5);
    const int abd =
        revolute(side + "ShoulderAbduction", flex, out * Eigen::Vector3d::UnitX(), {0, 0, 0}, -0.5, 3.1, 0.5);
    const int rot = revolute(side + "ShoulderRotation", abd, Eigen::Vector3d::UnitZ(), {0, 0, 0}, -1.2, 1.5, 0.5, 2.1,
                             {0, 0, -130});
    const int elbow =
        revolute(side + "Elbow", rot, -Eigen::Vector3d::UnitY(), {0, 0, -280}, 0.0, 2.6, 0.5, 0.7, {0, 0, -60}, 0.1);
    const int wrist_rot = revolute(side + "WristRotation", elbow, Eigen::Vector3d::UnitZ(), {0, 0, -130}, -kPi / 2,
                                   kPi / 2, 1.0, 0.6, {0, 0, -40});
    const int wflex =
        revolute(side + "WristFlexion", wrist_rot, out * Eigen::Vector3d::UnitY(), {0, 0, -140}, -1.2, 1.4, 1.0);
    const int wdev = revolute(side + "WristDeviation", wflex, Eigen::Vector3d::UnitX(), {0, 0, 0}, -0.35, 0.5, 1.0, 0.5,
                              {0, 0, -80});
    hand.shoulder_root = elev;
    hand.wrist_rotation = wrist_rot;
    hand.end_effector = frame(side + "MiddleTip", wdev, {0, 0, -190});
    hand.index_tip = frame(side + "IndexTip", wdev, {22, 0, -182});
    hand.ring_tip = frame(side + "RingTip", wdev, {-20, 0, -184});
    hand.arm_shapes = {capsule(rot, {0, 0, -140}, 45.0, 190.0), capsule(elbow, {0, 0, -70}, 38.0, 100.0),
                       capsule(wrist_rot, {0, 0, -70}, 32.0, 110.0)};
    // Palm and fingers: capsules across the hand breadth (x), flat in y.
    std::vector<int> hand_shapes;
    for (double x : {-27.0, 0.0, 27.0}) {
      const int palm = capsule(wdev, {x, 0, -55}, 16.0, 60.0);
      const int finger = capsule(wdev, {x, 0, -145}, 9.0, 70.0);
      hand_shapes.push_back(palm);
      hand_shapes.push_back(finger);
    }
    hand.hand_shapes = hand_shapes;
    hand.hand_thickness_mm = 32.0;
    hand.finger_thickness_mm = 18.0;
  }

  // Pairs of shapes on different, non-adjacent links that are apart (5 mm or
  // more) at q = 0.
  void selfPairs() {
    KinematicsData data(m);
    forwardKinematics(m, data, Eigen::VectorXd::Zero(m.dof()));
    updateShapes(m, data);
    const auto near = [&](int a, int b) { return a == b || m.links[a].parent == b || m.links[b].parent == a; };
    for (int a = 0; a < static_cast<int>(m.body.shapes.size()); ++a) {
      for (int b = a + 1; b < static_cast<int>(m.body.shapes.size()); ++b) {
        if (near(m.body.shapes[a].link, m.body.shapes[b].link)) continue;
        const ShapeDistance d =
            sweptSphereDistance(m.body.shapes[a].shape, data.X_WS[a], m.body.shapes[b].shape, data.X_WS[b]);
        if (d.distance_mm >= 5.0) m.body.self_pairs.emplace_back(a, b);
      }
    }
  }
};

}  // namespace

std::shared_ptr<const ManikinModel> buildIkTestManikin() {
  Builder b;
  b.m.name = "ik_test_manikin";
  b.m.stature_mm = 1750.0;
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const int tx =
      b.joint("RootTranslationX", -1, JointType::kPrismatic, Eigen::Vector3d::UnitX(), {0, 0, 930}, -5000, 5000, 1e-6);
  const int ty = b.joint("RootTranslationY", tx, JointType::kPrismatic, Eigen::Vector3d::UnitY(), o, -5000, 5000, 1e-6);
  const int tz = b.joint("RootTranslationZ", ty, JointType::kPrismatic, Eigen::Vector3d::UnitZ(), o, -900, 1000, 1e-6);
  const int rz = b.revolute("RootRotationZ", tz, Eigen::Vector3d::UnitZ(), o, -kPi, kPi, 0.2);
  const int ry = b.revolute("RootRotationY", rz, Eigen::Vector3d::UnitY(), o, -1.5, 1.5, 0.2);
  const int pelvis = b.revolute("RootRotationX", ry, Eigen::Vector3d::UnitX(), o, -1.5, 1.5, 0.2, 11.0, {0, 0, 30});
  b.capsule(pelvis, {0, 0, 40}, 100.0, 120.0);
  b.leg("Right", -90.0, pelvis);
  b.leg("Left", 90.0, pelvis);
  const int lf = b.revolute("LumbarFlexion", pelvis, Eigen::Vector3d::UnitY(), {0, 0, 100}, -0.5, 1.0, 5.0);
  const int ll = b.revolute("LumbarLateral", lf, Eigen::Vector3d::UnitX(), o, -0.5, 0.5, 5.0);
  const int lr = b.revolute("LumbarRotation", ll, Eigen::Vector3d::UnitZ(), o, -0.6, 0.6, 5.0, 12.0, {0, 0, 120});
  const int tf = b.revolute("ThoracicFlexion", lr, Eigen::Vector3d::UnitY(), {0, 0, 250}, -0.3, 0.6, 5.0);
  const int tl = b.revolute("ThoracicLateral", tf, Eigen::Vector3d::UnitX(), o, -0.4, 0.4, 5.0);
  const int thorax = b.revolute("ThoracicRotation", tl, Eigen::Vector3d::UnitZ(), o, -0.6, 0.6, 5.0, 22.0, {0, 0, 120});
  b.capsule(lr, {0, 0, 120}, 110.0, 60.0);
  BodyShape& chest = b.m.body.shapes[b.capsule(thorax, {0, 0, 110}, 120.0, 120.0)];
  chest.X_LS.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const int neck =
      b.revolute("NeckFlexion", thorax, Eigen::Vector3d::UnitY(), {0, 0, 250}, -0.6, 0.8, 3.0, 5.0, {0, 0, 120});
  b.sphere(neck, {10, 0, 130}, 95.0);
  b.arm("Right", -1.0, thorax);
  b.arm("Left", 1.0, thorax);
  b.selfPairs();
  std::string why;
  if (!b.m.isValid(&why)) throw std::logic_error("buildIkTestManikin: " + why);
  return std::make_shared<const ManikinModel>(std::move(b.m));
}

}  // namespace narrowgap::conformance
