// Behaviour of the ompl planner plugin beyond the conformance suite: its
// options, its descriptor, and repeatability across processes and threads.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "narrowgap/conformance/obstacle_world.h"
#include "narrowgap/conformance/plugin_factory.h"
#include "scenes.h"

extern char** environ;

namespace narrowgap {
namespace {

using conformance::ObstacleWorld;

PlannerFactory factory() { return conformance::plannerFactoryFromPlugin(NARROWGAP_PLANNER_OMPL_PLUGIN); }

std::unique_ptr<PathPlanner> makePlanner(const std::map<std::string, std::string>& values = {}) {
  PluginOptions options;
  for (const auto& [key, value] : values) options.set(key, value, {"study.yaml", 12});
  return factory()(PlannerSetup{}, options);
}

// The exact bits of a path, for comparisons across processes.
std::string pathText(const PathResult& result) {
  std::string out = std::string(pathStatusName(result.status)) + "\n";
  char line[128];
  for (const auto& p : result.waypoints_W) {
    std::snprintf(line, sizeof line, "%a %a %a\n", p.x(), p.y(), p.z());
    out += line;
  }
  return out;
}

PathResult planHole(PathPlanner& planner, std::uint64_t seed) {
  ObstacleWorld world;
  PathRequest r = test::holeScene(world);
  r.seed = seed;
  return planner.plan(r, world);
}

TEST(OmplPlannerPlugin, DescriptorNamesTheOmplPlanner) {
  const PluginDescriptor& d = conformance::pluginDescriptor(NARROWGAP_PLANNER_OMPL_PLUGIN);
  EXPECT_EQ(d.kind, PluginKind::kPlanner);
  EXPECT_STREQ(d.name, "ompl");
  EXPECT_STRNE(d.version, "");
  EXPECT_NE(std::string(d.summary).find("OMPL"), std::string::npos);
}

TEST(OmplPlannerPlugin, CapabilitiesListTheAlgorithms) {
  const auto caps = makePlanner()->capabilities();
  for (const char* name : {"RRTConnect", "RRTstar", "BITstar", "PRMstar"}) {
    EXPECT_NE(std::find(caps.algorithms.begin(), caps.algorithms.end(), name), caps.algorithms.end()) << name;
  }
  EXPECT_TRUE(caps.deterministic);
}

TEST(OmplPlannerPlugin, RejectsUnknownAlgorithm) {
  try {
    makePlanner({{"algorithm", "RRTsharp"}});
    FAIL() << "no OptionsError";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.key(), "algorithm");
    EXPECT_EQ(e.where(), "study.yaml:12");
    EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RRTsharp"), std::string::npos) << e.what();
  }
}

TEST(OmplPlannerPlugin, RejectsUnknownOption) {
  try {
    makePlanner({{"algorithm", "RRTstar"}, {"goal_bias", "0.1"}});
    FAIL() << "no OptionsError";
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.key(), "goal_bias");
    EXPECT_NE(std::string(e.what()).find("time_limit"), std::string::npos) << e.what();
  }
}

TEST(OmplPlannerPlugin, RejectsBadValues) {
  const std::vector<std::pair<std::string, std::string>> bad = {{"time_limit", "-1"},      {"time_limit", "fast"},
                                                                {"check_resolution", "5"}, {"simplify", "1.5"},
                                                                {"max_iterations", "-3"},  {"medial_fraction", "2"}};
  for (const auto& [key, value] : bad) {
    SCOPED_TRACE(key + ": " + value);
    try {
      makePlanner({{key, value}});
      ADD_FAILURE() << "accepted";
    } catch (const OptionsError& e) {
      EXPECT_EQ(e.key(), key);
    }
  }
}

TEST(OmplPlannerPlugin, TimeLimitOptionOverridesTheRequest) {
  auto planner = makePlanner({{"time_limit", "0.3"}});
  ObstacleWorld world;
  PathRequest r = test::holeScene(world, /*with_hole=*/false);
  r.time_limit_s = 60.0;
  const PathResult result = planner->plan(r, world);
  // The closed wall exhausts no budget within 0.3 s: the clock cut it, which is no verdict.
  EXPECT_EQ(result.status, PathStatus::kTimeLimit) << pathStatusName(result.status) << ": " << result.message;
  EXPECT_LT(result.planning_time_s, 10.0);  // far below the request's 60 s
  EXPECT_NE(result.message.find("cut at 0.3 s"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("stack.planner.options.time_limit"), std::string::npos) << result.message;
}

// A search the clock cuts in any stage returns no path: a path found in the
// time the machine gave would differ on a loaded one. Limits from one that
// cuts the first search to one that cuts late stages; each answer is either
// the full plan (the same path every time) or kTimeLimit.
TEST(OmplPlannerPlugin, ACutSearchNeverReturnsAPath) {
  ObstacleWorld world;
  PathRequest r = test::holeScene(world, /*with_hole=*/true);
  r.time_limit_s = 60.0;
  const PathResult full = makePlanner()->plan(r, world);
  ASSERT_TRUE(full.solved()) << full.message;
  int cut = 0;
  for (const char* limit : {"0.000001", "0.001", "0.01", "0.03", "0.1"}) {
    SCOPED_TRACE(limit);
    const PathResult result = makePlanner({{"time_limit", limit}})->plan(r, world);
    if (result.status == PathStatus::kTimeLimit) {
      ++cut;
      EXPECT_TRUE(result.waypoints_W.empty());
      EXPECT_NE(result.message.find("by the time limit, in "), std::string::npos) << result.message;
    } else {
      ASSERT_TRUE(result.solved()) << pathStatusName(result.status) << ": " << result.message;
      EXPECT_EQ(result.waypoints_W, full.waypoints_W);
    }
  }
  EXPECT_GE(cut, 1);  // 1 microsecond cuts the first search
}

TEST(OmplPlannerPlugin, DefaultDoesNotSpendItsTimeLimitOnAnEasyStudy) {
  auto planner = makePlanner();
  ObstacleWorld world;
  PathRequest r = test::corridorScene(world);
  r.time_limit_s = 30.0;
  const PathResult result = planner->plan(r, world);
  ASSERT_TRUE(result.solved()) << result.message;
  EXPECT_LT(result.planning_time_s, 10.0);
}

TEST(OmplPlannerPlugin, ReturnsTheStraightSegmentWhenItKeepsTheClearance) {
  auto planner = makePlanner();
  ObstacleWorld world;
  world.addBox({-10, 140, -10}, {10, 160, 10});
  PathRequest r;
  r.bounds.min_mm = {-200, -200, -200};
  r.bounds.max_mm = {200, 200, 200};
  r.start_W = {-100, 0, 0};
  r.goal_W = {100, 20, 10};
  const PathResult result = planner->plan(r, world);
  ASSERT_TRUE(result.solved()) << result.message;
  ASSERT_EQ(result.waypoints_W.size(), 2u);
  EXPECT_EQ(result.waypoints_W[0], r.start_W);
  EXPECT_EQ(result.waypoints_W[1], r.goal_W);
}

TEST(OmplPlannerPlugin, SmoothingRaisesTheClearanceOfTheFeasiblePath) {
  ObstacleWorld world;
  const PathRequest r = test::corridorScene(world);
  auto raw = makePlanner({{"smooth_iterations", "0"}});
  auto smoothed = makePlanner();
  const PathResult a = raw->plan(r, world);
  const PathResult b = smoothed->plan(r, world);
  ASSERT_TRUE(a.solved()) << a.message;
  ASSERT_TRUE(b.solved()) << b.message;
  EXPECT_GT(b.min_clearance_mm, a.min_clearance_mm + 1.0);
}

TEST(OmplPlannerPlugin, RepeatsAcrossThreads) {
  auto planner = makePlanner();
  const PathResult serial = planHole(*planner, 5);
  ASSERT_TRUE(serial.solved()) << serial.message;
  PathResult in_thread[2];
  std::vector<std::thread> threads;
  for (auto& out : in_thread) {
    threads.emplace_back([&planner, &out] {
      auto own = planner->clone();
      out = planHole(*own, 5);
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : in_thread) EXPECT_EQ(pathText(r), pathText(serial));
}

// Run only by RepeatsAcrossProcesses, in a child process.
TEST(OmplPlannerProcess, DISABLED_WritePath) {
  const char* out = std::getenv("NARROWGAP_OMPL_PATH_OUT");
  if (out == nullptr) GTEST_SKIP() << "NARROWGAP_OMPL_PATH_OUT not set";
  auto planner = makePlanner();
  std::ofstream(out) << pathText(planHole(*planner, 11));
}

TEST(OmplPlannerProcess, RepeatsAcrossProcesses) {
  auto planner = makePlanner();
  planHole(*planner, 3);  // this process's OMPL has made RNGs before; the child's has not
  const std::string here = pathText(planHole(*planner, 11));
  ASSERT_EQ(here.rfind("solved", 0), 0u) << here;

  const std::string file = ::testing::TempDir() + "ompl_path_" + std::to_string(getpid()) + ".txt";
  std::vector<std::string> env_text{"NARROWGAP_OMPL_PATH_OUT=" + file};
  std::vector<char*> env{env_text[0].data()};
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  env.push_back(nullptr);
  std::string exe = "/proc/self/exe";
  std::string filter = "--gtest_filter=OmplPlannerProcess.DISABLED_WritePath";
  std::string disabled = "--gtest_also_run_disabled_tests";
  char* argv[] = {exe.data(), filter.data(), disabled.data(), nullptr};
  posix_spawn_file_actions_t quiet;  // the child's test report would mix with ours
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, exe.c_str(), &quiet, nullptr, argv, env.data());
  posix_spawn_file_actions_destroy(&quiet);
  ASSERT_EQ(spawned, 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  std::stringstream there;
  there << std::ifstream(file).rdbuf();
  std::remove(file.c_str());
  EXPECT_EQ(there.str(), here);
}

}  // namespace
}  // namespace narrowgap
