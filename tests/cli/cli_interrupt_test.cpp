// Ctrl-C and SIGTERM, sent to a real `narrowgap` process in the middle of its
// work: it stops, writes nothing half-done (no result, no scratch folder; an
// earlier result stays as it was; finished compare runs stay), says what was
// finished and exits 130 or 143. No wall-clock time is asserted.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path defaultStudy() { return fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "studies" / "engine_bay_pipes.yaml"; }

// The paper's parameters with 91 roll angles, on one thread: seconds of
// search after the first progress line, so the signal lands in the middle.
std::vector<std::string> slowArgs(const std::string& command, const fs::path& out) {
  std::vector<std::string> args = {command, defaultStudy().string(), "--out", out.string(),
                                   "--set", "parameters.threads=1",  "--set", "parameters.theta_step=2"};
  if (command == "compare") args.insert(args.end(), {"--stacks", "fcl/gradient/ompl", "--runs", "2"});
  return args;
}

// An interrupted process exits from the middle of its work, with what it had
// allocated still held: LeakSanitizer, when the tests run under it, would
// report that (or, seen here, crash in its tracer) though nothing leaks in a
// run that ends. Leak checking is off for the interrupted child only.
const EnvChanges kInterruptedChildEnv = {{"ASAN_OPTIONS", std::string("detect_leaks=0")}};

TEST(CliInterrupt, SigintDuringTheSearchWritesNothingAndExits130) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  RunningProgram child(NARROWGAP_CLI, slowArgs("run", out), kInterruptedChildEnv);
  ASSERT_TRUE(child.waitFor("wrist angles")) << child.output();
  child.signal(SIGINT);
  const CliResult r = child.finish();
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_THAT(r.output, HasSubstr("narrowgap: interrupted by SIGINT during the "));
  EXPECT_THAT(r.output, HasSubstr("nothing was written to " + out.string()));
  EXPECT_THAT(r.output, Not(HasSubstr("internal error")));
  EXPECT_TRUE(entries(dir.path()).empty()) << "no result, no scratch folder";
}

TEST(CliInterrupt, SigtermLeavesTheEarlierResultAsItWasAndExits143) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  const CliResult first = runCli({"run", defaultStudy().string(), "--out", out.string(), "--quiet", "--set",
                                  "parameters.theta_step=15", "--set", "parameters.n1=4", "--set", "parameters.n2=40"});
  ASSERT_TRUE(first.status == 0 || first.status == 3) << first.output;
  const std::string result = readFile(out / "result.json");
  const std::string marker = readFile(out / ".narrowgap-result");

  RunningProgram child(NARROWGAP_CLI, slowArgs("run", out), kInterruptedChildEnv);
  ASSERT_TRUE(child.waitFor("wrist angles")) << child.output();
  child.signal(SIGTERM);
  const CliResult r = child.finish();
  EXPECT_EQ(r.status, 143) << r.output;
  EXPECT_THAT(r.output, HasSubstr("interrupted by SIGTERM"));
  EXPECT_EQ(readFile(out / "result.json"), result);
  EXPECT_EQ(readFile(out / ".narrowgap-result"), marker);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"result"});
  expectNoScratch(dir.path());
}

TEST(CliInterrupt, CompareKeepsTheFinishedRunsAndWritesNoTable) {
  ScratchDir dir;
  const fs::path out = dir.path() / "cmp";
  RunningProgram child(NARROWGAP_CLI, slowArgs("compare", out), kInterruptedChildEnv);
  ASSERT_TRUE(child.waitFor("compare runs 1/2")) << child.output();  // the first run is finished
  child.signal(SIGINT);
  const CliResult r = child.finish();
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_THAT(r.output, HasSubstr("narrowgap: interrupted by SIGINT during "));
  EXPECT_THAT(r.output, HasSubstr(" of 2 runs (fcl/gradient/ompl seed 1 "));
  EXPECT_THAT(r.output, HasSubstr("the table (comparison.json, .csv, .log, .html) was not written"));
  EXPECT_TRUE(fs::exists(out / "fcl-gradient-ompl" / "seed1" / "result.json")) << "the finished run stays";
  EXPECT_TRUE(fs::exists(out / "fcl-gradient-ompl" / "seed1" / ".narrowgap-result"));
  EXPECT_FALSE(fs::exists(out / "comparison.json"));
  const bool second_finished = r.output.find("finished 2 of 2") != std::string::npos;
  EXPECT_EQ(fs::exists(out / "fcl-gradient-ompl" / "seed2"), second_finished) << r.output;
  expectNoScratch(dir.path());

  // The next compare into the same folder is not refused: it is narrowgap's.
  const CliResult again =
      runCli({"compare", defaultStudy().string(), "--stacks", "fcl/gradient/ompl", "--out", out.string(), "--quiet",
              "--set", "parameters.theta_step=15", "--set", "parameters.n1=4", "--set", "parameters.n2=40"});
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(fs::exists(out / "comparison.json"));
}

}  // namespace
}  // namespace narrowgap::test
