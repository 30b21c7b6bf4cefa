// `narrowgap compare`: one study on several backend stacks, N seeds each.
// Each run writes its own result folder; the table is built from those
// result.json files, so it reports exactly what users' scripts would read.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "benchmark_log.h"
#include "narrowgap/error.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/report/html_report.h"
#include "narrowgap/run/output_folder.h"
#include "narrowgap/run/progress.h"
#include "narrowgap/run/study_runner.h"
#include "stack_runs.h"

namespace narrowgap {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using namespace stack_runs;

std::string cell(const json& stats, int precision) {
  if (stats["median"].is_null()) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << stats["median"].get<double>() << " [" << stats["min"].get<double>()
    << ", " << stats["max"].get<double>() << "]";
  return s.str();
}

// What a stop leaves: the runs finished, each in its folder, and no table.
[[noreturn]] void stopWithFinished(const Interrupted& stop, const std::vector<StackRun>& rows, int all_runs,
                                   const fs::path& dir) {
  std::string text = stop.what();
  text += "; finished " + std::to_string(rows.size()) + " of " + std::to_string(all_runs) + " runs";
  if (!rows.empty()) {
    text += " (";
    constexpr std::size_t kNamed = 12;  // the rest are in their folders
    for (std::size_t i = 0; i < std::min(rows.size(), kNamed); ++i) {
      text += (i ? ", " : "") + rows[i].stack + " seed " + std::to_string(rows[i].seed) + " " + rows[i].status;
    }
    if (rows.size() > kNamed) text += " and " + std::to_string(rows.size() - kNamed) + " more";
    text += "), each in its folder under " + dir.string();
  }
  text += "; the table (comparison.json, .csv, .log, .html) was not written";
  throw Interrupted(stop.signalNumber(), text);
}

// The stacks of --stacks, every plugin they name known: unknown plugins are
// bad input, found before anything runs.
std::vector<StackName> checkedStacks(const CompareSettings& settings, const PluginRegistry& registry) {
  if (settings.stacks.empty()) throw InputError("", 0, "--stacks", "expected at least one stack, got none");
  if (settings.runs < 1) {
    throw InputError("", 0, "--runs", "expected a whole number >= 1, got " + std::to_string(settings.runs));
  }
  std::vector<StackName> stacks;
  for (const auto& text : settings.stacks) stacks.push_back(parseStack(text));
  requireStacks(stacks, registry, "--stacks");
  return stacks;
}

// The runs so far, and what each run needs to know of the comparison.
struct CompareProgress {
  const CompareSettings& settings;
  std::ostream* progress;  // the runs' angle bars, none when quiet
  std::vector<StackRun> rows;
  int all_runs = 0;
  int runs_done = 0;
};

// One run of `stack` with seed `seed`, in its own result folder below the
// comparison's. A failure of the run is its row's reason; bad input and a
// stop end the comparison (a stop after writing what is finished).
StackRun runOnce(const Study& study, const PluginRegistry& registry, const StackName& stack, std::uint64_t seed,
                 const CompareProgress& p) {
  const CompareSettings& settings = p.settings;
  const Study s = withStack(study, stack, seed);
  RunSettings run;
  run.output_dir = settings.output_dir / stack.folder() / ("seed" + std::to_string(seed));
  run.progress = p.progress;
  run.progress_terminal = settings.progress_terminal;
  run.force = settings.force;
  run.progress_label = "run " + std::to_string(p.runs_done + 1) + "/" + std::to_string(p.all_runs) + " " +
                       stack.label() + " seed " + std::to_string(seed) + ": ";
  StackRun row;
  row.stack = stack.label();
  row.folder = (fs::path(stack.folder()) / ("seed" + std::to_string(seed))).generic_string();
  row.seed = seed;
  row.status = "error";
  const auto start = std::chrono::steady_clock::now();
  try {
    runStudy(s, registry, run);
    std::ifstream in(run.output_dir / "result.json");
    const json result = json::parse(in);
    const ResultNumbers numbers = resultNumbers(result);
    row.status = numbers.status;
    row.reason = numbers.reason;
    row.depth_mm = numbers.depth_mm;
    row.goal_clearance_mm = numbers.goal_clearance_mm;
    row.min_clearance_mm = numbers.min_clearance_mm;
  } catch (const InputError&) {
    throw;
  } catch (const Interrupted& stop) {
    stopWithFinished(stop, p.rows, p.all_runs, settings.output_dir);
  } catch (const std::exception& e) {
    row.reason = e.what();
  }
  row.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

// The per-run table: comparison.json's "runs", comparison.csv, and the run
// folders the marker lists.
struct RunsTable {
  json runs = json::array();
  std::string csv;
  std::vector<std::string> folders;
};

RunsTable runsTable(const std::vector<StackRun>& rows, const fs::path& output_dir) {
  RunsTable t;
  std::ostringstream csv;
  csv << "stack,seed,status,time_s,insertion_depth,goal_clearance,min_clearance,reason\n";
  const auto opt = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string(); };
  for (const StackRun& r : rows) {
    std::error_code ec;
    t.folders.push_back(r.folder);
    t.runs.push_back({{"stack", r.stack},
                      {"seed", r.seed},
                      {"status", r.status},
                      {"reason", r.reason},
                      {"time_s", r.time_s},
                      {"insertion_depth", r.depth_mm ? json(*r.depth_mm) : json(nullptr)},
                      {"goal_clearance", r.goal_clearance_mm ? json(*r.goal_clearance_mm) : json(nullptr)},
                      {"min_clearance", r.min_clearance_mm ? json(*r.min_clearance_mm) : json(nullptr)},
                      {"result_dir", r.folder},
                      {"report", fs::exists(output_dir / r.folder / "report.html", ec) ? json(r.folder + "/report.html")
                                                                                       : json(nullptr)}});
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    csv << r.stack << ',' << r.seed << ',' << r.status << ',' << r.time_s << ',' << opt(r.depth_mm) << ','
        << opt(r.goal_clearance_mm) << ',' << opt(r.min_clearance_mm) << ",\"" << reason << "\"\n";
  }
  t.csv = csv.str();
  return t;
}

// comparison.log: the runs as OMPL's benchmark log, for Planner Arena.
std::string benchmarkLog(const Study& study, const CompareSettings& settings, const std::string& started_at,
                         std::chrono::steady_clock::time_point started, const std::vector<StackName>& stacks,
                         const std::vector<StackRun>& rows) {
  std::vector<std::string> labels;
  labels.reserve(stacks.size());
  for (const StackName& stack : stacks) labels.push_back(stack.label());
  BenchmarkExperiment experiment;
  experiment.name = study.name;
  experiment.start_time = started_at;
  experiment.seed = study.parameters.seed;
  experiment.runs_per_stack = settings.runs;
  experiment.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  experiment.setup = "study " + study.name + " (" + study.file.string() + ")\nstacks";
  for (const StackName& stack : stacks) experiment.setup += " " + stack.label();
  std::ostringstream benchmark_log;
  writeOmplBenchmarkLog(benchmark_log, experiment, labels, rows);
  return benchmark_log.str();
}

// The per-stack table on the log, and where the files are.
void printTable(std::ostream& log, const json& table, const fs::path& output_dir) {
  std::ostringstream out;
  out << std::left << std::setw(24) << "stack" << std::setw(10) << "success" << std::setw(26) << "time s [min, max]"
      << std::setw(26) << "depth mm" << std::setw(26) << "goal clearance mm"
      << "min clearance mm\n";
  for (const json& t : table) {
    out << std::setw(24) << t["stack"].get<std::string>() << std::setw(10)
        << (std::to_string(t["successes"].get<int>()) + "/" + std::to_string(t["runs"].get<int>())) << std::setw(26)
        << cell(t["time_s"], 3) << std::setw(26) << cell(t["insertion_depth"], 1) << std::setw(26)
        << cell(t["goal_clearance"], 2) << cell(t["min_clearance"], 2) << "\n";
  }
  log << out.str() << "table: " << (output_dir / "comparison.json").string()
      << ", comparison.csv, comparison.html; OMPL benchmark log: comparison.log\n";
}

}  // namespace

void compareStacks(const Study& study, const PluginRegistry& registry, const CompareSettings& settings) {
  const std::vector<StackName> stacks = checkedStacks(settings, registry);
  std::ostream* log = settings.quiet ? nullptr : settings.log;
  const OutputFolder folder = openTableFolder(settings.output_dir, OutputKind::kCompare, settings.force);

  const auto started = std::chrono::steady_clock::now();
  const std::string started_at = isoTimeNow();
  CompareProgress p{
      settings, settings.quiet ? nullptr : settings.progress, {}, static_cast<int>(stacks.size()) * settings.runs, 0};
  json table = json::array();
  // On a terminal each run's angle bar names the run; plain logs get a line per quarter of the runs too.
  ProgressBar bar(settings.progress_terminal ? nullptr : p.progress, false, "compare runs");
  const auto stopIfAsked = [&](const char* during) {
    if (!interruptRequested()) return;
    try {
      throwIfInterrupted(during);
    } catch (const Interrupted& stop) {
      stopWithFinished(stop, p.rows, p.all_runs, settings.output_dir);
    }
  };
  for (const StackName& stack : stacks) {
    std::vector<double> times, depths, goal_clearances, min_clearances;
    int successes = 0;
    for (int r = 0; r < settings.runs; ++r) {
      stopIfAsked("compare, between runs");
      const std::uint64_t seed = study.parameters.seed + static_cast<std::uint64_t>(r);
      const StackRun row = runOnce(study, registry, stack, seed, p);
      if (log) *log << stack.label() << " seed " << seed << ": " << row.status << " in " << row.time_s << " s\n";
      times.push_back(row.time_s);
      if (row.status == "success") {
        ++successes;
        if (row.depth_mm) depths.push_back(*row.depth_mm);
        if (row.goal_clearance_mm) goal_clearances.push_back(*row.goal_clearance_mm);
        if (row.min_clearance_mm) min_clearances.push_back(*row.min_clearance_mm);
      }
      p.rows.push_back(row);
      bar.update(++p.runs_done, p.all_runs,
                 "(" + stack.label() + " seed " + std::to_string(seed) + ": " + row.status + ")");
    }
    table.push_back({{"stack", stack.label()},
                     {"runs", settings.runs},
                     {"successes", successes},
                     {"success_rate", static_cast<double>(successes) / settings.runs},
                     {"time_s", statsJson(times)},
                     {"insertion_depth", statsJson(depths)},
                     {"goal_clearance", statsJson(goal_clearances)},
                     {"min_clearance", statsJson(min_clearances)}});
  }

  const RunsTable runs = runsTable(p.rows, settings.output_dir);
  const std::string benchmark_log = benchmarkLog(study, settings, started_at, started, stacks, p.rows);
  const json comparison = {{"study", study.name}, {"stacks", table}, {"runs", runs.runs}};
  stopIfAsked("compare, before its table");
  finishTableFolder(folder, OutputKind::kCompare,
                    {{"comparison.json", comparison.dump(2) + "\n"},
                     {"comparison.csv", runs.csv},
                     {"comparison.log", benchmark_log},
                     {"comparison.html", comparisonHtml(comparison)}},
                    runs.folders);
  if (log) printTable(*log, table, settings.output_dir);
}

}  // namespace narrowgap
