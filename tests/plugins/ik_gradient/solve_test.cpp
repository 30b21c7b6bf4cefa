// The gradient IK solving reach problems on the test manikin: random
// FK-generated targets, warm-started traces, unreachable and malformed
// problems, limits and fixed joints.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gradient_ik.h"
#include "narrowgap/conformance/ik_cases.h"
#include "test_manikin.h"

namespace narrowgap::ik_gradient {
namespace {

using conformance::allTargetsMet;
using conformance::kinematicsAt;
using conformance::measureTarget;
using conformance::othersUnchanged;
using conformance::withinLimits;

class GradientIkSolve : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::buildTestManikin();
    home_ = testing::testStandingConfiguration(*model_);
    free_ = testing::rightArmFreeJoints(*model_);
    solver_ = std::make_unique<GradientIk>(model_, Options{});
  }

  // The right hand moved by offset from where it is at home, the sole locked.
  IkProblem reachFromHome(const Eigen::Vector3d& offset_W, FrameTarget::Orientation orientation) const {
    IkProblem p = conformance::reachProblem(*model_, kinematicsAt(*model_, home_), Side::kRight, orientation, free_);
    p.targets[0].p_W += offset_W;
    return p;
  }

  std::shared_ptr<const ManikinModel> model_;
  Eigen::VectorXd home_;
  std::vector<int> free_;
  std::unique_ptr<GradientIk> solver_;
};

TEST_F(GradientIkSolve, RandomTargetsAreMetFromANearbyWarmStart) {
  std::mt19937 rng(21);
  int converged = 0;
  const int cases = 100;
  for (int i = 0; i < cases; ++i) {
    const auto orientation = i % 2 ? FrameTarget::Orientation::kFull : FrameTarget::Orientation::kNone;
    const Eigen::VectorXd q_goal = conformance::randomConfiguration(*model_, home_, free_, rng, 300.0);
    const IkProblem p =
        conformance::reachProblem(*model_, kinematicsAt(*model_, q_goal), Side::kRight, orientation, free_);
    Eigen::VectorXd q = conformance::perturbed(*model_, q_goal, free_, rng, 0.2, 20.0);
    const Eigen::VectorXd q_in = q;
    const IkResult r = solver_->solve(p, q);
    EXPECT_TRUE(withinLimits(*model_, q)) << "case " << i;
    EXPECT_TRUE(othersUnchanged(q_in, q, free_)) << "case " << i;
    ASSERT_EQ(r.targets_met.size(), 2u);
    if (!r.converged()) continue;
    EXPECT_TRUE(allTargetsMet(*model_, q, p)) << "case " << i << " reports converged";
    EXPECT_TRUE(r.targets_met[0] && r.targets_met[1]);
    ++converged;
  }
  EXPECT_GE(converged, 99) << "of " << cases;
}

TEST_F(GradientIkSolve, ColdReachesFromHomeConvergeAndKeepTheFoot) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> fx(100.0, 350.0), fy(-150.0, 100.0), fz(0.0, 300.0);
  const KinematicsData home = kinematicsAt(*model_, home_);
  const Eigen::Vector3d p_sole = home.X_WF[model_->right_foot.sole].translation();
  for (int i = 0; i < 30; ++i) {
    const IkProblem p = reachFromHome({fx(rng), fy(rng), fz(rng)}, FrameTarget::Orientation::kNone);
    Eigen::VectorXd q = home_;
    const IkResult r = solver_->solve(p, q);
    ASSERT_TRUE(r.converged()) << "case " << i << ": " << ikStatusName(r.status) << " " << r.message;
    const KinematicsData done = kinematicsAt(*model_, q);
    EXPECT_LE((done.X_WF[model_->right_foot.sole].translation() - p_sole).norm(), p.position_tolerance_mm + 1e-9);
    EXPECT_LE(measureTarget(*model_, q, p.targets[1]).orientation_rad, p.orientation_tolerance_rad + 1e-9);
    EXPECT_LE(measureTarget(*model_, q, p.targets[0]).position_mm, p.position_tolerance_mm + 1e-9);
    EXPECT_NEAR(r.position_error_mm,
                std::max(measureTarget(*model_, q, p.targets[0]).position_mm,
                         measureTarget(*model_, q, p.targets[1]).position_mm),
                1e-9);
  }
}

TEST_F(GradientIkSolve, WarmStartedMillimetreTraceTakesFewIterations) {
  for (const auto orientation : {FrameTarget::Orientation::kNone, FrameTarget::Orientation::kFull}) {
    IkProblem p = reachFromHome({250.0, -50.0, 200.0}, FrameTarget::Orientation::kNone);
    Eigen::VectorXd q = home_;
    ASSERT_TRUE(solver_->solve(p, q).converged());
    p.targets[0].orientation = orientation;
    p.targets[0].R_W = kinematicsAt(*model_, q).X_WF[p.targets[0].frame].linear();
    const Eigen::Vector3d start = p.targets[0].p_W;
    const Eigen::Vector3d step = Eigen::Vector3d(1.0, 0.4, -0.3).normalized();
    std::vector<double> iterations;
    for (int k = 1; k <= 100; ++k) {
      p.targets[0].p_W = start + k * step;
      const Eigen::VectorXd q_in = q;
      const IkResult r = solver_->solve(p, q);
      ASSERT_TRUE(r.converged()) << "step " << k << ": " << ikStatusName(r.status) << " " << r.message;
      EXPECT_TRUE(allTargetsMet(*model_, q, p)) << "step " << k;
      EXPECT_TRUE(othersUnchanged(q_in, q, free_));
      EXPECT_LE(r.iterations, 8) << "step " << k;
      iterations.push_back(r.iterations);
    }
    EXPECT_LE(conformance::median(iterations), 3.0);
  }
}

TEST_F(GradientIkSolve, UnreachableTargetIsAStatusAndLimitsHold) {
  IkProblem p = reachFromHome(Eigen::Vector3d::Zero(), FrameTarget::Orientation::kNone);
  p.targets[0].p_W = p.targets[1].p_W + Eigen::Vector3d(0.0, 0.0, 3000.0);
  Eigen::VectorXd q = home_;
  IkResult r;
  EXPECT_NO_THROW(r = solver_->solve(p, q));
  EXPECT_TRUE(r.status == IkStatus::kStalled || r.status == IkStatus::kMaxIterations) << ikStatusName(r.status);
  ASSERT_EQ(r.targets_met.size(), 2u);
  EXPECT_FALSE(r.targets_met[0]);
  EXPECT_GT(r.position_error_mm, p.position_tolerance_mm);
  EXPECT_NEAR(r.position_error_mm,
              std::max(measureTarget(*model_, q, p.targets[0]).position_mm,
                       measureTarget(*model_, q, p.targets[1]).position_mm),
              1e-6);
  EXPECT_TRUE(withinLimits(*model_, q));
  EXPECT_TRUE(othersUnchanged(home_, q, free_));
  // The hand got as high as it can: well above where it started.
  EXPECT_GT(kinematicsAt(*model_, q).X_WF[p.targets[0].frame].translation().z(),
            kinematicsAt(*model_, home_).X_WF[p.targets[0].frame].translation().z() + 500.0);
}

TEST_F(GradientIkSolve, IterationLimitIsReported) {
  IkProblem p = reachFromHome({300.0, 0.0, 300.0}, FrameTarget::Orientation::kFull);
  p.targets[0].R_W = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY()) * p.targets[0].R_W;
  p.max_iterations = 1;
  Eigen::VectorXd q = home_;
  const IkResult r = solver_->solve(p, q);
  EXPECT_EQ(r.status, IkStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_TRUE(withinLimits(*model_, q));
}

TEST_F(GradientIkSolve, OnlyFreeJointsMoveEvenWhenListedTwice) {
  // The arm alone, listed twice in reverse; the wrist rotation and everything else held.
  std::vector<int> arm;
  for (int j : model_->chain(model_->frames[model_->right_hand.end_effector].link)) {
    if (model_->isAncestor(model_->right_hand.shoulder_root, j) && j != model_->right_hand.wrist_rotation) {
      arm.push_back(j);
    }
  }
  std::vector<int> given(arm.rbegin(), arm.rend());
  given.insert(given.end(), arm.begin(), arm.end());
  std::mt19937 rng(23);
  for (int i = 0; i < 10; ++i) {
    Eigen::VectorXd base = home_;
    base[model_->right_hand.wrist_rotation] = std::nextafter(0.3, 1.0);
    const Eigen::VectorXd q_goal = conformance::randomConfiguration(*model_, base, arm, rng, 0.0);
    IkProblem p = conformance::reachProblem(*model_, kinematicsAt(*model_, q_goal), Side::kRight,
                                            FrameTarget::Orientation::kNone, given);
    p.targets.resize(1);
    Eigen::VectorXd q = conformance::perturbed(*model_, q_goal, arm, rng, 0.2, 0.0);
    const Eigen::VectorXd q_in = q;
    const IkResult r = solver_->solve(p, q);
    EXPECT_NE(r.status, IkStatus::kFailed) << r.message;
    EXPECT_TRUE(othersUnchanged(q_in, q, arm)) << "case " << i;
    EXPECT_TRUE(withinLimits(*model_, q)) << "case " << i;
  }
}

TEST_F(GradientIkSolve, WarmStartOutsideTheLimitsIsClampedForFreeJointsOnly) {
  IkProblem p = reachFromHome({150.0, 0.0, 100.0}, FrameTarget::Orientation::kNone);
  Eigen::VectorXd q = home_;
  const int elbow = model_->linkIndex("RightForearm");
  q[elbow] = model_->links[elbow].upper + 0.5;  // free: must come back within limits
  const int left_elbow = model_->linkIndex("LeftForearm");
  q[left_elbow] = model_->links[left_elbow].upper + 0.5;  // not free: kept as given
  const Eigen::VectorXd q_in = q;
  const IkResult r = solver_->solve(p, q);
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_LE(q[elbow], model_->links[elbow].upper);
  EXPECT_TRUE(othersUnchanged(q_in, q, free_));
}

TEST_F(GradientIkSolve, MalformedProblemsFailWithoutTouchingQ) {
  const IkProblem good = reachFromHome({100.0, 0.0, 100.0}, FrameTarget::Orientation::kNone);
  std::vector<IkProblem> bad(5, good);
  bad[0].targets[0].frame = static_cast<int>(model_->frames.size()) + 3;
  bad[1].free_joints.push_back(model_->dof());
  bad[2].targets[0].p_W.x() = std::nan("");
  bad[3].targets[0].orientation = FrameTarget::Orientation::kFull;
  bad[3].targets[0].R_W = 2.0 * Eigen::Matrix3d::Identity();
  bad[4].avoid_shapes = {-1};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    Eigen::VectorXd q = home_;
    const IkResult r = solver_->solve(bad[i], q);
    EXPECT_EQ(r.status, IkStatus::kFailed) << "case " << i;
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.targets_met.size(), bad[i].targets.size());
    EXPECT_TRUE(othersUnchanged(home_, q, {})) << "case " << i;
  }
  Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(solver_->solve(good, wrong_size).status, IkStatus::kFailed);
  EXPECT_EQ(wrong_size.size(), 3);
  // And the solver still works afterwards.
  Eigen::VectorXd q = home_;
  EXPECT_TRUE(solver_->solve(good, q).converged());
}

TEST_F(GradientIkSolve, NoFreeJointsOrNoTargets) {
  IkProblem p = reachFromHome(Eigen::Vector3d::Zero(), FrameTarget::Orientation::kNone);
  p.free_joints.clear();
  Eigen::VectorXd q = home_;
  EXPECT_TRUE(solver_->solve(p, q).converged()) << "targets already met";
  p.targets[0].p_W.x() += 50.0;
  const IkResult r = solver_->solve(p, q);
  EXPECT_EQ(r.status, IkStatus::kStalled);
  EXPECT_TRUE(othersUnchanged(home_, q, {}));

  // No targets: comfort alone pulls the free joints to neutral.
  IkProblem comfort;
  comfort.free_joints = free_;
  std::mt19937 rng(24);
  Eigen::VectorXd q2 = conformance::perturbed(*model_, home_, free_, rng, 0.3, 0.0);
  const IkResult rc = solver_->solve(comfort, q2);
  EXPECT_TRUE(rc.converged());
  EXPECT_LT(rc.objective, 1e-4);
}

TEST_F(GradientIkSolve, CloneSolvesLikeTheOriginal) {
  const IkProblem p = reachFromHome({200.0, 0.0, 150.0}, FrameTarget::Orientation::kFull);
  Eigen::VectorXd q1 = home_;
  solver_->solve(p, q1);
  const auto copy = solver_->clone();
  ASSERT_TRUE(copy);
  Eigen::VectorXd qa = home_, qb = home_;
  const IkResult ra = solver_->solve(p, qa);
  const IkResult rb = copy->solve(p, qb);
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_TRUE(othersUnchanged(qa, qb, {}));
}

TEST_F(GradientIkSolve, ComfortMovesTheFreeJointsTowardNeutral) {
  // Same target, far from neutral vs. the solution: the secondary objective
  // ends no higher than where a pure target solve would leave it.
  const IkProblem p = reachFromHome({200.0, -50.0, 150.0}, FrameTarget::Orientation::kNone);
  Options no_comfort;
  no_comfort.null_space_gain = 0.0;
  GradientIk plain(model_, no_comfort);
  std::mt19937 rng(25);
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd start = conformance::perturbed(*model_, home_, free_, rng, 0.3, 0.0);
    Eigen::VectorXd q_plain = start, q_comfort = start;
    const IkResult rp = plain.solve(p, q_plain);
    const IkResult rc = solver_->solve(p, q_comfort);
    ASSERT_TRUE(rp.converged() && rc.converged()) << i;
    EXPECT_LT(rc.objective, rp.objective) << "case " << i;
  }
}

}  // namespace
}  // namespace narrowgap::ik_gradient
