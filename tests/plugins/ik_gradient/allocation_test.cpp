// A warm-started solve allocates nothing in its loop: counted by wrapping
// malloc in this test program (glibc; skipped under the sanitizers, which
// own malloc). The solve may allocate its IkResult (targets_met), nothing that
// grows with the iterations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "gradient_ik.h"
#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/conformance/ik_cases.h"
#include "test_manikin.h"

#if defined(__SANITIZE_ADDRESS__)
#define NARROWGAP_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NARROWGAP_COUNT_MALLOC 0
#endif
#endif
#ifndef NARROWGAP_COUNT_MALLOC
#define NARROWGAP_COUNT_MALLOC 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

#if NARROWGAP_COUNT_MALLOC
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace narrowgap::ik_gradient {
namespace {

long allocationsDuring(const std::function<void()>& work) {
  g_allocations = 0;
  g_counting = true;
  work();
  g_counting = false;
  return g_allocations.load();
}

TEST(GradientIkAllocations, TraceSolvesDoNotAllocateInTheLoop) {
  if (!NARROWGAP_COUNT_MALLOC) GTEST_SKIP() << "malloc belongs to the sanitizer";
  const auto model = testing::buildTestManikin();
  const Eigen::VectorXd home = testing::testStandingConfiguration(*model);
  const auto free = testing::rightArmFreeJoints(*model);
  GradientIk solver(model, Options{});
  const auto body = std::shared_ptr<const BodyGeometry>(model, &model->body);
  const auto data = conformance::kinematicsAt(*model, home);
  conformance::AnalyticWorld world(
      body, {{data.X_WF[model->right_hand.end_effector].translation() + Eigen::Vector3d(260, 30, 240), 20.0}});
  IkProblem p = conformance::reachProblem(*model, data, Side::kRight, FrameTarget::Orientation::kFull, free);
  p.targets[0].p_W += Eigen::Vector3d(200.0, 0.0, 200.0);
  p.targets[0].orientation = FrameTarget::Orientation::kNone;
  p.world = &world;
  p.avoid_shapes = model->right_hand.hand_shapes;
  p.avoid_shapes.insert(p.avoid_shapes.end(), model->right_hand.arm_shapes.begin(), model->right_hand.arm_shapes.end());
  p.self_collision_avoidance = true;
  p.balance = true;
  p.support_center_W = data.X_WF[model->right_foot.sole].translation().head<2>();
  Eigen::VectorXd q = home;
  ASSERT_TRUE(solver.solve(p, q).converged());  // sizes the workspace

  int iterations = 0;
  const Eigen::Vector3d start = p.targets[0].p_W;
  const long during = allocationsDuring([&] {
    for (int k = 1; k <= 50; ++k) {
      p.targets[0].p_W = start + Eigen::Vector3d(0.6, 0.6, 0.5) * k;
      const IkResult r = solver.solve(p, q);
      iterations += r.iterations;
    }
  });
  EXPECT_GT(iterations, 50);
  // One vector<bool> per result at most.
  EXPECT_LE(during, 50) << "over " << iterations << " iterations";
}

}  // namespace
}  // namespace narrowgap::ik_gradient
