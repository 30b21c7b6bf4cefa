// Cost of one warm-started IK solve along a 1 mm trace, the common case of
// the insertion planner, for the `ceres` and `gradient` plugins side by side: the right hand's end effector (position,
// or full pose) and the locked right sole, with root + stance leg + spine + right arm free, on every reference manikin
// of the IK conformance suite. The plugin is loaded from its library file (each built in this tree). Collision
// avoidance: off; Eq. 3 over the arm and hand shapes through the suite's closed-form world; the same through the fcl
// plugin when the plugin host finds it. Counters: median and 90th percentile microseconds per solve, mean iterations
// per solve. Solve times are this thread's CPU time (the machines are shared; wall time there measures the neighbours).
//
//   build/bin/ik_bench --benchmark_filter=default1755
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "narrowgap/conformance/analytic_world.h"
#include "narrowgap/conformance/ik_cases.h"
#include "narrowgap/conformance/ik_suite.h"
#include "narrowgap/plugin/registry.h"

namespace narrowgap {
namespace {

using conformance::SphereObstacle;

enum class Avoidance { kOff, kAnalytic, kFcl };

const char* avoidanceName(Avoidance a) {
  switch (a) {
    case Avoidance::kOff:
      return "off";
    case Avoidance::kAnalytic:
      return "analytic";
    case Avoidance::kFcl:
      return "fcl";
  }
  return "?";
}

double threadCpuMicroseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

KinematicsData kinematicsAt(const ManikinModel& model, const Eigen::VectorXd& q) {
  KinematicsData d(model);
  forwardKinematics(model, d, q);
  updateFrames(model, d);
  updateShapes(model, d);
  return d;
}

// Two balls either side of the forearm at the trace's start, 8 and 12 mm off,
// so that the potential is active along the trace.
std::vector<SphereObstacle> ballsBeside(const ManikinModel& model, const Eigen::VectorXd& q) {
  const KinematicsData d = kinematicsAt(model, q);
  const int forearm = model.right_hand.arm_shapes.back();
  const double r = model.body.shapes[forearm].shape.radius_mm;
  const Eigen::Vector3d c = d.X_WS[forearm].translation();
  const Eigen::Vector3d side = d.X_WS[forearm].linear().col(0);
  return {{c + (r + 25.0 + 8.0) * side, 25.0}, {c - (r + 25.0 + 12.0) * side, 25.0}};
}

std::unique_ptr<CollisionWorld> fclWorld(const std::shared_ptr<const ManikinModel>& model,
                                         const std::vector<SphereObstacle>& balls) {
  static const PluginRegistry registry = PluginRegistry::discoverDefault();
  if (!registry.find(PluginKind::kCollision, "fcl")) return nullptr;
  auto scene = std::make_shared<SceneGeometry>();
  for (const SphereObstacle& b : balls) {
    Obstacle o;
    o.name = "ball";
    o.shape = Shape::sphere(b.radius_mm);
    o.X_WO = Eigen::Translation3d(b.center_W);
    scene->obstacles.push_back(o);
  }
  CollisionSetup setup;
  setup.scene = scene;
  setup.body = std::shared_ptr<const BodyGeometry>(model, &model->body);
  return registry.createCollision("fcl", setup, PluginOptions{});
}

struct Backend {
  const char* name;  // benchmark name prefix
  const char* plugin_file;
};

constexpr Backend kBackends[] = {{"Ceres", NARROWGAP_IK_CERES_PLUGIN}, {"Gradient", NARROWGAP_IK_GRADIENT_PLUGIN}};

void traceSolve(benchmark::State& state, const Backend& backend, const conformance::IkModelFixture& fixture,
                Avoidance avoidance, FrameTarget::Orientation orientation) {
  const std::shared_ptr<const ManikinModel> model = fixture.model();
  const Eigen::VectorXd home = fixture.home(*model);
  IkSetup setup;
  setup.model = model;
  std::unique_ptr<IkSolver> solver = conformance::ikFactoryFromPlugin(backend.plugin_file)(setup, PluginOptions{});

  // The trace's start: a reach ahead and up, solved and settled.
  const std::vector<int> free = conformance::stanceFreeJoints(*model, Side::kRight);
  IkProblem p = conformance::reachProblem(*model, kinematicsAt(*model, home), Side::kRight,
                                          FrameTarget::Orientation::kNone, free);
  p.targets[0].p_W += Eigen::Vector3d(250.0, -50.0, 200.0);
  Eigen::VectorXd q = home;
  for (int i = 0; i < 6; ++i) solver->solve(p, q);
  if (orientation == FrameTarget::Orientation::kFull) {
    p.targets[0].orientation = orientation;
    p.targets[0].R_W = kinematicsAt(*model, q).X_WF[p.targets[0].frame].linear();
  }

  std::unique_ptr<CollisionWorld> world;
  const std::vector<SphereObstacle> balls = ballsBeside(*model, q);
  if (avoidance == Avoidance::kAnalytic) {
    world =
        std::make_unique<conformance::AnalyticWorld>(std::shared_ptr<const BodyGeometry>(model, &model->body), balls);
  } else if (avoidance == Avoidance::kFcl) {
    world = fclWorld(model, balls);
    if (!world) {
      state.SkipWithError("the fcl collision plugin was not found");
      return;
    }
  }
  if (world) {
    p.world = world.get();
    p.avoid_shapes = model->right_hand.arm_shapes;
    p.avoid_shapes.insert(p.avoid_shapes.end(), model->right_hand.hand_shapes.begin(),
                          model->right_hand.hand_shapes.end());
  }
  for (int i = 0; i < 4; ++i) solver->solve(p, q);

  // 1 mm steps, back and forth over 150 mm so the posture stays in range.
  const Eigen::Vector3d start = p.targets[0].p_W;
  const Eigen::Vector3d step = Eigen::Vector3d(1.0, 0.4, -0.3).normalized();
  std::vector<double> us;
  long iterations = 0, solves = 0, converged = 0;
  int k = 0, direction = 1;
  for (auto _ : state) {
    k += direction;
    if (k == 150 || k == 0) direction = -direction;
    p.targets[0].p_W = start + k * step;
    const double t0 = threadCpuMicroseconds();
    const IkResult r = solver->solve(p, q);
    us.push_back(threadCpuMicroseconds() - t0);
    iterations += r.iterations;
    converged += r.converged();
    ++solves;
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p90_us"] = us[us.size() * 9 / 10];
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["converged"] = static_cast<double>(converged) / static_cast<double>(solves);
  state.counters["dof"] = static_cast<double>(free.size());
}

const bool kRegistered = [] {
  for (const conformance::IkModelFixture& fixture : conformance::ikConformanceFixtures()) {
    for (Avoidance a : {Avoidance::kOff, Avoidance::kAnalytic, Avoidance::kFcl}) {
      for (auto o : {FrameTarget::Orientation::kNone, FrameTarget::Orientation::kFull}) {
        for (const Backend& backend : kBackends) {
          const std::string name = std::string(backend.name) + "Trace/" + fixture.name + "/avoidance_" +
                                   avoidanceName(a) + "/" +
                                   (o == FrameTarget::Orientation::kFull ? "full_pose" : "position");
          benchmark::RegisterBenchmark(name.c_str(), [backend, fixture, a, o](benchmark::State& s) {
            traceSolve(s, backend, fixture, a, o);
          })->Unit(benchmark::kMicrosecond);
        }
      }
    }
  }
  return true;
}();

}  // namespace
}  // namespace narrowgap

BENCHMARK_MAIN();
