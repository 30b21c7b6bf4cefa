// Running studies: the entry points of the `narrowgap run`, `validate`,
// `compare` and `batch` commands. The command line parses arguments and maps outcomes to
// exit statuses; everything else happens here.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

// kTimeLimit: no plan, and a time limit cut a search short (the sphere
// path's), so the run gives no verdict; its result folder says which.
enum class RunStatus { kSuccess, kNoPlan, kError, kTimeLimit };

struct RunSettings {
  std::filesystem::path output_dir;  // where the result folder goes (already resolved by the caller)
  bool quiet = false;                // no progress or summary
  std::ostream* log = nullptr;       // the one-screen summary; null for none
  std::ostream* progress = nullptr;  // progress of the angle sweep (standard error); null for none
  bool progress_terminal = false;    // `progress` is a terminal: a bar redrawn in place, else plain lines
  std::string progress_label;        // put before each progress line, e.g. the compare run
  bool force = false;                // --force: write beside files narrowgap did not write (output_folder.h)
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
// study.effective.yaml, result.glb, report.html). Throws InputError for bad input, before anything is
// written, OutputError (an InputError) when the folder is not narrowgap's to write or cannot be written, and
// Interrupted (interrupt.h) when SIGINT or SIGTERM stopped it, writing nothing; "no plan" is an outcome,
// with its reason in the result folder.
RunOutcome runStudy(const Study& study, const PluginRegistry& registry, const RunSettings& settings);

struct CompareSettings {
  std::vector<std::string> stacks;   // "collision/ik/planner", e.g. "fcl/ceres/ompl"
  int runs = 1;                      // seeds per stack: seed, seed + 1, ...
  std::filesystem::path output_dir;  // comparison.json, comparison.csv and one folder per run
  bool quiet = false;
  std::ostream* log = nullptr;       // the table is printed here
  std::ostream* progress = nullptr;  // progress over the runs and their angle sweeps; null for none
  bool progress_terminal = false;    // as in RunSettings
  bool force = false;                // as in RunSettings
};

// Runs the study on each stack, `runs` seeds each, and writes the table.
// Throws InputError for a malformed stack name or an unknown plugin, OutputError as runStudy, and
// Interrupted naming the runs that were finished (their folders stay; the table is not written).
void compareStacks(const Study& study, const PluginRegistry& registry, const CompareSettings& settings);

struct BatchSettings {
  std::vector<std::string> stacks;   // "collision/ik/planner"; empty: each study's own stack
  int seeds = 1;                     // seeds per study and stack: the study's seed, seed + 1, ...
  int jobs = 0;                      // cases run at once, on worker threads; 0: the machine's cores
  int case_threads = 1;              // parameters.threads of every case
  std::filesystem::path output_dir;  // batch.json, batch.csv, batch.html and STUDY/STACK/seedN per case
  bool quiet = false;
  std::ostream* log = nullptr;       // a line per case and the summary; null for none
  std::ostream* progress = nullptr;  // the batch's progress bar; null for none
  bool progress_terminal = false;    // as in RunSettings
  bool force = false;                // as in RunSettings
};

struct BatchOutcome {
  int cases = 0;
  int succeeded = 0, no_plan = 0, time_limit = 0, errors = 0;
  int skipped = 0;  // complete from an earlier run of the batch, not run again
};

// Runs every case (study x stack x seed), each into its own result folder
// below settings.output_dir, `jobs` at a time, and writes the batch's table.
// A case whose folder holds a complete result of the same effective study is
// skipped; a case that fails with an error is recorded and the batch goes on.
// Throws InputError before anything runs (a malformed stack, an unknown
// plugin, two studies of one name, a folder that is not narrowgap's), and
// Interrupted on Ctrl-C once the running cases have stopped: every finished
// case stays in its folder, listed as narrowgap's, and the table is not
// written.
BatchOutcome runBatch(const std::vector<Study>& studies, const PluginRegistry& registry, const BatchSettings& settings);

}  // namespace narrowgap
