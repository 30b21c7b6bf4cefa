// `narrowgap validate STUDY.yaml [--set KEY=VALUE ...]`
#include <iostream>
#include <memory>

#include "commands.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap::cli {

namespace {

struct ValidateArguments {
  std::string study_file;
  std::vector<std::string> overrides;
};

int validateCommand(const ValidateArguments& args) {
  const Study study = loadStudyFile(args.study_file, args.overrides);
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  requireStackPlugins(study, registry);
  validateStudy(study, registry);
  const std::size_t n = study.scene.obstacles.size();
  std::cout << args.study_file << ": ok (" << n << (n == 1 ? " obstacle" : " obstacles") << ", stack "
            << study.stack.collision.plugin << "/" << study.stack.ik.plugin << "/" << study.stack.planner.plugin
            << ")\n";
  return kExitPlanFound;
}

}  // namespace

Subcommand addValidateCommand(CLI::App& parent) {
  auto args = std::make_shared<ValidateArguments>();
  CLI::App* app = parent.add_subcommand("validate", "Check a study without planning");
  addStudyArguments(*app, args->study_file, args->overrides);
  return {app, [args] { return validateCommand(*args); }};
}

}  // namespace narrowgap::cli
