// `narrowgap compare STUDY.yaml --stacks a/b/c,d/e/f [--runs N] [--out DIR] [--force] [--set KEY=VALUE ...]`
#include <unistd.h>
#include <iostream>
#include <memory>

#include "commands.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap::cli {

namespace {

struct CompareArguments {
  std::string study_file;
  std::vector<std::string> overrides;
  std::vector<std::string> stacks;
  int runs = 1;
  std::string out;
  bool force = false;
  bool quiet = false;
};

int compareCommand(const CompareArguments& args) {
  installInterruptHandlers();
  const Study study = loadStudyFile(args.study_file, args.overrides);
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  CompareSettings settings;
  settings.stacks = args.stacks;
  settings.runs = args.runs;
  settings.output_dir = resolveOutputDir(study, args.out);
  settings.force = args.force;
  settings.quiet = args.quiet;
  settings.log = &std::cout;
  settings.progress = &std::cerr;
  settings.progress_terminal = isatty(STDERR_FILENO) != 0;
  compareStacks(study, registry, settings);
  return kExitPlanFound;
}

}  // namespace

Subcommand addCompareCommand(CLI::App& parent) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* app = parent.add_subcommand("compare", "Run a study on several plugin stacks and tabulate them");
  addStudyArguments(*app, args->study_file, args->overrides);
  app->add_option("--stacks", args->stacks,
                  "Comma-separated collision/ik/planner stacks, e.g. fcl/ceres/ompl,ode/gradient/ompl")
      ->required()
      ->delimiter(',')
      ->type_name("STACKS");
  app->add_option("--runs", args->runs, "Seeds per stack: seed, seed + 1, ...")
      ->check(CLI::Range(1, 1000000))
      ->type_name("N");
  addOutputArguments(*app, args->out, args->force, "comparison");
  app->add_flag("--quiet,-q", args->quiet, "No progress bar, no per-run lines, no table");
  return {app, [args] { return compareCommand(*args); }};
}

}  // namespace narrowgap::cli
