// `narrowgap run STUDY.yaml [--out DIR] [--set KEY=VALUE ...] [--quiet]`
#include <iostream>
#include <memory>
#include <unistd.h>

#include "commands.h"
#include "narrowgap/planner/study_runner.h"

namespace narrowgap::cli {

namespace {

struct RunArguments {
  std::string study_file;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet = false;
};

int runCommand(const RunArguments& args) {
  const Study study = loadStudyFile(args.study_file, args.overrides);
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  requireStackPlugins(study, registry);
  RunSettings settings;
  settings.output_dir = resolveOutputDir(study, args.out);
  settings.quiet = args.quiet;
  settings.log = &std::cout;
  settings.progress = &std::cerr;
  settings.progress_terminal = isatty(STDERR_FILENO) != 0;
  const RunOutcome outcome = runStudy(study, registry, settings);
  const std::filesystem::path folder = outcome.output_dir.empty() ? settings.output_dir : outcome.output_dir;
  switch (outcome.status) {
    case RunStatus::kSuccess:
      if (!args.quiet) std::cout << "plan found; results in " << folder.string() << "\n";
      return kExitPlanFound;
    case RunStatus::kNoPlan:
      std::cerr << "no plan: " << outcome.reason << "; results in " << folder.string() << "\n";
      return kExitNoPlan;
    case RunStatus::kError:
      break;
  }
  std::cerr << "internal error: " << outcome.reason << "\n";
  return kExitInternalError;
}

}  // namespace

Subcommand addRunCommand(CLI::App& parent) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* app = parent.add_subcommand("run", "Plan a study and write its result folder");
  addStudyArguments(*app, args->study_file, args->overrides);
  app->add_option("--out", args->out, "Result folder (default: the study's output.dir, else out/<study name>)")
      ->type_name("DIR");
  app->add_flag("--quiet,-q", args->quiet, "No progress bar, no summary");
  return {app, [args] { return runCommand(*args); }};
}

}  // namespace narrowgap::cli
