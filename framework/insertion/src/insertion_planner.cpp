// planInsertion, section 4 of the paper, in its stages: the trace every roll
// angle shares, the per-angle search in parallel (angle_search.h), the
// ranking, the trimming and improvement of the best few in parallel
// (trim_and_improve.h), and the reason when none succeeded
// (failure_reasons.h).
#include "narrowgap/insertion/insertion_planner.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "angle_search.h"
#include "failure_reasons.h"
#include "search_common.h"
#include "trim_and_improve.h"

namespace narrowgap {

namespace {

using insertion_internal::AngleCandidate;
using insertion_internal::AngleOutcome;
using insertion_internal::AngleSearch;
using insertion_internal::Clock;
using insertion_internal::secondsSince;
using insertion_internal::SharedTrace;
using insertion_internal::stopRequested;

// Runs work(worker, index) for index in [0, count) on `threads` threads, each
// with a worker made by make_worker(); results land by index.
template <typename Worker, typename MakeWorker, typename Work>
void parallelFor(int count, int threads, const InsertionInputs& in, MakeWorker make_worker, Work work) {
  std::atomic<int> next{0};
  // The first exception of any worker (a plugin's PluginError, say) stops
  // the others and is rethrown here: escaping a std::thread it would abort.
  std::mutex failure_mutex;
  std::exception_ptr failure;
  const auto loop = [&] {
    try {
      Worker worker = make_worker();
      for (int i = next++; i < count && !stopRequested(in); i = next++) work(worker, i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void addCounters(Counters& to, const Counters& from) {
  to.ik_solves += from.ik_solves;
  to.ik_failures += from.ik_failures;
  to.distance_queries += from.distance_queries;
  to.segment_tests += from.segment_tests;
  to.hand_sweeps += from.hand_sweeps;
}

// One thread's collision world (a clone of the backend's) and the search on it.
struct Worker {
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<AngleSearch> search;
};

Worker makeWorker(const InsertionInputs& in) {
  Worker w;
  w.world = in.backends->collision->clone();
  w.search = std::make_unique<AngleSearch>(in, *w.world);
  return w;
}

// The trace every roll angle shares, densely checked once.
SharedTrace traceShared(const InsertionInputs& in, HandPlan& plan) {
  SharedTrace shared;
  const auto trace_start = Clock::now();
  Worker w = makeWorker(in);
  const std::unique_ptr<IkSolver> ik = in.backends->ik->clone();
  w.search->setIk(*ik);
  const long before = w.search->evaluator().distanceQueries();
  w.search->traceShared(shared);
  std::vector<Eigen::VectorXd> motion{in.q_I};
  motion.insert(motion.end(), shared.q.begin(), shared.q.end());
  shared.check = denseCheck(w.search->evaluator(), motion, in.options.dense_step_mm, in.options.self_contact_mm);
  shared.counters.distance_queries = w.search->evaluator().distanceQueries() - before;
  addCounters(plan.counters, shared.counters);
  plan.times.trace_s += secondsSince(trace_start);
  return shared;
}

// Every roll angle's search, in parallel; the outcomes by angle index.
std::vector<AngleOutcome> searchAngles(const InsertionInputs& in, const SharedTrace& shared,
                                       const std::vector<double>& angles, int threads, HandPlan& plan) {
  std::vector<AngleOutcome> outcomes(angles.size());
  std::mutex progress_mutex;
  int done = 0;
  const auto search_start = Clock::now();
  const auto make_worker = [&] { return makeWorker(in); };
  parallelFor<Worker>(static_cast<int>(angles.size()), threads, in, make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = in.backends->ik->clone();
    w.search->setIk(*ik);
    w.search->setSharedTrace(shared);
    outcomes[i] = w.search->searchAngle(i, angles[i]);
    if (in.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      in.progress(++done, static_cast<int>(angles.size()));
    }
  });
  plan.times.search_wall_s = secondsSince(search_start);
  return outcomes;
}

// The outcomes' reports, times and counts into the plan; the candidates
// found, best first (ties keep the angles' order).
std::vector<const AngleCandidate*> rankCandidates(const std::vector<AngleOutcome>& outcomes, HandPlan& plan) {
  std::vector<const AngleCandidate*> ranked;
  for (const AngleOutcome& o : outcomes) {
    plan.angles.push_back(o.report);
    plan.times.trace_s += o.times.trace_s;
    plan.times.sampling_s += o.times.sampling_s;
    plan.times.insertion_s += o.times.insertion_s;
    addCounters(plan.counters, o.counters);
    if (o.candidate.found()) ranked.push_back(&o.candidate);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const AngleCandidate* a, const AngleCandidate* b) { return a->betterThan(*b); });
  return ranked;
}

// Trims and improves the best `keep` candidates, in parallel; the motions
// in the candidates' order.
std::vector<Motion> improveBest(const InsertionInputs& in, const SharedTrace& shared,
                                const std::vector<const AngleCandidate*>& ranked, int keep, int threads,
                                HandPlan& plan) {
  std::vector<Motion> motions(keep);
  const auto improve_start = Clock::now();
  std::vector<Counters> improve_counters(keep);
  const auto make_worker = [&] { return makeWorker(in); };
  parallelFor<Worker>(keep, std::min(threads, keep), in, make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = in.backends->ik->clone();
    w.search->setIk(*ik);
    w.search->setSharedTrace(shared);
    const long before = w.search->evaluator().distanceQueries();
    motions[i] = insertion_internal::trimAndImprove(*w.search, in, *ranked[i]);
    improve_counters[i] = w.search->counters();
    improve_counters[i].distance_queries = w.search->evaluator().distanceQueries() - before;
    w.search->counters() = {};
  });
  plan.times.improvement_s = secondsSince(improve_start);
  if (stopRequested(in)) throw InsertionStopped("the improvement of the best insertions");
  for (const Counters& c : improve_counters) addCounters(plan.counters, c);
  return motions;
}

}  // namespace

HandPlan planInsertion(const InsertionInputs& in) {
  const StudyParameters& params = in.parameters;
  const std::vector<double> angles = insertion_internal::sweepAngles(params);
  const int threads = std::max(
      1, std::min<int>(static_cast<int>(angles.size()),
                       params.threads > 0 ? params.threads : static_cast<int>(std::thread::hardware_concurrency())));

  HandPlan plan;
  plan.side = in.side;
  const SharedTrace shared = traceShared(in, plan);
  const std::vector<AngleOutcome> outcomes = searchAngles(in, shared, angles, threads, plan);
  if (stopRequested(in)) throw InsertionStopped("the wrist-angle search");

  const std::vector<const AngleCandidate*> ranked = rankCandidates(outcomes, plan);
  if (ranked.empty()) {
    plan.reason = insertion_internal::searchFailure(plan.angles, angles.size());
    return plan;
  }

  // Trim and improve the best few; the chosen plan is the best by negDistSum
  // among those that succeed, else the best by negDistSum.
  const int keep = std::min<int>(static_cast<int>(ranked.size()), std::max(params.top_n, in.options.min_improved));
  std::vector<Motion> motions = improveBest(in, shared, ranked, keep, threads, plan);
  std::stable_partition(motions.begin(), motions.end(), [](const Motion& m) { return m.success(); });
  motions.resize(std::min<std::size_t>(motions.size(), static_cast<std::size_t>(params.top_n)));
  plan.alternatives = std::move(motions);
  if (!plan.success()) {
    Worker w = makeWorker(in);
    plan.reason = insertion_internal::insertionFailure(*w.search, in, plan.alternatives.front());
  }
  return plan;
}

}  // namespace narrowgap
