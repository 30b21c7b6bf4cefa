// `narrowgap batch`: every case (study x stack x seed) on a pool of worker
// threads, each in its own result folder, and the batch's table built from
// those result.json files. Resumable: the folder's marker lists each case as
// it finishes, and a case whose folder holds a complete result of the same
// effective study is read back instead of run again.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "narrowgap/error.h"
#include "narrowgap/interrupt.h"
#include "narrowgap/report/html_report.h"
#include "narrowgap/run/output_folder.h"
#include "narrowgap/run/progress.h"
#include "narrowgap/run/study_runner.h"
#include "output_marker.h"
#include "stack_runs.h"

namespace narrowgap {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using namespace stack_runs;

struct Case {
  const Study* study = nullptr;
  StackName stack;
  std::uint64_t seed = 0;
  std::string folder;  // "STUDY/STACK/seedN", below the batch's folder
};

// One case's line of the table: its result.json's numbers, or status
// "error" and the reason when the run threw.
struct CaseRow : ResultNumbers {
  bool written = false;  // the case's result folder is there
  bool skipped = false;  // read back from an earlier run of the batch
};

// The cases of each verdict; a status that is none of them (an error) counts as an error.
struct Tally {
  int successes = 0, no_plan = 0, time_limit = 0, errors = 0;
  void add(const std::string& status) {
    if (status == "success") {
      ++successes;
    } else if (status == "no_plan") {
      ++no_plan;
    } else if (status == "time_limit") {
      ++time_limit;
    } else {
      ++errors;
    }
  }
};

// The row of a result folder, when it holds a complete result of `study`:
// narrowgap's marker says complete, result.json reads, and the effective
// study it wrote is the one this case would write.
std::optional<CaseRow> completedRow(const fs::path& dir, const Study& study) {
  const auto marker = output_internal::readMarker(dir);
  if (!marker || marker->kind != OutputKind::kRun || !marker->complete) return std::nullopt;
  std::ifstream effective(dir / "study.effective.yaml", std::ios::binary);
  std::ostringstream text;
  text << effective.rdbuf();
  if (!effective || text.str() != effectiveStudyYaml(study)) return std::nullopt;
  std::ifstream in(dir / "result.json", std::ios::binary);
  const json result = json::parse(in, nullptr, false);
  if (!result.is_object() || !result.contains("status") || !result["status"].is_string()) return std::nullopt;
  CaseRow row;
  static_cast<ResultNumbers&>(row) = resultNumbers(result);
  row.written = true;
  return row;
}

// The cases, in the order of the table: study by study, stack by stack, seed
// by seed. Two studies of one name, or a name that is not one plain folder
// name, are bad input: the name is the study's folder.
std::vector<Case> casesOf(const std::vector<Study>& studies, const std::vector<StackName>& stacks, int seeds) {
  std::vector<Case> cases;
  std::set<std::string> names;
  for (const Study& study : studies) {
    if (!output_internal::plainName(study.name) || study.name.front() == '.') {
      throw InputError(study.file.string(), 0, "name",
                       "expected a study name that is one plain folder name (the study's folder in the batch), got '" +
                           study.name + "'");
    }
    if (!names.insert(study.name).second) {
      throw InputError(study.file.string(), 0, "name",
                       "expected every study of a batch to have its own name (it names the study's folder), but '" +
                           study.name + "' is named twice");
    }
    const std::vector<StackName> own = {stackOf(study)};
    for (const StackName& stack : stacks.empty() ? own : stacks) {
      for (int k = 0; k < seeds; ++k) {
        const std::uint64_t seed = study.parameters.seed + static_cast<std::uint64_t>(k);
        cases.push_back({&study, stack, seed, study.name + "/" + stack.folder() + "/seed" + std::to_string(seed)});
      }
    }
  }
  return cases;
}

json optionalJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::string csvNumber(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream s;
  s << std::setprecision(10) << *v;
  return s.str();
}

std::string csvText(std::string text) {
  std::replace(text.begin(), text.end(), '"', '\'');
  std::replace(text.begin(), text.end(), '\n', ' ');
  return "\"" + text + "\"";
}

// batch.json, from the rows in the order of the cases.
json batchJson(const std::vector<Study>& studies, const std::vector<Case>& cases, const std::vector<CaseRow>& rows,
               int seeds, const fs::path& output_dir) {
  json case_list = json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const CaseRow& r = rows[i];
    std::error_code ec;
    const bool report = r.written && fs::exists(output_dir / c.folder / "report.html", ec);
    case_list.push_back({{"study", c.study->name},
                         {"study_file", c.study->file.string()},
                         {"stack", c.stack.label()},
                         {"seed", c.seed},
                         {"status", r.status},
                         {"reason", r.reason},
                         {"time_s", optionalJson(r.time_s)},
                         {"insertion_depth", optionalJson(r.depth_mm)},
                         {"goal_clearance", optionalJson(r.goal_clearance_mm)},
                         {"min_clearance", optionalJson(r.min_clearance_mm)},
                         {"result_dir", r.written ? json(c.folder) : json(nullptr)},
                         {"report", report ? json(c.folder + "/report.html") : json(nullptr)}});
  }
  // Per study and stack, in the order they first appear.
  json summary = json::array();
  for (std::size_t i = 0; i < cases.size();) {
    std::size_t end = i;
    while (end < cases.size() && cases[end].study == cases[i].study &&
           cases[end].stack.label() == cases[i].stack.label())
      ++end;
    Tally tally;
    std::vector<double> times, depths, goal, least;
    for (std::size_t k = i; k < end; ++k) {
      const CaseRow& r = rows[k];
      if (r.time_s) times.push_back(*r.time_s);
      tally.add(r.status);
      if (r.status == "success") {
        if (r.depth_mm) depths.push_back(*r.depth_mm);
        if (r.goal_clearance_mm) goal.push_back(*r.goal_clearance_mm);
        if (r.min_clearance_mm) least.push_back(*r.min_clearance_mm);
      }
    }
    const int n = static_cast<int>(end - i);
    summary.push_back({{"study", cases[i].study->name},
                       {"stack", cases[i].stack.label()},
                       {"cases", n},
                       {"successes", tally.successes},
                       {"success_rate", static_cast<double>(tally.successes) / n},
                       {"no_plan", tally.no_plan},
                       {"time_limit", tally.time_limit},
                       {"errors", tally.errors},
                       {"time_s", statsJson(times)},
                       {"insertion_depth", statsJson(depths)},
                       {"goal_clearance", statsJson(goal)},
                       {"min_clearance", statsJson(least)}});
    i = end;
  }
  json names = json::array();
  for (const Study& s : studies) names.push_back(s.name);
  return {{"batch", {{"studies", names}, {"seeds", seeds}, {"cases", cases.size()}}},
          {"summary", summary},
          {"cases", case_list}};
}

std::string batchCsv(const json& batch) {
  std::ostringstream csv;
  csv << "study,stack,seed,status,time_s,insertion_depth,goal_clearance,min_clearance,result_dir,reason\n";
  const auto num = [](const json& v) { return v.is_number() ? csvNumber(v.get<double>()) : std::string(); };
  for (const json& c : batch["cases"]) {
    csv << csvText(c["study"].get<std::string>()) << ',' << c["stack"].get<std::string>() << ','
        << c["seed"].get<std::uint64_t>() << ',' << c["status"].get<std::string>() << ',' << num(c["time_s"]) << ','
        << num(c["insertion_depth"]) << ',' << num(c["goal_clearance"]) << ',' << num(c["min_clearance"]) << ','
        << (c["result_dir"].is_string() ? c["result_dir"].get<std::string>() : std::string()) << ','
        << csvText(c["reason"].get<std::string>()) << "\n";
  }
  return csv.str();
}

// The cases shared among the workers, and what they report.
class BatchState {
 public:
  BatchState(const BatchSettings& settings, std::vector<Case> cases, OutputFolder& folder)
      : settings_(settings),
        cases_(std::move(cases)),
        rows_(cases_.size()),
        folder_(folder),
        bar_(settings.quiet ? nullptr : settings.progress, settings.progress_terminal, "batch"),
        started_(std::chrono::steady_clock::now()) {}

  // Each worker: the next case not yet taken, until none is left or a stop is asked.
  void work(const PluginRegistry& registry) {
    for (;;) {
      if (interruptRequested() || abort_.load()) return;
      const std::size_t i = next_.fetch_add(1);
      if (i >= cases_.size()) return;
      running_.fetch_add(1);
      CaseRow row = runCase(cases_[i], registry);
      running_.fetch_sub(1);
      finish(i, std::move(row));
    }
  }

  const std::vector<Case>& cases() const { return cases_; }
  const std::vector<CaseRow>& rows() const { return rows_; }
  int finished() const { return finished_; }
  const std::optional<Interrupted>& stop() const { return stop_; }
  // A failure to record a finished case in the folder's marker, which ends the batch.
  const std::exception_ptr& failure() const { return failure_; }

 private:
  CaseRow runCase(const Case& c, const PluginRegistry& registry) {
    Study study = withStack(*c.study, c.stack, c.seed);
    study.parameters.threads = settings_.case_threads;
    const fs::path dir = settings_.output_dir / c.folder;
    if (auto done = completedRow(dir, study)) {
      done->skipped = true;
      return *done;
    }
    RunSettings run;
    run.output_dir = dir;
    run.quiet = true;
    run.force = settings_.force;
    CaseRow row;
    try {
      runStudy(study, registry, run);
      if (auto done = completedRow(dir, study)) return *done;
      row.reason = "the run wrote no complete result folder at " + dir.string();
    } catch (const Interrupted& stop) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!stop_) stop_ = stop;
      row.status = "stopped";
    } catch (const std::exception& e) {
      row.reason = e.what();
    }
    return row;
  }

  void finish(std::size_t i, CaseRow row) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Case& c = cases_[i];
    if (row.status == "stopped") return;  // not finished: run again next time
    if (row.written && !row.skipped && !failure_) {
      try {
        recordTableRuns(folder_, OutputKind::kBatch, {c.folder});
      } catch (...) {
        failure_ = std::current_exception();
        abort_.store(true);  // the other workers stop taking cases
      }
    }
    tally_.add(row.status);
    if (!row.skipped) ++ran_;
    ++finished_;
    if (settings_.log && !settings_.quiet) {
      *settings_.log << "[" << finished_ << "/" << cases_.size() << "] " << c.study->name << " " << c.stack.label()
                     << " seed " << c.seed << ": " << row.status;
      if (row.skipped) {
        *settings_.log << " (done before)";
      } else if (row.time_s) {
        *settings_.log << " in " << std::fixed << std::setprecision(2) << *row.time_s << " s";
      }
      if (row.status == "error") *settings_.log << ": " << row.reason;
      *settings_.log << "\n";
      settings_.log->flush();
    }
    rows_[i] = std::move(row);
    bar_.update(finished_, static_cast<int>(cases_.size()), detail());
  }

  // "(running 2, failed 1, about 40 s left)"
  std::string detail() const {
    std::ostringstream s;
    s << "(running " << running_.load() << ", failed " << tally_.errors;
    if (ran_ > 0) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      const double left = elapsed / ran_ * static_cast<double>(cases_.size() - static_cast<std::size_t>(finished_));
      s << ", about " << std::fixed << std::setprecision(0) << left << " s left";
    }
    s << ")";
    return s.str();
  }

  const BatchSettings& settings_;
  std::vector<Case> cases_;
  std::vector<CaseRow> rows_;
  OutputFolder& folder_;
  ProgressBar bar_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<std::size_t> next_{0};
  std::atomic<int> running_{0};
  std::atomic<bool> abort_{false};
  std::mutex mutex_;  // guards everything below, the marker and the log
  int finished_ = 0, ran_ = 0;
  Tally tally_;  // of the finished cases
  std::optional<Interrupted> stop_;
  std::exception_ptr failure_;
};

}  // namespace

BatchOutcome runBatch(const std::vector<Study>& studies, const PluginRegistry& registry,
                      const BatchSettings& settings) {
  if (studies.empty()) throw InputError("", 0, "STUDY", "expected at least one study file, got none");
  if (settings.seeds < 1) {
    throw InputError("", 0, "--seeds", "expected a whole number >= 1, got " + std::to_string(settings.seeds));
  }
  if (settings.case_threads < 0) {
    throw InputError("", 0, "--threads", "expected a whole number >= 0, got " + std::to_string(settings.case_threads));
  }
  std::vector<StackName> stacks;
  stacks.reserve(settings.stacks.size());
  for (const auto& text : settings.stacks) stacks.push_back(parseStack(text));
  std::vector<Case> cases = casesOf(studies, stacks, settings.seeds);
  if (stacks.empty()) {  // each study's own
    for (const Study& study : studies) requireStacks({stackOf(study)}, registry, "stack");
  } else {
    requireStacks(stacks, registry, "--stacks");
  }
  OutputFolder folder = openTableFolder(settings.output_dir, OutputKind::kBatch, settings.force);

  BatchState state(settings, std::move(cases), folder);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min<std::size_t>(settings.jobs > 0 ? static_cast<std::size_t>(settings.jobs) : cores, state.cases().size());
  {
    std::vector<std::jthread> workers;
    for (std::size_t w = 0; w < jobs; ++w) workers.emplace_back([&state, &registry] { state.work(registry); });
  }
  if (state.failure()) std::rethrow_exception(state.failure());

  const std::size_t all = state.cases().size();
  if (static_cast<std::size_t>(state.finished()) < all) {
    const int signal_number = state.stop() ? state.stop()->signalNumber() : interruptSignal();
    std::ostringstream text;
    text << (state.stop() ? state.stop()->what() : std::string("interrupted during batch, between cases"))
         << "; finished " << state.finished() << " of " << all << " cases, each in its folder under "
         << settings.output_dir.string()
         << "; the table (batch.json, batch.csv, batch.html) was not written: run the same batch again to finish "
            "it (finished cases are not run again)";
    throw Interrupted(signal_number, text.str());
  }

  const json batch = batchJson(studies, state.cases(), state.rows(), settings.seeds, settings.output_dir);
  std::vector<std::string> folders;
  BatchOutcome outcome;
  outcome.cases = static_cast<int>(all);
  Tally tally;
  for (std::size_t i = 0; i < all; ++i) {
    const CaseRow& r = state.rows()[i];
    if (r.written) folders.push_back(state.cases()[i].folder);
    if (r.skipped) ++outcome.skipped;
    tally.add(r.status);
  }
  outcome.succeeded = tally.successes;
  outcome.no_plan = tally.no_plan;
  outcome.time_limit = tally.time_limit;
  outcome.errors = tally.errors;
  if (interruptRequested()) throwIfInterrupted("batch, before its table");
  finishTableFolder(
      folder, OutputKind::kBatch,
      {{"batch.json", batch.dump(2) + "\n"}, {"batch.csv", batchCsv(batch)}, {"batch.html", batchHtml(batch)}},
      folders);
  if (settings.log && !settings.quiet) {
    *settings.log << "batch: " << outcome.cases << " cases, " << outcome.succeeded << " success, " << outcome.no_plan
                  << " no plan, " << outcome.time_limit << " time limit, " << outcome.errors << " error";
    if (outcome.skipped > 0) *settings.log << " (" << outcome.skipped << " done before, not run again)";
    *settings.log << "\ntable: " << (settings.output_dir / "batch.json").string() << ", batch.csv, batch.html\n";
  }
  return outcome;
}

}  // namespace narrowgap
