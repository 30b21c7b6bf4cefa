// The planner conformance suite: every PathPlanner backend must pass it.
//
// A backend joins with one line in a test file linked with
// narrowgap::conformance_planner and GTest::gtest_main:
//
//   INSTANTIATE_PLANNER_CONFORMANCE(Ompl, narrowgap::conformance::PlannerBackend{
//       "ompl", narrowgap::conformance::plannerFactoryFromPlugin(PATH_TO_SO), {{"algorithm", "RRTstar"}}});
//
// The scenes are built from an ObstacleWorld (boxes, exact distances), so the
// suite depends on no collision plugin. Units: mm, seconds.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "narrowgap/conformance/obstacle_world.h"
#include "narrowgap/conformance/plugin_factory.h"
#include "narrowgap/options.h"
#include "narrowgap/path_planner.h"

namespace narrowgap::conformance {

using PlannerMaker = std::function<std::unique_ptr<PathPlanner>(const PlannerSetup&, const PluginOptions&)>;

struct PlannerBackend {
  std::string name;                            // test name suffix: letters, digits, '_'
  PlannerMaker factory;                        // e.g. plannerFactoryFromPlugin(...)
  std::map<std::string, std::string> options;  // the plugin's options, as in a study's stack entry
  double time_limit_s = 5.0;                   // PathRequest::time_limit_s of the solvable cases
  double no_path_time_limit_s = 1.0;           // ... of the case without a path
  double time_slack_s = 2.0;                   // how much later than its limit that case may return
  // Least clearance the path must keep in the 60 mm corridor (preferred 15 mm, at most 25 mm possible).
  double corridor_min_clearance_mm = 10.0;
  // Longest path accepted, as a multiple of the shortest, where a detour round
  // an obstacle is possible (the panel with a hole).
  double detour_ratio = 1.2;
};

std::ostream& operator<<(std::ostream& out, const PlannerBackend& backend);
std::string plannerBackendTestName(const ::testing::TestParamInfo<PlannerBackend>& info);

class PlannerConformanceTest : public ::testing::TestWithParam<PlannerBackend> {
 protected:
  std::unique_ptr<PathPlanner> makePlanner(const ObstacleWorld& world, const Aabb& bounds) const;
};

// Referenced by the instantiation macro so that the linker keeps the suite's
// tests, which live in a static library.
bool plannerConformanceSuiteLinked();

}  // namespace narrowgap::conformance

#define INSTANTIATE_PLANNER_CONFORMANCE(prefix, ...)                                       \
  [[maybe_unused]] static const bool narrowgap_planner_conformance_linked_##prefix =       \
      ::narrowgap::conformance::plannerConformanceSuiteLinked();                           \
  using ::narrowgap::conformance::PlannerConformanceTest;                                  \
  INSTANTIATE_TEST_SUITE_P(prefix, PlannerConformanceTest, ::testing::Values(__VA_ARGS__), \
                           ::narrowgap::conformance::plannerBackendTestName)
