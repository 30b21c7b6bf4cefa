// `narrowgap plugins`: found plugins by kind, refused files with reasons.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The output line that starts with "  <file>:", or empty.
std::string lineFor(const std::string& output, const std::string& file) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  " + file + ":", 0) == 0) return line;
  }
  return {};
}

std::string fixtureFolder(int i) {
  const std::string path = fixturePluginPath();
  const std::size_t colon = path.find(':');
  return i == 0 ? path.substr(0, colon) : path.substr(colon + 1);
}

TEST(CliPlugins, ListsPluginsFromNarrowgapPluginPathAndTheRefusedFilesWithReasons) {
  ScratchDir extra;
  const std::string garbage = extra
                                  .write("libnarrowgap_collision_text.so",
                                         "plain text pretending to be a plugin, long enough for an ELF header\n")
                                  .string();
  // A copy of a real plugin cut in half: dlopen of it used to kill the host with SIGBUS.
  std::ifstream real(fixtureFolder(0) + "/libnarrowgap_ik_dummy.so", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(real), std::istreambuf_iterator<char>()};
  const std::string truncated = extra.write("libnarrowgap_ik_truncated.so", bytes.substr(0, bytes.size() / 2)).string();
  const CliResult r =
      runCli({"plugins"}, {{"NARROWGAP_PLUGIN_PATH", fixturePluginPath() + ":" + extra.path().string()}});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("collision plugins:"));
  EXPECT_THAT(r.output, HasSubstr("ik plugins:"));
  EXPECT_THAT(r.output, HasSubstr("planner plugins:"));
  const std::string fixtures = fixtureFolder(0);
  // Name, version, summary and file in columns (their widths follow the longest entries).
  const std::regex listed("\n  dummy +1\\.0\\.0 +test fixture: a world without obstacles +" +
                          std::regex_replace(fixtures, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          "/libnarrowgap_collision_dummy\\.so\n");
  EXPECT_TRUE(std::regex_search(r.output, listed)) << r.output;
  EXPECT_THAT(r.output, HasSubstr(fixtures + "/libnarrowgap_ik_dummy.so"));
  EXPECT_THAT(r.output, HasSubstr(fixtures + "/libnarrowgap_planner_dummy.so"));
  EXPECT_THAT(r.output, HasSubstr("refused:"));

  const auto reason = [&](const std::string& file) { return lineFor(r.output, file); };
  EXPECT_THAT(reason(fixtures + "/libnarrowgap_collision_api_two.so"), HasSubstr("built against plugin API 2."));
  EXPECT_THAT(reason(fixtures + "/libnarrowgap_collision_newer_minor.so"), HasSubstr("newer than this host's"));
  EXPECT_THAT(reason(fixtures + "/libnarrowgap_collision_odd_kind.so"), HasSubstr("unknown kind"));
  EXPECT_THAT(reason(fixtures + "/libnarrowgap_collision_no_factory.so"), HasSubstr("no create_collision factory"));
  EXPECT_THAT(reason(fixtures + "/libnarrowgap_collision_plain.so"), HasSubstr("no entry point"));
  EXPECT_THAT(reason(fixtureFolder(1) + "/libnarrowgap_collision_dummy.so"),
              HasSubstr("shadowed by " + fixtures + "/libnarrowgap_collision_dummy.so"));
  EXPECT_THAT(reason(garbage), HasSubstr("not an ELF shared library"));
  EXPECT_THAT(reason(truncated), HasSubstr("truncated or corrupt ELF file"));
  // The search path is listed, the extra folder last.
  EXPECT_THAT(r.output, HasSubstr("  " + extra.path().string() + "\n"));
}

TEST(CliPlugins, TestFixturesAreNotInTheRealPluginFolder) {
  const CliResult r = runCli({"plugins"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("test fixture")));
}

// An installed copy (bin/narrowgap, lib/libnarrowgap_app, plugins in
// lib/narrowgap/plugins) finds its own plugins through the library's place,
// and does not load the build tree's.
TEST(CliPlugins, AnInstalledCopyLoadsThePluginsNextToItsAppLibrary) {
  namespace fs = std::filesystem;
  ScratchDir prefix;
  fs::create_directories(prefix.path() / "bin");
  fs::create_directories(prefix.path() / "lib" / "narrowgap" / "plugins");
  fs::copy_file(NARROWGAP_CLI, prefix.path() / "bin" / "narrowgap");
  fs::copy_file(NARROWGAP_APP_LIBRARY, prefix.path() / "lib" / NARROWGAP_APP_SONAME);
  const fs::path plugin = prefix.path() / "lib" / "narrowgap" / "plugins" / "libnarrowgap_ik_dummy.so";
  fs::copy_file(fs::path(fixtureFolder(0)) / "libnarrowgap_ik_dummy.so", plugin);
  // The copied executable still carries the build tree's RUNPATH; LD_LIBRARY_PATH wins over it.
  const CliResult r = runProgram((prefix.path() / "bin" / "narrowgap").string(), {"plugins"},
                                 {{"LD_LIBRARY_PATH", (prefix.path() / "lib").string()}});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dummy  1.0.0  test fixture: converges at once  " + plugin.string()));
  EXPECT_THAT(r.output, Not(HasSubstr(NARROWGAP_BINARY_DIR "/")));
}

}  // namespace
}  // namespace narrowgap::test
