#include <cstdlib>
#include <system_error>

#include "commands.h"
#include "narrowgap/error.h"

namespace narrowgap::cli {

void addStudyArguments(CLI::App& command, std::string& study_file, std::vector<std::string>& overrides) {
  command.add_option("study", study_file, "The study file (YAML)")->required()->type_name("STUDY.yaml");
  // One KEY=VALUE per --set, so that `--set a=1 study.yaml` does not swallow the study.
  command
      .add_option("--set", overrides,
                  "Override a study key by its dotted path, the value read as YAML "
                  "(e.g. --set stack.collision.plugin=ode); repeatable")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->take_all();
}

void addOutputArguments(CLI::App& command, std::string& out, bool& force, const std::string& what) {
  command
      .add_option("--out", out,
                  "Output folder (default: the study's output.dir, else out/<study name>); it must be new, empty "
                  "or an earlier narrowgap " +
                      what)
      ->type_name("DIR");
  command.add_flag("--force", force,
                   "Write into a folder that holds other files too (narrowgap replaces only files it wrote itself)");
}

Study loadStudyFile(const std::string& study_file, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(study_file, ec)) throw InputError(study_file, 0, "", "no such study file");
  if (std::filesystem::is_directory(study_file, ec))
    throw InputError(study_file, 0, "", "is a folder, not a study file");
  return loadStudy(study_file, overrides);
}

void requireStackPlugins(const Study& study, const PluginRegistry& registry) {
  registry.require(PluginKind::kCollision, study.stack.collision.plugin, study.stack.collision.where);
  registry.require(PluginKind::kIk, study.stack.ik.plugin, study.stack.ik.where);
  registry.require(PluginKind::kPlanner, study.stack.planner.plugin, study.stack.planner.where);
}

namespace {

// "~" and "~/..." name the home folder, as in a shell (a study's output.dir,
// or a quoted --out, reaches us unexpanded).
std::filesystem::path expandHome(const std::string& path) {
  if (path != "~" && path.rfind("~/", 0) != 0) return path;
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return path;
  return std::filesystem::path(home) / path.substr(path.size() > 1 ? 2 : 1);
}

}  // namespace

std::filesystem::path resolveOutputDir(const Study& study, const std::string& out_flag) {
  if (!out_flag.empty()) return expandHome(out_flag);
  if (study.output_dir && !study.output_dir->empty()) return expandHome(study.output_dir->string());
  const std::string name = study.name.empty() ? study.file.stem().string() : study.name;
  // The name becomes one folder under out/: never "..", ".", or a path.
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw InputError(study.file.string(), 0, "study",
                     "the study's name '" + name +
                         "' cannot name its result folder out/<name> (it must not be empty, "
                         "'.' or '..', nor contain '/'); rename the study, or give output.dir or --out");
  }
  return std::filesystem::path("out") / name;
}

}  // namespace narrowgap::cli
