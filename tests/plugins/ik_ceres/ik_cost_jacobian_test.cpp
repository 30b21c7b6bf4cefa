// The analytic Jacobian of the ceres backend's cost against central finite
// differences, with every kind of residual row active.
#include <gtest/gtest.h>

#include <random>

#include "ik_cost.h"
#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/conformance/ik_test_manikin.h"

namespace narrowgap::ik_ceres {
namespace {

using conformance::AnalyticWorld;

struct JacobianCase {
  std::shared_ptr<const ManikinModel> model = conformance::buildIkTestManikin();
  IkProblem problem;
  std::unique_ptr<AnalyticWorld> world;
  Eigen::VectorXd q_warm;

  JacobianCase() {
    const ManikinModel& m = *model;
    q_warm = Eigen::VectorXd::Zero(m.dof());
    KinematicsData data(m);
    forwardKinematics(m, data, q_warm);
    updateFrames(m, data);
    updateShapes(m, data);
    const std::vector<int> free = conformance::stanceFreeJoints(m, Side::kRight);
    problem = conformance::reachProblem(m, data, Side::kRight, FrameTarget::Orientation::kFull, free);
    problem.targets[0].p_W += Eigen::Vector3d(30, -20, 40);
    problem.targets[0].R_W =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * problem.targets[0].R_W;
    problem.targets[1].R_W =
        Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, -1, 0.5).normalized()).toRotationMatrix() * problem.targets[1].R_W;
    problem.balance = true;
    problem.support_center_W = {150.0, 40.0};
    problem.support_radius_mm = 10.0;
    // A ball 8 mm beside the right forearm; the hand hangs about 14 mm from the thigh.
    const int forearm = m.right_hand.arm_shapes.back();
    const Eigen::Vector3d c = data.X_WS[forearm].translation();
    const double r = m.body.shapes[forearm].shape.radius_mm;
    const conformance::SphereObstacle ball{c + Eigen::Vector3d(0, -(r + 38), 0), 30.0};
    world = std::make_unique<AnalyticWorld>(std::shared_ptr<const BodyGeometry>(model, &model->body),
                                            std::vector<conformance::SphereObstacle>{ball});
    problem.world = world.get();
    problem.avoid_shapes = m.right_hand.arm_shapes;
    problem.avoid_shapes.insert(problem.avoid_shapes.end(), m.right_hand.hand_shapes.begin(),
                                m.right_hand.hand_shapes.end());
    problem.self_collision_avoidance = true;
  }
};

TEST(IkCostJacobian, MatchesCentralDifferences) {
  JacobianCase c;
  IkLayout layout;
  std::string why;
  ASSERT_TRUE(IkLayout::make(*c.model, c.problem, 1000, layout, &why)) << why;
  IkCost cost(*c.model, layout);
  IkWeights w;
  w.target_sqrt = 3.0;  // modest weights keep the rows of comparable size
  w.orientation_length_mm = 50.0;
  w.balance_sqrt = 2.0;
  w.repulsive_scale = 5.0;
  cost.setProblem(&c.problem, &c.q_warm, w);

  const int n = static_cast<int>(layout.free.size());
  const int m = layout.num_residuals;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-0.005, 0.005);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(n);
    for (int k = 0; k < n; ++k) x[k] = c.q_warm[layout.free[k]] + u(rng);
    std::vector<double> r(m), J(m * n);
    const double* params[] = {x.data()};
    double* jacs[] = {J.data()};
    ASSERT_TRUE(cost.Evaluate(params, r.data(), jacs));

    // Every kind of row must be active for the check to mean something.
    const auto any = [&](int from, int count) {
      for (int i = from; i < from + count; ++i) {
        if (r[i] != 0.0) return true;
      }
      return false;
    };
    EXPECT_TRUE(any(layout.balance_row, 1)) << "balance hinge inactive";
    EXPECT_TRUE(any(layout.obstacle_row, static_cast<int>(layout.avoid.size()))) << "no obstacle row active";
    EXPECT_TRUE(any(layout.self_row, layout.self_slots)) << "no self-collision row active";

    for (int k = 0; k < n; ++k) {
      const double h = c.model->links[layout.free[k]].type == JointType::kPrismatic ? 1e-4 : 1e-6;
      std::vector<double> xp = x, xm = x, rp(m), rm(m);
      xp[k] += h;
      xm[k] -= h;
      const double* pp[] = {xp.data()};
      const double* pm[] = {xm.data()};
      ASSERT_TRUE(cost.Evaluate(pp, rp.data(), nullptr));
      ASSERT_TRUE(cost.Evaluate(pm, rm.data(), nullptr));
      for (int i = 0; i < m; ++i) {
        const double fd = (rp[i] - rm[i]) / (2 * h);
        const double an = J[i * n + k];
        EXPECT_NEAR(an, fd, 1e-5 * (1.0 + std::abs(fd)))
            << "row " << i << ", free joint " << k << " (" << c.model->links[layout.free[k]].joint_name << ")";
      }
    }
  }
}

TEST(IkCostJacobian, ResidualsOnlyAndWithJacobianAgree) {
  JacobianCase c;
  IkLayout layout;
  ASSERT_TRUE(IkLayout::make(*c.model, c.problem, 8, layout, nullptr));
  IkCost cost(*c.model, layout);
  cost.setProblem(&c.problem, &c.q_warm, IkWeights());
  std::vector<double> x(layout.free.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = c.q_warm[layout.free[k]] + 0.01;
  std::vector<double> r1(layout.num_residuals), r2(layout.num_residuals), J(layout.num_residuals * x.size());
  const double* p[] = {x.data()};
  double* jacs[] = {J.data()};
  ASSERT_TRUE(cost.Evaluate(p, r1.data(), nullptr));
  ASSERT_TRUE(cost.Evaluate(p, r2.data(), jacs));  // from the cache
  EXPECT_EQ(r1, r2);
}

}  // namespace
}  // namespace narrowgap::ik_ceres
