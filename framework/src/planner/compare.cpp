// `narrowgap compare`: one study on several backend stacks, N seeds each.
// Each run writes its own result folder; the table is built from those
// result.json files, so it reports exactly what users' scripts would read.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "narrowgap/error.h"
#include "narrowgap/planner/progress.h"
#include "narrowgap/planner/study_runner.h"
#include "narrowgap/report/html_report.h"

namespace narrowgap {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct StackName {
  std::string collision, ik, planner;
  std::string label() const { return collision + "/" + ik + "/" + planner; }
  std::string folder() const { return collision + "-" + ik + "-" + planner; }
};

StackName parseStack(const std::string& text) {
  StackName s;
  std::stringstream in(text);
  std::vector<std::string> parts;
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  if (parts.size() != 3 || std::any_of(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); })) {
    throw InputError("", 0, "--stacks", "expected collision/ik/planner plugin names such as fcl/ceres/ompl, got '" +
                                            text + "'");
  }
  return {parts[0], parts[1], parts[2]};
}

// The study with another stack: options are kept where the plugin is the
// study's own, dropped otherwise (they belong to that plugin).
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

struct RunRow {
  std::string stack;
  std::string folder;  // the run's result folder, relative to the comparison's
  std::uint64_t seed = 0;
  std::string status;
  std::string reason;
  double time_s = 0.0;
  std::optional<double> depth, goal_clearance, min_clearance;
};

std::optional<double> number(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? std::optional<double>(j[key].get<double>()) : std::nullopt;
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

std::string cell(const json& stats, int precision) {
  if (stats["median"].is_null()) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << stats["median"].get<double>() << " ["
    << stats["min"].get<double>() << ", " << stats["max"].get<double>() << "]";
  return s.str();
}

}  // namespace

void compareStacks(const Study& study, const PluginRegistry& registry, const CompareSettings& settings) {
  if (settings.stacks.empty()) throw InputError("", 0, "--stacks", "expected at least one stack, got none");
  if (settings.runs < 1) {
    throw InputError("", 0, "--runs", "expected a whole number >= 1, got " + std::to_string(settings.runs));
  }
  std::vector<StackName> stacks;
  for (const auto& text : settings.stacks) stacks.push_back(parseStack(text));
  for (const auto& s : stacks) {  // unknown plugins are bad input, before anything runs
    registry.require(PluginKind::kCollision, s.collision, "--stacks");
    registry.require(PluginKind::kIk, s.ik, "--stacks");
    registry.require(PluginKind::kPlanner, s.planner, "--stacks");
  }
  std::ostream* log = settings.quiet ? nullptr : settings.log;

  std::vector<RunRow> rows;
  json table = json::array();
  std::ostream* progress = settings.quiet ? nullptr : settings.progress;
  // On a terminal each run's angle bar names the run; plain logs get a line per quarter of the runs too.
  ProgressBar bar(settings.progress_terminal ? nullptr : progress, false, "compare runs");
  const int all_runs = static_cast<int>(stacks.size()) * settings.runs;
  int runs_done = 0;
  for (const StackName& stack : stacks) {
    std::vector<double> times, depths, goal_clearances, min_clearances;
    int successes = 0;
    for (int r = 0; r < settings.runs; ++r) {
      const std::uint64_t seed = study.parameters.seed + static_cast<std::uint64_t>(r);
      const Study s = withStack(study, stack, seed);
      RunSettings run;
      run.output_dir = settings.output_dir / stack.folder() / ("seed" + std::to_string(seed));
      run.progress = progress;
      run.progress_terminal = settings.progress_terminal;
      run.progress_label = "run " + std::to_string(runs_done + 1) + "/" + std::to_string(all_runs) + " " + stack.label() +
                           " seed " + std::to_string(seed) + ": ";
      RunRow row{stack.label(), (fs::path(stack.folder()) / ("seed" + std::to_string(seed))).generic_string(), seed, "error", "", 0.0, {}, {}, {}};
      const auto start = std::chrono::steady_clock::now();
      try {
        runStudy(s, registry, run);
        std::ifstream in(run.output_dir / "result.json");
        const json result = json::parse(in);
        row.status = result.value("status", "error");
        row.reason = result.value("reason", "");
        row.depth = number(result, "insertion_depth");
        row.goal_clearance = number(result, "goal_clearance");
        row.min_clearance = number(result, "min_signed_distance");
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        row.reason = e.what();
      }
      row.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (log) *log << stack.label() << " seed " << seed << ": " << row.status << " in " << row.time_s << " s\n";
      times.push_back(row.time_s);
      if (row.status == "success") {
        ++successes;
        if (row.depth) depths.push_back(*row.depth);
        if (row.goal_clearance) goal_clearances.push_back(*row.goal_clearance);
        if (row.min_clearance) min_clearances.push_back(*row.min_clearance);
      }
      rows.push_back(row);
      bar.update(++runs_done, all_runs, "(" + stack.label() + " seed " + std::to_string(seed) + ": " + row.status + ")");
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

  std::filesystem::create_directories(settings.output_dir);
  json runs = json::array();
  std::ostringstream csv;
  csv << "stack,seed,status,time_s,insertion_depth,goal_clearance,min_clearance,reason\n";
  const auto opt = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string(); };
  for (const RunRow& r : rows) {
    runs.push_back({{"stack", r.stack},
                    {"seed", r.seed},
                    {"status", r.status},
                    {"reason", r.reason},
                    {"time_s", r.time_s},
                    {"insertion_depth", r.depth ? json(*r.depth) : json(nullptr)},
                    {"goal_clearance", r.goal_clearance ? json(*r.goal_clearance) : json(nullptr)},
                    {"min_clearance", r.min_clearance ? json(*r.min_clearance) : json(nullptr)},
                    {"result_dir", r.folder},
                    {"report", fs::exists(settings.output_dir / r.folder / "report.html") ? json(r.folder + "/report.html") : json(nullptr)}});
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    csv << r.stack << ',' << r.seed << ',' << r.status << ',' << r.time_s << ',' << opt(r.depth) << ','
        << opt(r.goal_clearance) << ',' << opt(r.min_clearance) << ",\"" << reason << "\"\n";
  }
  const json comparison = {{"study", study.name}, {"stacks", table}, {"runs", runs}};
  std::ofstream(settings.output_dir / "comparison.json") << comparison.dump(2) << "\n";
  std::ofstream(settings.output_dir / "comparison.csv") << csv.str();
  std::ofstream(settings.output_dir / "comparison.html", std::ios::binary) << comparisonHtml(comparison);

  if (log) {
    std::ostringstream out;
    out << std::left << std::setw(24) << "stack" << std::setw(10) << "success" << std::setw(26) << "time s [min, max]"
        << std::setw(26) << "depth mm" << std::setw(26) << "goal clearance mm" << "min clearance mm\n";
    for (const json& t : table) {
      out << std::setw(24) << t["stack"].get<std::string>() << std::setw(10)
          << (std::to_string(t["successes"].get<int>()) + "/" + std::to_string(t["runs"].get<int>())) << std::setw(26)
          << cell(t["time_s"], 3) << std::setw(26) << cell(t["insertion_depth"], 1) << std::setw(26)
          << cell(t["goal_clearance"], 2) << cell(t["min_clearance"], 2) << "\n";
    }
    *log << out.str() << "table: " << (settings.output_dir / "comparison.json").string()
         << ", comparison.csv, comparison.html\n";
  }
}

}  // namespace narrowgap
