// Collision queries of a 40-shape body against about 10,000 mesh triangles
// plus primitives (the conformance suite's test scene), through the fcl
// plugin library. Run a Release build; read the medians:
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

  explicit Fixture(const char* broadphase) {
    PluginOptions options;
    options.set("broadphase", broadphase);
    world = conformance::loadCollisionFactory(NARROWGAP_FCL_PLUGIN_FILE, options)(CollisionSetup{scene, body});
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

Fixture& fixture(bool broadphase = true) {
  static Fixture with("true");
  static Fixture without("false");
  return broadphase ? with : without;
}

void bodyDistances(benchmark::State& state, bool broadphase) {
  Fixture& f = fixture(broadphase);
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
void BM_BodyDistances(benchmark::State& state) { bodyDistances(state, true); }
BENCHMARK(BM_BodyDistances)->Arg(-1)->Arg(50)->Arg(20)->Unit(benchmark::kMicrosecond);
void BM_BodyDistancesNoBroadphase(benchmark::State& state) { bodyDistances(state, false); }
BENCHMARK(BM_BodyDistancesNoBroadphase)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_MinBodyDistance(benchmark::State& state) {
  Fixture& f = fixture();
  DistanceQuery query;
  query.max_distance_mm = state.range(0) < 0 ? std::numeric_limits<double>::infinity() : double(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    f.world->setBodyPoses(f.poses[i++ % f.poses.size()]);
    benchmark::DoNotOptimize(f.world->minBodyDistance(query));
  }
}
BENCHMARK(BM_MinBodyDistance)->Arg(-1)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_SelfDistances(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<ShapeDistance> out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.world->setBodyPoses(f.poses[i++ % f.poses.size()]);
    f.world->selfDistances(20.0, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs"] = double(f.body->self_pairs.size());
}
BENCHMARK(BM_SelfDistances)->Unit(benchmark::kMicrosecond);

void BM_SegmentHits(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->segmentHits(a, b));
  }
}
BENCHMARK(BM_SegmentHits)->Unit(benchmark::kMicrosecond);

void BM_SphereDistance(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->sphereDistance(a, 5.0));
  }
}
BENCHMARK(BM_SphereDistance)->Unit(benchmark::kMicrosecond);

void BM_SphereFree(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = f.segments[i++ % f.segments.size()];
    benchmark::DoNotOptimize(f.world->sphereFree(a, 5.0));
  }
}
BENCHMARK(BM_SphereFree)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace narrowgap

BENCHMARK_MAIN();
