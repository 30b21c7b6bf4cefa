// Running studies: the entry points of the `narrowgap run`, `validate` and
// `compare` commands. The command line parses arguments and maps outcomes to
// exit statuses; everything else happens here.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

enum class RunStatus { kSuccess, kNoPlan, kError };

struct RunSettings {
  std::filesystem::path output_dir;  // where the result folder goes (already resolved by the caller)
  bool quiet = false;                // no progress or summary on `log`
  std::ostream* log = nullptr;       // progress and the one-screen summary; null for none
};

struct RunOutcome {
  RunStatus status = RunStatus::kError;
  std::string reason;                // why, when not kSuccess
  std::filesystem::path output_dir;  // the result folder written
};

// Checks what can be checked without planning: the plugins exist and accept
// their options, the manikin builds and the joint overrides name its joints,
// the goal is not inside an obstacle, the start is collision free. Throws
// InputError naming the file, line and key.
void validateStudy(const Study& study, const PluginRegistry& registry);

// Validates, plans and writes the result folder (result.json, trajectory.csv,
// study.effective.yaml). Throws InputError for bad input, before anything is
// written; "no plan" is an outcome, with its reason in the result folder.
RunOutcome runStudy(const Study& study, const PluginRegistry& registry, const RunSettings& settings);

struct CompareSettings {
  std::vector<std::string> stacks;   // "collision/ik/planner", e.g. "fcl/ceres/ompl"
  int runs = 1;                      // seeds per stack: seed, seed + 1, ...
  std::filesystem::path output_dir;  // comparison.json, comparison.csv and one folder per run
  bool quiet = false;
  std::ostream* log = nullptr;       // the table is printed here
};

// Runs the study on each stack, `runs` seeds each, and writes the table.
// Throws InputError for a malformed stack name or an unknown plugin.
void compareStacks(const Study& study, const PluginRegistry& registry, const CompareSettings& settings);

}  // namespace narrowgap
