// Runs the built `narrowgap` and captures what it prints and its exit status.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace narrowgap::test {

struct CliResult {
  int status = -1;     // exit status, or -1 when the process did not exit normally
  std::string output;  // stdout and stderr, interleaved
};

// Environment changes for the child: a value sets the variable, nullopt unsets it.
using EnvChanges = std::map<std::string, std::optional<std::string>>;

// Runs `program` with `args`, in `cwd` when given. NARROWGAP_PLUGIN_PATH is
// unset unless `env` sets it.
CliResult runProgram(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env = {},
                     const std::filesystem::path& cwd = {});

// Runs the built `narrowgap` (NARROWGAP_CLI).
inline CliResult runCli(const std::vector<std::string>& args, const EnvChanges& env = {},
                        const std::filesystem::path& cwd = {}) {
  return runProgram(NARROWGAP_CLI, args, env, cwd);
}

// A child still running, to send it signals: its stdout and stderr are read
// as they come.
class RunningProgram {
 public:
  RunningProgram(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env = {},
                 const std::filesystem::path& cwd = {});
  ~RunningProgram();  // kills the child if it still runs
  RunningProgram(const RunningProgram&) = delete;
  RunningProgram& operator=(const RunningProgram&) = delete;

  // Reads until the output so far contains `text`; false when the child ended
  // first or `guard_s` passed (a guard against a hung test, not a timing check).
  bool waitFor(const std::string& text, double guard_s = 300.0);
  void signal(int signal_number);
  // Reads the rest and waits for the end.
  CliResult finish();
  const std::string& output() const { return output_; }

 private:
  bool readSome(int timeout_ms);  // false at end of output
  int pid_ = -1;
  int fd_ = -1;
  bool ended_ = false;
  std::string output_;
};

// The fixture plugin folders, colon-separated, for NARROWGAP_PLUGIN_PATH.
std::string fixturePluginPath();

// A fresh folder, removed with its contents.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// The whole content of a file ("" when it cannot be read).
std::string readFile(const std::filesystem::path& file);
// The names in a folder, sorted.
std::vector<std::string> entries(const std::filesystem::path& dir);
// Fails the test for every result scratch (`.partial`) left anywhere under dir.
inline void expectNoScratch(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << "left behind: " << e.path();
  }
}

}  // namespace narrowgap::test
