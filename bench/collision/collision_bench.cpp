// Collision queries of a 40-shape body against about 10,000 mesh triangles
// plus primitives (the conformance suite's test scene), through the fcl and
// the ode plugin libraries side by side (the same poses, the same run; the
// benchmark names end in /fcl or /ode). Run a Release build; read the medians:
//   collision_bench --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <limits>
#include <random>

#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"

namespace narrowgap {
namespace {

struct Fixture {
  std::shared_ptr<SceneGeometry> scene = conformance::makeTestScene(10000);
  std::shared_ptr<BodyGeometry> body = conformance::makeTestBody();
  std::unique_ptr<CollisionWorld> world;
  std::vector<std::vector<Eigen::Isometry3d>> poses;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;

  Fixture(const char* plugin_file, const char* broadphase) {
    PluginOptions options;
    options.set("broadphase", broadphase);
    world = conformance::loadCollisionFactory(plugin_file, options)(CollisionSetup{scene, body});
    std::mt19937 rng(42);
    for (int i = 0; i < 64; ++i) poses.push_back(conformance::randomPoses(*body, scene->workspace, rng));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 256; ++i) {
      const auto& X = poses[i % poses.size()][i % body->shapes.size()];
      const Eigen::Vector3d dir = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      segments.emplace_back(X.translation(), X.translation() + 100.0 * dir);  // 100 mm probes
    }
  }
  int triangles() const {
    int n = 0;
    for (const auto& o : scene->obstacles) {
      if (o.shape.mesh) n += static_cast<int>(o.shape.mesh->triangles.size());
    }
    return n;
  }
};

enum Backend { kFcl = 0, kOde = 1 };

Fixture& fixture(Backend backend, bool broadphase = true) {
  static Fixture fcl_with(NARROWGAP_FCL_PLUGIN_FILE, "true");
  static Fixture fcl_without(NARROWGAP_FCL_PLUGIN_FILE, "false");
  static Fixture ode_with(NARROWGAP_ODE_PLUGIN_FILE, "true");
  static Fixture ode_without(NARROWGAP_ODE_PLUGIN_FILE, "false");
  if (backend == kOde) return broadphase ? ode_with : ode_without;
  return broadphase ? fcl_with : fcl_without;
}

void bodyDistances(benchmark::State& state, Backend backend, bool broadphase) {
  Fixture& f = fixture(backend, broadphase);
  DistanceQuery query;
  query.max_distance_mm = state.range(0) < 0 ? std::numeric_limits<double>::infinity() : double(state.range(0));
  std::vector<ShapeDistance> out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.world->setBodyPoses(f.poses[i++ % f.poses.size()]);
    f.world->bodyDistances(query, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["shapes"] = double(f.body->shapes.size());
  state.counters["triangles"] = f.triangles();
}

// Argument: max_distance_mm, -1 for infinity.
void BM_BodyDistances(benchmark::State& state, Backend backend) { bodyDistances(state, backend, true); }
BENCHMARK_CAPTURE(BM_BodyDistances, fcl, kFcl)->Arg(-1)->Arg(50)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BodyDistances, ode, kOde)->Arg(-1)->Arg(50)->Arg(20)->Unit(benchmark::kMicrosecond);
void BM_BodyDistancesNoBroadphase(benchmark::State& state, Backend backend) { bodyDistances(state, backend, false); }
BENCHMARK_CAPTURE(BM_BodyDistancesNoBroadphase, fcl, kFcl)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BodyDistancesNoBroadphase, ode, kOde)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_MinBodyDistance(benchmark::State& state, Backend backend) {
  Fixture& f = fixture(backend);
  DistanceQuery query;
  query.max_distance_mm = state.range(0) < 0 ? std::numeric_limits<double>::infinity() : double(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    f.world->setBodyPoses(f.poses[i++ % f.poses.size()]);
    benchmark::DoNotOptimize(f.world->minBodyDistance(query));
  }
}
BENCHMARK_CAPTURE(BM_MinBodyDistance, fcl, kFcl)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MinBodyDistance, ode, kOde)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_SelfDistances(benchmark::State& state, Backend backend) {
  Fixture& f = fixture(backend);
  std::vector<ShapeDistance> out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.world->setBodyPoses(f.poses[i++ % f.poses.size()]);
    f.world->selfDistances(20.0, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs"] = double(f.body->self_pairs.size());
}
BENCHMARK_CAPTURE(BM_SelfDistances, fcl, kFcl)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SelfDistances, ode, kOde)->Unit(benchmark::kMicrosecond);

void BM_SegmentHits(benchmark::State& state, Backend backend) {
  Fixture& f = fixture(backend);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->segmentHits(a, b));
  }
}
BENCHMARK_CAPTURE(BM_SegmentHits, fcl, kFcl)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SegmentHits, ode, kOde)->Unit(benchmark::kMicrosecond);

void BM_SphereDistance(benchmark::State& state, Backend backend) {
  Fixture& f = fixture(backend);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->sphereDistance(a, 5.0));
  }
}
BENCHMARK_CAPTURE(BM_SphereDistance, fcl, kFcl)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SphereDistance, ode, kOde)->Unit(benchmark::kMicrosecond);

void BM_SphereFree(benchmark::State& state, Backend backend) {
  Fixture& f = fixture(backend);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->sphereFree(a, 5.0));
  }
}
BENCHMARK_CAPTURE(BM_SphereFree, fcl, kFcl)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SphereFree, ode, kOde)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace narrowgap

BENCHMARK_MAIN();
