// `narrowgap batch` end to end: every case (study x stack x seed) in its own
// result folder and in batch.json, .csv and .html; a case that fails is
// recorded and the batch goes on; run again, finished cases are read back,
// not run; killed half-way (SIGKILL) or stopped (SIGINT), the next run does
// only the rest and ends with the same table; bad input before anything
// runs. No wall-clock time is asserted.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// The 45 mm horizontal slot of the test set under another name: the hand,
// 33 mm thick at the knuckles, passes it (docs/validation.md: every seed).
// `inside` puts the goal inside the lower panel, which the run refuses as
// bad input: a case that fails.
std::string slotStudy(const std::string& name, bool inside = false) {
  std::string text = readFile(fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "tests" / "panel_horizontal_slot_45.yaml");
  text = std::regex_replace(text, std::regex("study: panel_horizontal_slot_45"), "study: " + name);
  if (inside) text = std::regex_replace(text, std::regex(R"(goal: \[545, -230, 1150\])"), "goal: [490, -230, 700]");
  return text;
}

json readJson(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

// The cases without their times (a case run again takes another time).
json withoutTimes(json batch) {
  for (json& c : batch.at("cases")) c.erase("time_s");
  for (json& s : batch.at("summary")) s.erase("time_s");
  return batch;
}

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class CliBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    studies_ = {dir_.write("a.yaml", slotStudy("slot_a")).string(), dir_.write("b.yaml", slotStudy("slot_b")).string(),
                dir_.write("inside.yaml", slotStudy("slot_inside", true)).string()};
  }

  std::vector<std::string> args(const fs::path& out, const std::string& jobs = "2") const {
    std::vector<std::string> a = {"batch"};
    a.insert(a.end(), studies_.begin(), studies_.end());
    a.insert(a.end(), {"--seeds", "2", "--jobs", jobs, "--out", out.string()});
    return a;
  }

  ScratchDir dir_;
  std::vector<std::string> studies_;
};

TEST_F(CliBatch, RunsEveryCaseIntoItsFolderAndRecordsTheOneThatFails) {
  const fs::path out = dir_.path() / "batch";
  const CliResult r = runCli(args(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("batch: 6 cases, 4 success, 0 no plan, 0 time limit, 2 error"));
  const json batch = readJson(out / "batch.json");
  ASSERT_EQ(batch.at("cases").size(), 6u);
  EXPECT_EQ(batch.at("batch").at("studies"), json({"slot_a", "slot_b", "slot_inside"}));
  // In the order study, stack, seed; each good case as its own result.json says.
  const char* names[] = {"slot_a", "slot_a", "slot_b", "slot_b", "slot_inside", "slot_inside"};
  for (std::size_t i = 0; i < 6; ++i) {
    const json& c = batch["cases"][i];
    EXPECT_EQ(c.at("study"), names[i]);
    EXPECT_EQ(c.at("seed").get<int>(), static_cast<int>(i % 2) + 1) << "the study's seed, seed + 1";
    EXPECT_EQ(c.at("stack"), "fcl/gradient/ompl");
    if (i < 4) {
      const fs::path folder = out / c.at("result_dir").get<std::string>();
      EXPECT_EQ(folder, out / names[i] / "fcl-gradient-ompl" / ("seed" + std::to_string(i % 2 + 1)));
      const json result = readJson(folder / "result.json");
      EXPECT_EQ(c.at("status"), result.at("status"));
      EXPECT_EQ(c.at("status"), "success") << c.dump();
      EXPECT_EQ(c.at("insertion_depth"), result.at("insertion_depth"));
      EXPECT_EQ(c.at("time_s"), result.at("timing").at("total"));
      EXPECT_TRUE(fs::exists(out / c.at("report").get<std::string>()));
    } else {
      EXPECT_EQ(c.at("status"), "error");
      EXPECT_THAT(c.at("reason").get<std::string>(), HasSubstr("panel_low")) << "the goal lies inside the panel";
      EXPECT_TRUE(c.at("result_dir").is_null());
      EXPECT_FALSE(fs::exists(out / "slot_inside" / "fcl-gradient-ompl" / "seed1"));
    }
  }
  ASSERT_EQ(batch.at("summary").size(), 3u);
  EXPECT_EQ(batch["summary"][0].at("successes").get<int>(), 2);
  EXPECT_EQ(batch["summary"][0].at("success_rate").get<double>(), 1.0);
  EXPECT_EQ(batch["summary"][2].at("errors").get<int>(), 2);
  std::ifstream csv(out / "batch.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], "study,stack,seed,status,time_s,insertion_depth,goal_clearance,min_clearance,result_dir,reason");
  EXPECT_THAT(lines[1], HasSubstr("\"slot_a\",fcl/gradient/ompl,1,success,"));
  EXPECT_THAT(readFile(out / "batch.html"), HasSubstr("narrowgap batch"));
  const json marker = readJson(out / ".narrowgap-result");
  EXPECT_EQ(marker.at("kind"), "batch");
  EXPECT_TRUE(marker.at("complete").get<bool>());
  EXPECT_EQ(marker.at("runs").size(), 4u);
}

TEST_F(CliBatch, RunAgainReadsTheFinishedCasesBackAndRunsOnlyTheRest) {
  const fs::path out = dir_.path() / "batch";
  ASSERT_EQ(runCli(args(out)).status, 0);
  const std::string first = readFile(out / "batch.json");
  const CliResult again = runCli(args(out));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(countOf(again.output, "(done before)"), 4) << again.output;
  EXPECT_EQ(readFile(out / "batch.json"), first) << "the same table, times and all";

  fs::remove_all(out / "slot_b" / "fcl-gradient-ompl" / "seed2");
  const CliResult rest = runCli(args(out));
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_EQ(countOf(rest.output, "(done before)"), 3) << rest.output;
  EXPECT_THAT(rest.output, HasSubstr("slot_b fcl/gradient/ompl seed 2: success in "));
  EXPECT_EQ(withoutTimes(readJson(out / "batch.json")), withoutTimes(json::parse(first)));

  // Another seed count is another batch of cases: seed 3 is run, 1 and 2 are kept.
  std::vector<std::string> three = args(out);
  three[5] = "3";
  ASSERT_EQ(three[4], "--seeds");
  const CliResult more = runCli(three);
  ASSERT_EQ(more.status, 0) << more.output;
  EXPECT_EQ(countOf(more.output, "(done before)"), 4) << more.output;
  EXPECT_EQ(readJson(out / "batch.json").at("cases").size(), 9u);
}

TEST_F(CliBatch, ACaseWhoseStudyChangedIsRunAgain) {
  const fs::path out = dir_.path() / "batch";
  ASSERT_EQ(runCli(args(out)).status, 0);
  std::vector<std::string> changed = args(out);
  changed.insert(changed.end(), {"--set", "parameters.n2=41"});
  const CliResult r = runCli(changed);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(countOf(r.output, "(done before)"), 0) << "every effective study differs: " << r.output;
}

TEST_F(CliBatch, KilledHalfWayTheNextRunDoesOnlyTheRestAndEndsWithTheSameTable) {
  const fs::path whole = dir_.path() / "whole";
  ASSERT_EQ(runCli(args(whole, "1")).status, 0);
  const fs::path out = dir_.path() / "batch";
  {
    RunningProgram child(NARROWGAP_CLI, args(out, "1"));
    ASSERT_TRUE(child.waitFor("[2/6]")) << child.output();
    child.signal(SIGKILL);
    child.finish();
  }
  EXPECT_FALSE(fs::exists(out / "batch.json"));
  const CliResult rest = runCli(args(out, "1"));
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_GE(countOf(rest.output, "(done before)"), 2) << rest.output;
  EXPECT_EQ(withoutTimes(readJson(out / "batch.json")).at("cases"),
            withoutTimes(readJson(whole / "batch.json")).at("cases"));
}

TEST_F(CliBatch, SigintKeepsTheFinishedCasesAndSaysHowToFinish) {
  const fs::path out = dir_.path() / "batch";
  // Eight seeds, one case at a time: some seconds of cases still to run when
  // the first is finished and the signal is sent.
  std::vector<std::string> eight = args(out, "1");
  ASSERT_EQ(eight[4], "--seeds");
  eight[5] = "8";
  RunningProgram child(NARROWGAP_CLI, eight, {{"ASAN_OPTIONS", std::string("detect_leaks=0")}});
  ASSERT_TRUE(child.waitFor("[1/24]")) << child.output();
  child.signal(SIGINT);
  const CliResult r = child.finish();
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_THAT(r.output, HasSubstr("run the same batch again to finish it"));
  EXPECT_FALSE(fs::exists(out / "batch.json"));
  EXPECT_TRUE(fs::exists(out / "slot_a" / "fcl-gradient-ompl" / "seed1" / "result.json"));
  const CliResult rest = runCli(args(out));  // two seeds: the finished ones of those are read back
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_GE(countOf(rest.output, "(done before)"), 1) << rest.output;
}

TEST_F(CliBatch, BadInputBeforeAnythingRuns) {
  const fs::path out = dir_.path() / "batch";
  const std::string twin = dir_.write("twin.yaml", slotStudy("slot_a")).string();
  CliResult r = runCli({"batch", studies_[0], twin, "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("'slot_a' is named twice"));
  EXPECT_THAT(r.output, HasSubstr(twin));
  r = runCli({"batch", studies_[0], "--stacks", "fcl/nope/ompl", "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nope"));
  r = runCli({"batch", studies_[0], "--stacks", "fcl/gradient", "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expected collision/ik/planner"));
  r = runCli({"batch", (dir_.path() / "missing.yaml").string(), "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  // A folder holding someone's files is not the batch's.
  fs::create_directories(dir_.path() / "theirs");
  dir_.write("theirs/notes.txt", "mine");
  r = runCli({"batch", studies_[0], "--out", (dir_.path() / "theirs").string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(readFile(dir_.path() / "theirs" / "notes.txt"), "mine");
}

}  // namespace
}  // namespace narrowgap::test
