// Tests of the `ceres` backend beyond the conformance suite: options, clones,
// problem reuse, the final stage, status values.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "ceres_ik.h"
#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/conformance/ik_test_manikin.h"

namespace narrowgap::ik_ceres {
namespace {

IkSetup smallSetup() {
  IkSetup s;
  s.model = conformance::buildIkTestManikin();
  return s;
}

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// The right hand moved by offset from q = 0, the right sole locked.
IkProblem reach(const ManikinModel& m, const Eigen::Vector3d& offset) {
  KinematicsData d(m);
  forwardKinematics(m, d, Eigen::VectorXd::Zero(m.dof()));
  updateFrames(m, d);
  IkProblem p = conformance::reachProblem(m, d, Side::kRight, FrameTarget::Orientation::kNone,
                                          conformance::stanceFreeJoints(m, Side::kRight));
  p.targets[0].p_W += offset;
  return p;
}

// The right arm alone reaching, no foot target: another layout.
IkProblem armReach(const ManikinModel& m, const Eigen::Vector3d& offset) {
  IkProblem p = reach(m, offset);
  p.targets.resize(1);
  p.free_joints.clear();
  for (int j : m.chain(m.frames[m.right_hand.end_effector].link)) {
    if (m.isAncestor(m.right_hand.shoulder_root, j)) p.free_joints.push_back(j);
  }
  return p;
}

TEST(CeresIkOptions, UnknownOptionIsRejectedWithItsKeyAndPlace) {
  PluginOptions o;
  o.set("max_iteration", "5", {"study.yaml", 12});
  try {
    CeresIk solver(smallSetup(), o);
    FAIL() << "an unknown option was accepted";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.key(), "max_iteration");
    EXPECT_EQ(e.where(), "study.yaml:12");
    EXPECT_NE(std::string(e.what()).find("max_iterations"), std::string::npos) << "the message lists known keys";
  }
}

TEST(CeresIkOptions, BadValuesAreRejected) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"max_iterations", "-3"},          {"max_iterations", "ten"},  {"target_weight", "0"},
      {"linear_solver", "sparse_schur"}, {"final_stage_scale", "2"}, {"self_collision_slots", "1.5"}};
  for (const auto& [key, value] : bad) {
    PluginOptions o;
    o.set(key, value);
    EXPECT_THROW(CeresIk(smallSetup(), o), OptionsError) << key << " = " << value;
  }
}

TEST(CeresIkOptions, KnownOptionsAreRead) {
  PluginOptions o;
  o.set("max_iterations", "7");
  o.set("target_weight", "2500");
  o.set("linear_solver", "dense_qr");
  o.set("self_collision_slots", "3");
  const CeresIk solver(smallSetup(), o);
  EXPECT_EQ(solver.options().max_iterations, 7);
  EXPECT_EQ(solver.options().target_weight, 2500.0);
  EXPECT_EQ(solver.options().linear_solver, "dense_qr");
  EXPECT_EQ(solver.options().self_collision_slots, 3);
}

TEST(CeresIk, DenseQrSolvesToo) {
  PluginOptions o;
  o.set("linear_solver", "dense_qr");
  CeresIk solver(smallSetup(), o);
  const IkSetup setup = smallSetup();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(setup.model->dof());
  EXPECT_TRUE(solver.solve(reach(*setup.model, {200, 0, 150}), q).converged());
}

TEST(CeresIk, NullModelIsRefused) { EXPECT_THROW(CeresIk(IkSetup{}, PluginOptions{}), std::invalid_argument); }

TEST(CeresIk, CloneIsIndependentOfTheOriginal) {
  const IkSetup setup = smallSetup();
  const ManikinModel& m = *setup.model;
  // The elbow bent a little: from a straight arm the arm-only reach is singular.
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dof());
  zero[m.jointIndex("JointRightElbow")] = 0.4;
  const IkProblem body = reach(m, {200, 0, 150});
  const IkProblem arm = armReach(m, {100, -50, 200});

  // What fresh instances answer.
  Eigen::VectorXd body_fresh = zero, arm_fresh = zero;
  CeresIk(setup, {}).solve(body, body_fresh);
  CeresIk(setup, {}).solve(arm, arm_fresh);

  auto original = std::make_unique<CeresIk>(setup, PluginOptions{});
  Eigen::VectorXd q = zero;
  original->solve(body, q);
  std::unique_ptr<IkSolver> copy = original->clone();
  // Interleave the two with different layouts, then drop the original.
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd qa = zero, qb = zero;
    copy->solve(arm, qa);
    original->solve(body, qb);
    EXPECT_TRUE(sameBits(qa, arm_fresh)) << "round " << i;
    EXPECT_TRUE(sameBits(qb, body_fresh)) << "round " << i;
  }
  original.reset();
  Eigen::VectorXd qa = zero;
  EXPECT_TRUE(copy->solve(arm, qa).converged());
  EXPECT_TRUE(sameBits(qa, arm_fresh));
}

TEST(CeresIk, ReusedProblemAnswersLikeAFreshOne) {
  const IkSetup setup = smallSetup();
  const ManikinModel& m = *setup.model;
  CeresIk reused(setup, {});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  IkProblem p = reach(m, {200, -40, 150});
  ASSERT_TRUE(reused.solve(p, q).converged());
  for (int k = 1; k <= 20; ++k) {
    p.targets[0].p_W += Eigen::Vector3d(1.0, 0.0, 0.0);
    Eigen::VectorXd q_fresh = q;
    CeresIk(setup, {}).solve(p, q_fresh);
    reused.solve(p, q);
    EXPECT_TRUE(sameBits(q, q_fresh)) << "step " << k;
  }
}

TEST(CeresIk, NonFiniteWarmStartFailsAndLeavesQ) {
  const IkSetup setup = smallSetup();
  CeresIk solver(setup, {});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(setup.model->dof());
  q[3] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd q_in = q;
  const IkResult r = solver.solve(reach(*setup.model, {100, 0, 100}), q);
  EXPECT_EQ(r.status, IkStatus::kFailed);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(sameBits(q, q_in));
}

TEST(CeresIk, FinalStageRemovesTheComfortBias) {
  const IkSetup setup = smallSetup();
  // A weak target weight lets comfort pull the hand off the target...
  PluginOptions weak;
  weak.set("target_weight", "1e-4");
  weak.set("final_stage_scale", "1");
  PluginOptions staged;
  staged.set("target_weight", "1e-4");
  const IkProblem p = reach(*setup.model, {300, 0, 300});
  Eigen::VectorXd q1 = Eigen::VectorXd::Zero(setup.model->dof()), q2 = q1;
  const IkResult single = CeresIk(setup, weak).solve(p, q1);
  EXPECT_FALSE(single.converged()) << "the test needs a biased single stage, got error " << single.position_error_mm;
  // ...which the final stage, with comfort scaled down, removes.
  const IkResult two = CeresIk(setup, staged).solve(p, q2);
  EXPECT_TRUE(two.converged()) << two.message << ", error " << two.position_error_mm << " mm";
  EXPECT_LT(two.position_error_mm, single.position_error_mm);
}

TEST(CeresIk, IterationBudgetIsReported) {
  const IkSetup setup = smallSetup();
  CeresIk solver(setup, {});
  IkProblem p = reach(*setup.model, {350, 0, 400});
  p.max_iterations = 1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(setup.model->dof());
  const IkResult r = solver.solve(p, q);
  EXPECT_EQ(r.status, IkStatus::kMaxIterations) << ikStatusName(r.status) << " " << r.message;
  EXPECT_LE(r.iterations, 1);
  EXPECT_TRUE(conformance::withinLimits(*setup.model, q));
}

TEST(CeresIk, SelfCollisionAvoidanceKeepsTheHandOffTheThigh) {
  const IkSetup setup = smallSetup();
  const ManikinModel& m = *setup.model;
  // The fingertip moved 8 mm toward the thigh: the palm then hangs about 6 mm off it.
  IkProblem p = reach(m, {0.0, 8.0, 0.0});
  conformance::AnalyticWorld world(std::shared_ptr<const BodyGeometry>(setup.model, &m.body), {});
  const auto nearest = [&](const Eigen::VectorXd& q) {
    KinematicsData d(m);
    forwardKinematics(m, d, q);
    updateShapes(m, d);
    world.setBodyPoses(d.X_WS);
    std::vector<ShapeDistance> pairs;
    world.selfDistances(std::numeric_limits<double>::infinity(), pairs);
    double best = std::numeric_limits<double>::infinity();
    for (const ShapeDistance& sd : pairs) best = std::min(best, sd.distance_mm);
    return best;
  };
  CeresIk solver(setup, {});
  Eigen::VectorXd q_off = Eigen::VectorXd::Zero(m.dof()), q_on = q_off;
  ASSERT_TRUE(solver.solve(p, q_off).converged());
  p.world = &world;
  p.self_collision_avoidance = true;
  const IkResult r = solver.solve(p, q_on);
  EXPECT_TRUE(r.converged()) << r.message;
  const double off = nearest(q_off), on = nearest(q_on);
  ASSERT_LT(off, p.repulsive.d_star_mm) << "the test needs a pair within the potential's reach";
  EXPECT_GT(on, off + 1.0) << "off " << off << " mm, on " << on << " mm";
}

TEST(CeresIk, CapabilitiesAreAllOn) {
  const IkCapabilities c = CeresIk(smallSetup(), {}).capabilities();
  EXPECT_TRUE(c.orientation_targets && c.vertical_axis_free && c.balance && c.obstacle_avoidance &&
              c.self_collision_avoidance);
}

}  // namespace
}  // namespace narrowgap::ik_ceres
