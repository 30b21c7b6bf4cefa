// The subcommands of `narrowgap`. Each add*Command registers its options on
// the parent app and returns the action to run once parsing succeeded; the
// action returns the exit status and lets InputError and other exceptions
// escape to main(), which maps them.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap::cli {

// Exit statuses, as in docs/STUDY_FORMAT.md.
inline constexpr int kExitPlanFound = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoPlan = 3;
inline constexpr int kExitTimeLimit = 4;  // a time limit cut the run short: no verdict

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Subcommand addRunCommand(CLI::App& parent);
Subcommand addValidateCommand(CLI::App& parent);
Subcommand addPluginsCommand(CLI::App& parent);
Subcommand addCompareCommand(CLI::App& parent);
Subcommand addBatchCommand(CLI::App& parent);

// Shared by the study commands (common.cpp).

// Registers the positional STUDY.yaml and the repeatable --set KEY=VALUE.
void addStudyArguments(CLI::App& command, std::string& study_file, std::vector<std::string>& overrides);

// --out DIR and --force, as `run` and `compare` take them; `what` names what
// an earlier folder must hold to be written over ("result", "comparison").
void addOutputArguments(CLI::App& command, std::string& out, bool& force, const std::string& what);

// Loads the study; a missing file is bad input like any other.
Study loadStudyFile(const std::string& study_file, const std::vector<std::string>& overrides);

// Checks that the study's stack plugins exist, naming the study's file and line
// of each entry when one does not (the creation calls cannot know the line).
void requireStackPlugins(const Study& study, const PluginRegistry& registry);

// --out if given, else the study's output.dir, else out/<study name> ("~"
// expanded to $HOME). A study name that is not one plain folder name is bad
// input (InputError).
std::filesystem::path resolveOutputDir(const Study& study, const std::string& out_flag);

}  // namespace narrowgap::cli
