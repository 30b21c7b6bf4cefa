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

}  // namespace
}  // namespace narrowgap::test
