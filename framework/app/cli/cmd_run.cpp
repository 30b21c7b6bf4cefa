// `narrowgap run STUDY.yaml [--out DIR] [--force] [--set KEY=VALUE ...] [--quiet]`
#include <unistd.h>
#include <iostream>
#include <memory>

#include "commands.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/run/output_folder.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap::cli {

namespace {

struct RunArguments {
  std::string study_file;
  std::vector<std::string> overrides;
  std::string out;
  bool force = false;
  bool quiet = false;
};

int runCommand(const RunArguments& args) {
  installInterruptHandlers();
  const Study study = loadStudyFile(args.study_file, args.overrides);
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  requireStackPlugins(study, registry);
  RunSettings settings;
  settings.output_dir = resolveOutputDir(study, args.out);
  settings.force = args.force;
  settings.quiet = args.quiet;
  settings.log = &std::cout;
  settings.progress = &std::cerr;
  settings.progress_terminal = isatty(STDERR_FILENO) != 0;
  checkOutputFolder(settings.output_dir, OutputKind::kRun, args.force);  // refused before any planning
  RunOutcome outcome;
  try {
    outcome = runStudy(study, registry, settings);
  } catch (const Interrupted& stop) {
    throw Interrupted(stop.signalNumber(), std::string(stop.what()) + "; nothing was written to " +
                                               settings.output_dir.string() + " (what was there is unchanged)");
  }
  const std::filesystem::path folder = outcome.output_dir.empty() ? settings.output_dir : outcome.output_dir;
  if (interruptRequested()) {  // the stop came as the result was written: it is whole
    throw Interrupted(interruptSignal(), "interrupted by " + signalName(interruptSignal()) +
                                             " as the result was written; it is complete in " + folder.string());
  }
  switch (outcome.status) {
    case RunStatus::kSuccess:
      if (!args.quiet) std::cout << "plan found; results in " << folder.string() << "\n";
      return kExitPlanFound;
    case RunStatus::kNoPlan:
      std::cerr << "no plan: " << outcome.reason << "; results in " << folder.string() << "\n";
      return kExitNoPlan;
    case RunStatus::kTimeLimit:
      std::cerr << "no verdict: " << outcome.reason << "; results in " << folder.string() << "\n";
      return kExitTimeLimit;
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
  addOutputArguments(*app, args->out, args->force, "result");
  app->add_flag("--quiet,-q", args->quiet, "No progress bar, no summary");
  return {app, [args] { return runCommand(*args); }};
}

}  // namespace narrowgap::cli
