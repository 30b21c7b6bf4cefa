// The sphere S's path into an engine-bay-like scene: a box enclosure open at
// the front, a bracket in the way, and two horizontal pipes 18 mm apart with
// the goal p_G between them; the start p_I is 300 mm out of the opening.
// Each repetition plans with the next seed; the planning time is the
// benchmark's manual time, so the reported median is seconds per plan.
//
//   planner_bench --benchmark_repetitions=15 (defaults below)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <string>

#include "narrowgap/conformance/obstacle_world.h"
#include "narrowgap/conformance/plugin_factory.h"

namespace narrowgap {
namespace {

using conformance::ObstacleWorld;

constexpr double kPipeRadiusMm = 20.0;
constexpr double kGapMm = 18.0;

// Units: mm. The bay: x into it (opening at x = 0), y across, z up.
PathRequest engineBay(ObstacleWorld& world) {
  const double t = 10.0;  // wall thickness
  world.addBox({400, -260, -10}, {400 + t, 260, 310}, "back_wall");
  world.addBox({0, -260, -10}, {400, -250, 310}, "left_wall");
  world.addBox({0, 250, -10}, {400, 260, 310}, "right_wall");
  world.addBox({0, -260, -10}, {400, 260, 0}, "floor");
  world.addBox({0, -260, 300}, {400, 260, 310}, "hood");
  world.addBox({260, -250, 0}, {400, 250, 300}, "engine_block");
  world.addBox({60, -120, 60}, {80, 120, 240}, "bracket");
  // Two pipes across the bay, their surfaces kGapMm apart around z = 150.
  const double dz = kPipeRadiusMm + 0.5 * kGapMm;
  world.addCapsule({200, -250, 150 - dz}, {200, 250, 150 - dz}, kPipeRadiusMm, "lower_pipe");
  world.addCapsule({200, -250, 150 + dz}, {200, 250, 150 + dz}, kPipeRadiusMm, "upper_pipe");

  PathRequest r;
  r.bounds.min_mm = {-350, -260, -10};
  r.bounds.max_mm = {410, 260, 310};
  r.start_W = {-300, 10, 140};
  r.goal_W = {200, 30, 150};
  r.sphere_radius_mm = 5.0;  // the paper's 10 mm sphere
  r.preferred_clearance_mm = 15.0;
  r.time_limit_s = 5.0;
  return r;
}

void planEngineBay(benchmark::State& state, std::map<std::string, std::string> option_values) {
  const PlannerFactory factory = conformance::plannerFactoryFromPlugin(NARROWGAP_PLANNER_OMPL_PLUGIN);
  PluginOptions options;
  for (const auto& [key, value] : option_values) options.set(key, value);
  ObstacleWorld world;
  PathRequest request = engineBay(world);
  PlannerSetup setup;
  setup.scene = world.scene(request.bounds);
  auto planner = factory(setup, options);
  static std::uint64_t seed = 0;
  double solved = 0, length = 0, clearance = 0, queries = 0;
  for (auto _ : state) {
    request.seed = ++seed;
    world.resetQueries();
    const PathResult result = planner->plan(request, world);
    state.SetIterationTime(result.planning_time_s);
    if (result.solved()) {
      solved += 1;
      length += result.length_mm;
      clearance += result.min_clearance_mm;
    } else {
      state.SkipWithError((std::string(pathStatusName(result.status)) + ": " + result.message).c_str());
    }
    queries += static_cast<double>(world.queries());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["solved"] = solved / n;
  state.counters["length_mm"] = solved > 0 ? length / solved : 0.0;
  state.counters["min_clearance_mm"] = solved > 0 ? clearance / solved : 0.0;
  state.counters["distance_queries"] = queries / n;
}

void configure(benchmark::internal::Benchmark* b, int repetitions) {
  b->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(repetitions);
  b->ReportAggregatesOnly(true);
}

BENCHMARK_CAPTURE(planEngineBay, RRTConnect_default, {})->Apply([](auto* b) { configure(b, 15); });
BENCHMARK_CAPTURE(planEngineBay, RRTstar, {{"algorithm", "RRTstar"}})->Apply([](auto* b) { configure(b, 5); });
BENCHMARK_CAPTURE(planEngineBay, BITstar, {{"algorithm", "BITstar"}})->Apply([](auto* b) { configure(b, 5); });
BENCHMARK_CAPTURE(planEngineBay, PRMstar, {{"algorithm", "PRMstar"}})->Apply([](auto* b) { configure(b, 5); });

}  // namespace
}  // namespace narrowgap

BENCHMARK_MAIN();
