// Cross-backend agreement: the `ceres` and `gradient` plugins, loaded by the
// framework's plugin host as a study loads them, given the same reach problems
// on the default manikin from the same warm starts, both meet the targets,
// and so end with the fingertip at the same pose, within the interface's
// tolerances. Their postures may differ (the body is redundant); the targets
// may not.
#include <gtest/gtest.h>

#include <random>

#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/plugin/registry.h"

namespace narrowgap {
namespace {

constexpr double kPositionTolMm = 0.1;                                 // IkProblem's default
constexpr double kOrientationTolRad = 0.1 * 3.14159265358979 / 180.0;  // IkProblem's default
constexpr int kCases = 40;

const PluginRegistry& registry() {
  static const PluginRegistry r = PluginRegistry::discoverDefault();
  return r;
}

struct Outcome {
  bool met = false;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
};

class IkAgreement : public ::testing::TestWithParam<FrameTarget::Orientation> {
 protected:
  void SetUp() override {
    model_ = buildDefaultManikin(1755.0);
    ceres_ = registry().createIk("ceres", IkSetup{model_}, {});
    gradient_ = registry().createIk("gradient", IkSetup{model_}, {});
  }

  Outcome solve(IkSolver& solver, const IkProblem& problem, Eigen::VectorXd q) const {
    Outcome out;
    solver.solve(problem, q);
    const conformance::MeasuredTarget e = conformance::measureTarget(*model_, q, problem.targets[0]);
    const bool oriented = problem.targets[0].orientation != FrameTarget::Orientation::kNone;
    out.met = e.position_mm <= kPositionTolMm && (!oriented || e.orientation_rad <= kOrientationTolRad) &&
              conformance::withinLimits(*model_, q);
    KinematicsData data(*model_);
    forwardKinematics(*model_, data, q);
    updateFrames(*model_, data);
    out.X_WF = data.X_WF[problem.targets[0].frame];
    return out;
  }

  std::shared_ptr<const ManikinModel> model_;
  std::unique_ptr<IkSolver> ceres_, gradient_;
};

TEST_P(IkAgreement, BothBackendsMeetTheSameTargets) {
  const ManikinModel& model = *model_;
  const std::vector<int> free = conformance::stanceFreeJoints(model, Side::kRight);
  const Eigen::VectorXd home = standingConfiguration(model, Eigen::Vector2d::Zero(), 0.0);
  std::mt19937 rng(20261213);
  int both = 0, ceres_met = 0, gradient_met = 0;
  for (int c = 0; c < kCases; ++c) {
    // A reachable goal near the standing posture, and a warm start near it.
    const Eigen::VectorXd goal = conformance::perturbed(model, home, free, rng, 0.5, 40.0);
    KinematicsData data(model);
    forwardKinematics(model, data, goal);
    updateFrames(model, data);
    const IkProblem problem = conformance::reachProblem(model, data, Side::kRight, GetParam(), free);
    const Eigen::VectorXd start = conformance::perturbed(model, goal, free, rng, 0.1, 10.0);

    const Outcome a = solve(*ceres_, problem, start);
    const Outcome b = solve(*gradient_, problem, start);
    ceres_met += a.met;
    gradient_met += b.met;
    if (!a.met || !b.met) continue;
    ++both;
    EXPECT_LE((a.X_WF.translation() - b.X_WF.translation()).norm(), 2.0 * kPositionTolMm) << "case " << c;
    if (GetParam() == FrameTarget::Orientation::kFull) {
      const double angle = Eigen::AngleAxisd(a.X_WF.linear().transpose() * b.X_WF.linear()).angle();
      EXPECT_LE(angle, 2.0 * kOrientationTolRad) << "case " << c;
    }
  }
  EXPECT_GE(ceres_met, kCases * 95 / 100);
  EXPECT_GE(gradient_met, kCases * 95 / 100);
  EXPECT_GE(both, kCases * 90 / 100);
}

INSTANTIATE_TEST_SUITE_P(Targets, IkAgreement,
                         ::testing::Values(FrameTarget::Orientation::kNone, FrameTarget::Orientation::kFull),
                         [](const ::testing::TestParamInfo<FrameTarget::Orientation>& info) {
                           return std::string(info.param == FrameTarget::Orientation::kFull ? "FullPose" : "Position");
                         });

}  // namespace
}  // namespace narrowgap
