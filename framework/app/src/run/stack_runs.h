// What `narrowgap compare` and `narrowgap batch` share: plugin stacks named
// on the command line, a study run on one, the numbers read back from a
// result.json, and medians. Private to framework/app/src/run.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/plugin/registry.h"
#include "narrowgap/study/study.h"

namespace narrowgap::stack_runs {

struct StackName {
  std::string collision, ik, planner;
  std::string label() const { return collision + "/" + ik + "/" + planner; }
  std::string folder() const { return collision + "-" + ik + "-" + planner; }
};

// "collision/ik/planner"; anything else is bad input naming `key` (--stacks).
StackName parseStack(const std::string& text, const std::string& key = "--stacks");
// The study's own stack.
StackName stackOf(const Study& study);
// Every plugin the stacks name is known: unknown ones are bad input naming `key`.
void requireStacks(const std::vector<StackName>& stacks, const PluginRegistry& registry, const std::string& key);

// The study with another stack and seed: options are kept where the plugin is
// the study's own, dropped otherwise (they belong to that plugin).
Study withStack(const Study& study, const StackName& stack, std::uint64_t seed);

// result.json's number at `key`, if it is one.
std::optional<double> number(const nlohmann::json& j, const char* key);

// What a table row takes from a run's result.json.
struct ResultNumbers {
  std::string status = "error";
  std::string reason;
  std::optional<double> time_s;  // timing.total
  std::optional<double> depth_mm, goal_clearance_mm, min_clearance_mm;
};
ResultNumbers resultNumbers(const nlohmann::json& result);
double median(std::vector<double> v);
// {median, min, max}, nulls when `v` is empty.
nlohmann::json statsJson(const std::vector<double>& v);
// UTC now, ISO 8601 to the second.
std::string isoTimeNow();

}  // namespace narrowgap::stack_runs
