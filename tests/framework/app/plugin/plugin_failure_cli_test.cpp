// End to end: a plugin that fails while `narrowgap run` uses it ends the run
// with exit status 1 and "plugin NAME failed: ...", not a crash or a result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "plugin_test_support.h"

namespace narrowgap {
namespace {

using ::testing::HasSubstr;

struct CliRun {
  int status = -1;
  std::string output;
};

CliRun runWithFaultyCollision(const std::string& fault, const test::TempDir& dir, int threads = 1) {
  const auto log = dir.path() / ("run-" + fault + ".log");
  const std::string command = "NARROWGAP_PLUGIN_PATH='" + test::faultyDir().string() +
                              "' '" NARROWGAP_TEST_CLI "' run '" +
                              NARROWGAP_SOURCE_DIR "/tests/data/studies/minimal.yaml' --quiet --out '" +
                              (dir.path() / ("out-" + fault)).string() +
                              "' --set stack.collision.plugin=faulty --set stack.collision.options.fault=" + fault +
                              " --set parameters.threads=" + std::to_string(threads) + " > '" + log.string() + "' 2>&1";
  const int raw = std::system(command.c_str());
  CliRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  std::ifstream in(log);
  run.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return run;
}

TEST(PluginFailureCli, ANanDistanceEndsTheRunWithStatusOneNamingThePlugin) {
  test::TempDir dir;
  const CliRun run = runWithFaultyCollision("nan", dir);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("plugin faulty failed: sphereDistance returned NaN")) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out-nan" / "result.json"));
}

TEST(PluginFailureCli, AnExceptionEndsTheRunWithStatusOneNamingThePlugin) {
  test::TempDir dir;
  const CliRun run = runWithFaultyCollision("throw", dir);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("plugin faulty failed: sphereDistance threw: sphere query exploded"));
}

TEST(PluginFailureCli, AnExceptionInAWorkerThreadEndsTheRunWithStatusOne) {
  // Thrown in a worker of the angle search, not the main thread: escaping
  // its std::thread it would abort the process (134).
  test::TempDir dir;
  const CliRun run = runWithFaultyCollision("throw_clone_in_thread", dir, 2);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("plugin faulty failed: clone threw: no clone in a worker")) << run.output;
}

}  // namespace
}  // namespace narrowgap
