// Study commands end to end: bad studies are bad input with file:line, the
// shipped studies validate, and `run` maps its outcome to the exit status.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kBadInput = 2;

std::vector<fs::path> shippedStudies() {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "studies", ec)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path defaultStudy() { return fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "studies" / "engine_bay_pipes.yaml"; }

std::string escapeRegex(const std::string& text) {
  return std::regex_replace(text, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

// A small study of its own, so that these tests do not depend on the shipped ones.
std::string smallStudy(const std::string& collision_plugin) {
  return "study: cli_small\n"
         "scene:\n"
         "  obstacles:\n"
         "    - name: shelf\n"
         "      shape: box\n"
         "      size: [300, 600, 20]\n"
         "      pose: {position: [650, 0, 800]}\n"
         "task:\n"
         "  hand: right\n"
         "  goal: [600, -150, 900]\n"
         "stack:\n"
         "  collision: {plugin: " +
         collision_plugin + "}\n";
}

TEST(CliStudy, YamlSyntaxErrorIsBadInputWithFileAndLine) {
  ScratchDir dir;
  const std::string study = dir.write("broken.yaml", "study: broken\nscene:\n  obstacles: [\n    {name: a\n").string();
  for (const std::string command : {"validate", "run"}) {
    const CliResult r = runCli({command, study});
    EXPECT_EQ(r.status, kBadInput) << command << ": " << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(escapeRegex(study) + ":[0-9]+"))) << r.output;
  }
}

TEST(CliStudy, UnknownPluginIsBadInputWithTheListAndTheNearestName) {
  ScratchDir dir;
  const std::string study = dir.write("typo.yaml", smallStudy("dummyy")).string();
  const CliResult r = runCli({"validate", study}, {{"NARROWGAP_PLUGIN_PATH", fixturePluginPath()}});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("stack.collision.plugin: unknown collision plugin 'dummyy'; available: "));
  EXPECT_THAT(r.output, HasSubstr("did you mean dummy?"));
  EXPECT_THAT(r.output, HasSubstr(study + ":"));  // where the plugin was named
}

TEST(CliStudy, UnknownPluginThroughSetIsBadInput) {
  const CliResult r = runCli({"validate", defaultStudy().string(), "--set", "stack.planner.plugin=omple"});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("unknown planner plugin 'omple'"));
  EXPECT_THAT(r.output, HasSubstr("did you mean ompl?"));
}

TEST(CliStudy, UnknownSetKeyIsBadInput) {
  const CliResult r = runCli({"validate", defaultStudy().string(), "--set", "parameters.theta_stepp=10"});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("theta_stepp"));
}

TEST(CliStudy, EveryShippedStudyValidates) {
  const auto studies = shippedStudies();
  ASSERT_FALSE(studies.empty()) << "no configs/studies/*.yaml";
  for (const auto& study : studies) {
    const CliResult r = runCli({"validate", study.string()});
    EXPECT_EQ(r.status, 0) << study << ": " << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(escapeRegex(study.string()) +
                                                       R"(: ok \([0-9]+ obstacles?, stack [a-z_]+/[a-z_]+/[a-z_]+\))")))
        << r.output;
  }
}

TEST(CliStudy, RunWritesToOutAndItsExitStatusMatchesTheResult) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  const CliResult r = runCli({"run", defaultStudy().string(), "--out", out.string(), "--quiet"});
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.status << ": " << r.output;
  std::ifstream in(out / "result.json");
  ASSERT_TRUE(in.good()) << "no result.json in --out: " << r.output;
  const nlohmann::json result = nlohmann::json::parse(in);
  EXPECT_EQ(result.at("status").get<std::string>(), r.status == 0 ? "success" : "no_plan");
  EXPECT_EQ(result.at("study").get<std::string>(), "engine_bay_pipes");
}

// Without --quiet, the summary ends with the result folder and the time it
// took to write it (the planning stages are in result.json's timing; the
// writing cannot be, result.json being one of the files written).
TEST(CliStudy, TheSummaryNamesTheResultFolderAndTheTimeToWriteIt) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  const CliResult r = runCli({"run", defaultStudy().string(), "--out", out.string(), "--set",
                              "parameters.theta_step=15", "--set", "parameters.n1=4", "--set", "parameters.n2=40"});
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.status << ": " << r.output;
  EXPECT_THAT(r.output, ::testing::ContainsRegex("result +[^\n]*result \\(written in [0-9]+\\.[0-9]{3} s\\)\n"));
}

// A sphere path the planner's time limit cut is no verdict on the gap: its
// own exit status (4), status "error" with the reason, never "no_plan". The
// slot's route needs a search (the straight way is blocked by the panel),
// which one microsecond cannot finish.
TEST(CliStudy, ASpherePathCutByTheTimeLimitIsNoVerdict) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  const fs::path study = fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "tests" / "panel_horizontal_slot_35.yaml";
  const CliResult r = runCli(
      {"run", study.string(), "--out", out.string(), "--quiet", "--set", "stack.planner.options.time_limit=0.000001"});
  ASSERT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("no verdict: "), std::string::npos) << r.output;
  std::ifstream in(out / "result.json");
  ASSERT_TRUE(in.good()) << "no result.json in --out: " << r.output;
  const nlohmann::json result = nlohmann::json::parse(in);
  EXPECT_EQ(result.at("status").get<std::string>(), "error");
  EXPECT_FALSE(result.at("success").get<bool>());
  const std::string reason = result.at("reason").get<std::string>();
  EXPECT_NE(reason.find("cut by the planner's time limit"), std::string::npos) << reason;
  EXPECT_NE(reason.find("stack.planner.options.time_limit"), std::string::npos) << reason;
  EXPECT_EQ(result.at("sphere_path").at("status").get<std::string>(), "time_limit");
}

TEST(CliStudy, CompareWritesTheTableCsvAndOmplLogForEveryStackAndSeed) {
  ScratchDir dir;
  const fs::path out = dir.path() / "comparison";
  const CliResult r = runCli({"compare", defaultStudy().string(), "--stacks", "fcl/ceres/ompl,fcl/gradient/ompl",
                              "--runs", "2", "--out", out.string(), "--set", "parameters.theta_step=15", "--set",
                              "parameters.n1=4", "--set", "parameters.n2=40", "--set", "parameters.threads=2"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("fcl/gradient/ompl"));

  std::ifstream json_in(out / "comparison.json");
  ASSERT_TRUE(json_in.good()) << r.output;
  const nlohmann::json table = nlohmann::json::parse(json_in);
  ASSERT_EQ(table.at("stacks").size(), 2u);
  ASSERT_EQ(table.at("runs").size(), 4u);
  for (const auto& stack : table.at("stacks")) {
    EXPECT_EQ(stack.at("runs").get<int>(), 2);
    EXPECT_EQ(stack.at("successes").get<int>(), 2) << stack.dump() << "\n" << r.output;
    EXPECT_GT(stack.at("time_s").at("median").get<double>(), 0.0);
  }
  for (const auto& run : table.at("runs")) {  // each run has its own result folder
    const std::string folder = run.at("stack").get<std::string>();
    const fs::path result = out / std::regex_replace(folder, std::regex("/"), "-") /
                            ("seed" + std::to_string(run.at("seed").get<int>())) / "result.json";
    EXPECT_TRUE(fs::exists(result)) << result;
  }

  std::ifstream csv(out / "comparison.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "stack,seed,status,time_s,insertion_depth,goal_clearance,min_clearance,reason");

  // The OMPL benchmark log: each stack a planner with its two runs
  // (the grammar itself is checked in run_benchmark_log_test).
  std::ifstream log_in(out / "comparison.log");
  const std::string log((std::istreambuf_iterator<char>(log_in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(log, HasSubstr("Experiment engine_bay_pipes\n"));
  EXPECT_THAT(log, HasSubstr("2 runs per planner\n"));
  EXPECT_THAT(log, HasSubstr("2 planners\nfcl/ceres/ompl\n"));
  EXPECT_THAT(log, HasSubstr("\nfcl/gradient/ompl\n"));
  EXPECT_TRUE(std::regex_search(log, std::regex("7 properties for each run\ntime REAL\nsolved BOOLEAN\n")));
  const std::regex two_runs("\n2 runs\n");
  EXPECT_EQ(std::distance(std::sregex_iterator(log.begin(), log.end(), two_runs), std::sregex_iterator()), 2);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << "left behind: " << entry.path();
  }
}

}  // namespace
}  // namespace narrowgap::test
