#include "stack_runs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "narrowgap/error.h"

namespace narrowgap::stack_runs {

using nlohmann::json;

StackName parseStack(const std::string& text, const std::string& key) {
  std::stringstream in(text);
  std::vector<std::string> parts;
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  if (parts.size() != 3 || std::any_of(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); })) {
    throw InputError("", 0, key,
                     "expected collision/ik/planner plugin names such as fcl/ceres/ompl, got '" + text + "'");
  }
  return {parts[0], parts[1], parts[2]};
}

StackName stackOf(const Study& study) {
  return {study.stack.collision.plugin, study.stack.ik.plugin, study.stack.planner.plugin};
}

void requireStacks(const std::vector<StackName>& stacks, const PluginRegistry& registry, const std::string& key) {
  for (const auto& s : stacks) {
    registry.require(PluginKind::kCollision, s.collision, {key, 0});
    registry.require(PluginKind::kIk, s.ik, {key, 0});
    registry.require(PluginKind::kPlanner, s.planner, {key, 0});
  }
}

Study withStack(const Study& study, const StackName& stack, std::uint64_t seed) {
  Study s = study;
  const auto swap = [](StackEntry& entry, const std::string& plugin) {
    if (entry.plugin != plugin) entry = StackEntry{plugin, {}, entry.where};
  };
  swap(s.stack.collision, stack.collision);
  swap(s.stack.ik, stack.ik);
  swap(s.stack.planner, stack.planner);
  s.parameters.seed = seed;
  return s;
}

std::optional<double> number(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? std::optional<double>(j[key].get<double>()) : std::nullopt;
}

ResultNumbers resultNumbers(const json& result) {
  ResultNumbers r;
  r.status = result.value("status", "error");
  r.reason = result.value("reason", "");
  if (result.contains("timing") && result["timing"].is_object()) r.time_s = number(result["timing"], "total");
  r.depth_mm = number(result, "insertion_depth");
  r.goal_clearance_mm = number(result, "goal_clearance");
  r.min_clearance_mm = number(result, "min_signed_distance");
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

json statsJson(const std::vector<double>& v) {
  if (v.empty()) return {{"median", nullptr}, {"min", nullptr}, {"max", nullptr}};
  return {{"median", median(v)},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())}};
}

std::string isoTimeNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::ostringstream s;
  s << std::put_time(&utc, "%Y-%m-%dT%H:%M:%S");
  return s.str();
}

}  // namespace narrowgap::stack_runs
