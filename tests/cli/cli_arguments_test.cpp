// Command-line parsing: help, version, and bad arguments (exit status 2).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

using ::testing::HasSubstr;

constexpr int kBadInput = 2;

TEST(CliArguments, HelpExitsZeroAndListsEveryCommand) {
  const CliResult r = runCli({"--help"});
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* command : {"run", "validate", "plugins", "compare"}) EXPECT_THAT(r.output, HasSubstr(command));
  EXPECT_THAT(r.output, HasSubstr("Exit status"));
}

TEST(CliArguments, EachCommandHasHelp) {
  for (const std::string command : {"run", "validate", "plugins", "compare"}) {
    const CliResult r = runCli({command, "--help"});
    EXPECT_EQ(r.status, 0) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("Usage: narrowgap " + command)) << command;
  }
  EXPECT_THAT(runCli({"run", "--help"}).output, HasSubstr("--out"));
  EXPECT_THAT(runCli({"run", "--help"}).output, HasSubstr("--set"));
  EXPECT_THAT(runCli({"compare", "--help"}).output, HasSubstr("--stacks"));
}

TEST(CliArguments, VersionPrintsTheProjectVersion) {
  const CliResult r = runCli({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr(NARROWGAP_TEST_VERSION));
}

TEST(CliArguments, NoCommandOrAnUnknownOneIsBadInput) {
  EXPECT_EQ(runCli({}).status, kBadInput);
  EXPECT_EQ(runCli({"plan-it"}).status, kBadInput);
}

TEST(CliArguments, MissingStudyArgumentIsBadInput) {
  for (const std::string command : {"run", "validate", "compare"}) {
    const CliResult r = runCli({command});
    EXPECT_EQ(r.status, kBadInput) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("study is required")) << command;
  }
}

TEST(CliArguments, MissingStudyFileIsBadInputNamingTheFile) {
  ScratchDir dir;
  const std::string missing = (dir.path() / "no-such-study.yaml").string();
  for (const std::vector<std::string>& args : {std::vector<std::string>{"run", missing},
                                               {"validate", missing},
                                               {"compare", missing, "--stacks", "fcl/ceres/ompl"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.status, kBadInput) << args[0] << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(missing + ": no such study file")) << args[0];
  }
}

TEST(CliArguments, UnknownOptionsAndBadValuesAreBadInput) {
  ScratchDir dir;
  const std::string study = dir.write("s.yaml", "study: s\n").string();
  EXPECT_EQ(runCli({"run", study, "--frobnicate"}).status, kBadInput);
  EXPECT_EQ(runCli({"run", study, "--set"}).status, kBadInput);
  EXPECT_EQ(runCli({"compare", study}).status, kBadInput);  // --stacks is required
  const CliResult r = runCli({"compare", study, "--stacks", "fcl/ceres/ompl", "--runs", "0"});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--runs"));
}

}  // namespace
}  // namespace narrowgap::test
