// Runs the built `narrowgap` and captures what it prints and its exit status.
#pragma once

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

// Runs `program` with `args`. NARROWGAP_PLUGIN_PATH is unset unless `env` sets it.
CliResult runProgram(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env = {});

// Runs the built `narrowgap` (NARROWGAP_CLI).
inline CliResult runCli(const std::vector<std::string>& args, const EnvChanges& env = {}) {
  return runProgram(NARROWGAP_CLI, args, env);
}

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

}  // namespace narrowgap::test
