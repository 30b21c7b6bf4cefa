// `narrowgap batch STUDY.yaml... [--stacks a/b/c,...] [--seeds N] [--jobs N] [--threads N] [--out DIR] [--force]
//  [--set KEY=VALUE ...]`
#include <unistd.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap::cli {

namespace {

struct BatchArguments {
  std::vector<std::string> study_files;
  std::vector<std::string> overrides;
  std::vector<std::string> stacks;
  int seeds = 1;
  int jobs = 0;
  int threads = 1;
  std::string out = "out/batch";
  bool force = false;
  bool quiet = false;
};

int batchCommand(const BatchArguments& args) {
  installInterruptHandlers();
  std::vector<Study> studies;
  for (const auto& file : args.study_files) studies.push_back(loadStudyFile(file, args.overrides));
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  BatchSettings settings;
  settings.stacks = args.stacks;
  settings.seeds = args.seeds;
  settings.jobs = args.jobs;
  settings.case_threads = args.threads;
  settings.output_dir = args.out;
  settings.force = args.force;
  settings.quiet = args.quiet;
  settings.log = &std::cout;
  settings.progress = &std::cerr;
  settings.progress_terminal = isatty(STDERR_FILENO) != 0;
  runBatch(studies, registry, settings);
  return kExitPlanFound;
}

}  // namespace

Subcommand addBatchCommand(CLI::App& parent) {
  auto args = std::make_shared<BatchArguments>();
  CLI::App* app = parent.add_subcommand(
      "batch", "Run many cases (study x stack x seed) on worker threads, each in its own folder, and tabulate them");
  app->add_option("studies", args->study_files, "The study files (YAML)")->required()->type_name("STUDY.yaml...");
  app->add_option("--set", args->overrides,
                  "Override a key of every study by its dotted path, the value read as YAML (e.g. --set "
                  "stack.collision.plugin=ode); repeatable")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->take_all();
  app->add_option("--stacks", args->stacks,
                  "Comma-separated collision/ik/planner stacks, e.g. fcl/ceres/ompl,ode/gradient/ompl (default: each "
                  "study's own)")
      ->delimiter(',')
      ->type_name("STACKS");
  app->add_option("--seeds", args->seeds, "Seeds per study and stack: the study's seed, seed + 1, ...")
      ->check(CLI::Range(1, 1000000))
      ->type_name("N");
  app->add_option("--jobs,-j", args->jobs, "Cases run at once (default: the machine's cores)")
      ->check(CLI::Range(0, 4096))
      ->type_name("N");
  app->add_option("--threads", args->threads, "parameters.threads of every case (default 1; 0: every core)")
      ->check(CLI::Range(0, 4096))
      ->type_name("N");
  app->add_option("--out", args->out,
                  "Output folder (default out/batch); it must be new, empty or an earlier narrowgap batch, whose "
                  "finished cases are kept and not run again")
      ->type_name("DIR");
  app->add_flag("--force", args->force,
                "Write into a folder that holds other files too (narrowgap replaces only files it wrote itself)");
  app->add_flag("--quiet,-q", args->quiet, "No progress bar, no per-case lines, no summary");
  return {app, [args] { return batchCommand(*args); }};
}

}  // namespace narrowgap::cli
