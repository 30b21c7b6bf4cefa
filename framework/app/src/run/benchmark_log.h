// The runs of `narrowgap compare` in OMPL's benchmark log format, each stack
// as a "planner", so that OMPL's own tooling (ompl_benchmark_statistics.py,
// Planner Arena) reads them. The grammar is OMPL's "benchmark logfile format"
// (its doc/markdown/benchmark.md); per-run properties are named as OMPL names
// them, with the type as the name's last word ("time REAL").
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace narrowgap {

// One run of one stack, as `compare` tabulates it.
struct StackRun {
  std::string stack;  // "collision/ik/planner"
  std::uint64_t seed = 0;
  std::string status;  // "success", "no_plan" or "error"
  std::string reason;
  double time_s = 0.0;
  std::optional<double> depth_mm, goal_clearance_mm, min_clearance_mm;
  std::string folder;  // the run's result folder, relative to the comparison's
};

struct BenchmarkExperiment {
  std::string name;        // the study's name
  std::string host;        // empty: read from the machine
  std::string start_time;  // ISO 8601, e.g. 2026-12-13T13:14:06
  std::uint64_t seed = 0;  // the first run's seed
  int runs_per_stack = 0;
  double total_time_s = 0.0;
  std::string setup;  // free text, e.g. the study file and its parameters
};

// Writes the log: the experiment, then each stack in `stacks` order with its
// runs in `runs` order. Names and free text have their line breaks and ';'
// replaced so that the file stays parseable.
void writeOmplBenchmarkLog(std::ostream& out, const BenchmarkExperiment& experiment,
                           const std::vector<std::string>& stacks, const std::vector<StackRun>& runs);

// This machine's host name and CPU model, as the log's preamble gives them.
std::string hostName();
std::string cpuDescription();

}  // namespace narrowgap
