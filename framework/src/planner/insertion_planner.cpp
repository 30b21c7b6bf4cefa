#include "narrowgap/planner/insertion_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>

#include "narrowgap/planner/gap_region.h"
#include "narrowgap/planner/pose_evaluator.h"

namespace narrowgap {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Steps of the sweep that maps a finger's line onto its shifted line (Fig. 6, line 12).
constexpr int kSweepSteps = 10;
// Motion-check resolution: no body shape moves more than this between checked states.
constexpr double kDenseStepMm = 1.0;
// Improvement stage: the drag toward p_N.
constexpr double kDragStepMm = 4.0;
constexpr double kDragMinStepMm = 0.5;
constexpr double kDragMaxStepMm = 8.0;
constexpr int kDragMaxSteps = 80;
// Going on down the path when no sample is valid at p_T: how often, and how
// many waypoints at least each time.
constexpr int kMaxAdvances = 8;
constexpr std::size_t kAdvanceStride = 2;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The i-th wrist angle of the sweep, degrees (computed from the index, so
// that the reported angles are the study's round numbers).
double sweepAngleDeg(const StudyParameters& p, int i) { return p.theta_min_deg + i * p.theta_step_deg; }

std::vector<double> sweepAngles(const StudyParameters& p) {
  std::vector<double> out;
  const int count = static_cast<int>(std::floor((p.theta_max_deg - p.theta_min_deg) / p.theta_step_deg + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) out.push_back(sweepAngleDeg(p, i) * kDegToRad);
  return out;
}

// The best insertion found at one angle.
struct AngleCandidate {
  int angle_index = -1;
  double theta_rad = 0.0;
  std::vector<Eigen::VectorXd> trace;      // q_I, then q at p_1..p_T
  std::vector<Eigen::VectorXd> insertion;  // q along p_TS -> p_NS
  Eigen::Vector3d p_T = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_TS = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_NS = Eigen::Vector3d::Zero();
  double neg_dist_sum = -std::numeric_limits<double>::infinity();
  double min_distance_mm = -std::numeric_limits<double>::infinity();  // tie-break: least distance along it

  bool found() const { return !insertion.empty(); }
  // The paper keeps the largest negDistSum (least penetration); ties, common
  // when several samples never touch, go to the larger least distance.
  bool betterThan(const AngleCandidate& other) const {
    if (neg_dist_sum != other.neg_dist_sum) return neg_dist_sum > other.neg_dist_sum;
    return min_distance_mm > other.min_distance_mm;
  }
};

struct AngleOutcome {
  AngleReport report;
  AngleCandidate candidate;
  StageTimes times;
  Counters counters;
};

// A seed for one angle's random stream: independent of the thread that runs
// it, so the search gives the same result for any thread count.
std::uint64_t angleSeed(std::uint64_t seed, Side side, int angle_index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(angle_index) * 0xBF58476D1CE4E5B9ull +
                    (side == Side::kLeft ? 0x94D049BB133111EBull : 0ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One thread's machinery for Figs. 4 to 6.
class AngleSearch {
 public:
  AngleSearch(const InsertionInputs& inputs, CollisionWorld& world)
      : in_(inputs),
        params_(inputs.study->parameters),
        model_(*inputs.prepared->model),
        hand_(model_.hand(inputs.side)),
        evaluator_(inputs.prepared->model, world),
        base_problem_(handIkProblem(model_, inputs.side, inputs.study->manikin.foot_lock, inputs.q_I)) {
    base_problem_.repulsive = {params_.eta, params_.d_star_mm};
    for (int s = 0; s < static_cast<int>(model_.body.shapes.size()); ++s) base_problem_.avoid_shapes.push_back(s);
  }

  PoseEvaluator& evaluator() { return evaluator_; }
  Counters& counters() { return counters_; }

  // Uses `ik` for the angle; a fresh clone per angle keeps solver state from
  // leaking between angles (determinism across thread counts).
  void setIk(IkSolver& ik) { ik_ = &ik; }

  AngleOutcome searchAngle(int angle_index, double theta_rad) {
    AngleOutcome out;
    out.report.theta_deg = sweepAngleDeg(params_, angle_index);
    AngleCandidate& best = out.candidate;
    best.angle_index = angle_index;
    best.theta_rad = theta_rad;
    const auto& p = in_.waypoints;
    const Eigen::Vector3d& p_N = p.back();
    const long queries_before = evaluator_.distanceQueries();

    // Fig. 4, lines 3-12: trace p_1..p_{N-1} with collision avoidance on until
    // the first waypoint p_T whose fingertip position sees p_N.
    auto start = Clock::now();
    Eigen::VectorXd q_T = in_.q_I;
    best.trace.push_back(q_T);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      q_T = predictManikinConfig(q_T, p[i], theta_rad, true, nullptr);
      best.trace.push_back(q_T);
      const Eigen::Vector3d p_T = evaluator_.framePosition(q_T, hand_.end_effector);
      ++counters_.segment_tests;
      if (!evaluator_.world().segmentHits(p_T, p_N)) {
        out.report.visible = true;
        out.report.p_T_index = static_cast<int>(i);
        best.p_T = p_T;
        break;
      }
    }
    out.times.trace_s = secondsSince(start);
    if (!out.report.visible) {
      out.report.note = "no waypoint of the sphere path sees p_N";
      best.trace.clear();
      return finish(out, queries_before);
    }

    std::mt19937_64 rng(angleSeed(params_.seed, in_.side, angle_index));
    std::normal_distribution<double> shift(0.0, params_.sigma_mm);
    std::size_t i_T = static_cast<std::size_t>(out.report.p_T_index);
    for (int advance = 0;; ++advance) {
      sampleAndInsert(q_T, theta_rad, rng, shift, out);
      // Beyond the paper: when the first visible waypoint only grazes the
      // opening, no shifted segment passes the test. The trace then goes on
      // down the path ("until it is close to the opening", section 4) to the
      // next waypoint that sees p_N, a bounded number of times.
      if (out.report.valid_samples > 0 || advance >= kMaxAdvances) break;
      start = Clock::now();
      bool visible_again = false;
      for (std::size_t k = 0; k < kAdvanceStride || !visible_again; ++k) {
        if (++i_T + 1 >= p.size()) break;
        q_T = predictManikinConfig(q_T, p[i_T], theta_rad, true, nullptr);
        best.trace.push_back(q_T);
        best.p_T = evaluator_.framePosition(q_T, hand_.end_effector);
        ++counters_.segment_tests;
        visible_again = !evaluator_.world().segmentHits(best.p_T, p_N);
      }
      out.times.trace_s += secondsSince(start);
      if (!visible_again) break;
      out.report.p_T_index = static_cast<int>(i_T);
    }
    if (best.found()) {
      out.report.neg_dist_sum = best.neg_dist_sum;
    } else {
      out.report.note = "no shifted insertion segment passed the line-segment test in " +
                        std::to_string(out.report.attempts) + " attempts";
      if (out.report.blocked_p_T > 0) {
        out.report.note += "; at " + std::to_string(out.report.blocked_p_T) +
                           " waypoint(s) p_T the fingers' own lines to p_N already hit an obstacle";
      }
    }
    return finish(out, queries_before);
  }

  // Fig. 4, lines 16-35 at q_T: up to n1 valid samples of up to n2 attempts
  // each, each valid one inserted and scored.
  void sampleAndInsert(const Eigen::VectorXd& q_T, double theta_rad, std::mt19937_64& rng,
                       std::normal_distribution<double>& shift, AngleOutcome& out) {
    AngleCandidate& best = out.candidate;
    const Eigen::Vector3d& p_N = in_.waypoints.back();
    // The displacement vectors v_I, v_M, v_R from the middle fingertip to the
    // index, middle and ring fingertips, constant for the flat hand: taken in
    // world coordinates at q_T, where the insertion keeps the hand's orientation.
    const Eigen::Isometry3d X_W_EF = evaluator_.framePose(q_T, hand_.end_effector);
    const std::array<Eigen::Vector3d, 3> v = {
        evaluator_.framePosition(q_T, hand_.index_tip) - best.p_T, Eigen::Vector3d::Zero(),
        evaluator_.framePosition(q_T, hand_.ring_tip) - best.p_T};
    const Eigen::Matrix3d R_hold = X_W_EF.linear();
    // Every sweep starts on the fingers' own lines p_T + v -> p_N + v, the
    // same for every attempt: tested once here. If one hits, no shift can
    // give a valid sample at this p_T.
    for (const Eigen::Vector3d& vf : v) {
      ++counters_.segment_tests;
      if (evaluator_.world().segmentHits(best.p_T + vf, p_N + vf)) {
        ++out.report.blocked_p_T;
        return;
      }
    }
    for (int i = 0; i < params_.n1; ++i) {
      // Fig. 4, lines 17-22: up to n2 attempts at a valid sample.
      auto start = Clock::now();
      std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> sample;
      for (int j = 0; j < params_.n2 && !sample; ++j) {
        ++out.report.attempts;
        const Eigen::Vector3d epsilon(shift(rng), shift(rng), shift(rng));
        sample = sampleEndEffectorPositions(best.p_T, p_N, v, epsilon);
      }
      out.times.sampling_s += secondsSince(start);
      if (!sample) continue;
      ++out.report.valid_samples;

      // Fig. 4, lines 24-32: insert with collision avoidance off, summing the
      // negative signed distances at the waypoints and between them.
      start = Clock::now();
      insertSample(q_T, sample->first, sample->second, theta_rad, R_hold, best);
      out.times.insertion_s += secondsSince(start);
    }
  }

  // Fig. 5, PREDICTMANIKINCONFIG. The paper solves Eq. 2 to the position
  // (line 6), sets the wrist rotation joint to theta (line 7), reads the
  // fingertip orientation (line 8) and solves again to the position with that
  // orientation (line 9). Line 6's orientation target "I_3" is read as no
  // orientation constraint. Here theta is set first and a single solve brings
  // the fingertip to the position with the wrist rotation joint held at theta:
  // along a warm-started trace both reach the same posture, at half the
  // solves. When `R_hold` is given (the insertion), the fingertip orientation
  // is held at it, so that the flat hand translates into the gap as the
  // line-segment test of Fig. 6 assumes (constant v_I, v_M, v_R).
  Eigen::VectorXd predictManikinConfig(const Eigen::VectorXd& q_in, const Eigen::Vector3d& p_target, double theta_rad,
                                       bool colli_avoid, const Eigen::Matrix3d* R_hold) {
    Eigen::VectorXd q = q_in;
    q[hand_.wrist_rotation] = theta_rad;
    IkProblem& problem = base_problem_;
    problem.targets[0].p_W = p_target;
    problem.targets[0].orientation = R_hold ? FrameTarget::Orientation::kFull : FrameTarget::Orientation::kNone;
    if (R_hold) problem.targets[0].R_W = *R_hold;
    problem.world = colli_avoid ? &evaluator_.world() : nullptr;
    problem.self_collision_avoidance = colli_avoid;
    ++counters_.ik_solves;
    last_ik_ = ik_->solve(problem, q);
    return q;
  }
  const IkResult& lastIk() const { return last_ik_; }

 private:
  AngleOutcome& finish(AngleOutcome& out, long queries_before) {
    out.counters = counters_;
    out.counters.distance_queries = evaluator_.distanceQueries() - queries_before;
    counters_ = {};
    return out;
  }

  // Fig. 6, SAMPLEENDEFFECTORPOSITIONS with the shift epsilon drawn by the
  // caller. Each finger's line p_T + v -> p_N + v is mapped onto its shifted
  // line by sweeping both ends (line 12-18); any contact rejects the sample.
  // Line 13-14 of the paper write p_T and p_N where p_T + v and p_N + v are
  // meant (the sweep starts on the finger's own line); that is what is done.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> sampleEndEffectorPositions(
      const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_N, const std::array<Eigen::Vector3d, 3>& v,
      const Eigen::Vector3d& epsilon) {
    const Eigen::Vector3d n = (p_N - p_T).normalized();
    // Projecting p + v + epsilon onto the plane through p + v with normal n
    // removes epsilon's component along n: the same shift for both planes.
    const Eigen::Vector3d shift = epsilon - epsilon.dot(n) * n;
    const Eigen::Vector3d p_TS = p_T + shift;
    const Eigen::Vector3d p_NS = p_N + shift;
    // The unshifted lines (t = 0) were tested by the caller. The fully
    // shifted ones go first: most rejections happen there.
    for (int k = kSweepSteps; k >= 1; --k) {
      const double t = static_cast<double>(k) / kSweepSteps;
      for (const Eigen::Vector3d& vf : v) {
        ++counters_.segment_tests;
        if (evaluator_.world().segmentHits(p_T + vf + t * shift, p_N + vf + t * shift)) return std::nullopt;
      }
    }
    return std::make_pair(p_TS, p_NS);
  }

  void insertSample(const Eigen::VectorXd& q_T, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                    double theta_rad, const Eigen::Matrix3d& R_hold, AngleCandidate& best) {
    std::vector<Eigen::VectorXd> configs;
    configs.reserve(params_.insertion_steps + 1);
    double neg_dist_sum = 0.0;
    double least = std::numeric_limits<double>::infinity();
    Eigen::VectorXd q = q_T;
    const auto add = [&](double d) {
      least = std::min(least, d);
      if (d < 0.0) neg_dist_sum += d;
    };
    for (int k = 0; k <= params_.insertion_steps; ++k) {
      const double t = static_cast<double>(k) / params_.insertion_steps;
      const Eigen::VectorXd q_prev = q;
      q = predictManikinConfig(q, p_TS + t * (p_NS - p_TS), theta_rad, false, &R_hold);
      // Distances beyond the least so far (or beyond contact) change neither
      // the sum nor the least: the backend may stop looking there.
      if (k > 0) add(evaluator_.interpolatedDistance(q_prev, q, 2, std::max(least, 0.0)));
      add(evaluator_.signedDistance(q, std::max(least, 0.0)).distance_mm);
      configs.push_back(q);
      // Bound: the sum only falls; a sample already worse than the best at
      // this angle cannot replace it.
      if (best.found() && neg_dist_sum < best.neg_dist_sum) return;
    }
    AngleCandidate candidate;
    candidate.neg_dist_sum = neg_dist_sum;
    candidate.min_distance_mm = least;
    if (best.found() && !candidate.betterThan(best)) return;
    best.insertion = std::move(configs);
    best.p_TS = p_TS;
    best.p_NS = p_NS;
    best.neg_dist_sum = neg_dist_sum;
    best.min_distance_mm = least;
  }

  const InsertionInputs& in_;
  const StudyParameters& params_;
  const ManikinModel& model_;
  const HandInfo& hand_;
  PoseEvaluator evaluator_;
  IkProblem base_problem_;
  IkSolver* ik_ = nullptr;
  IkResult last_ik_;
  Counters counters_;
};

// Dense check of a motion, up to its first configuration that is in
// collision or reached through a collision (first_bad; size() if none): the
// least signed distance over the part before it, at every configuration and
// between consecutive ones.
struct DenseCheck {
  double min_distance_mm = std::numeric_limits<double>::infinity();
  std::size_t first_bad = 0;
};

DenseCheck denseCheck(PoseEvaluator& eval, const std::vector<Eigen::VectorXd>& motion) {
  DenseCheck out;
  out.first_bad = motion.size();
  for (std::size_t k = 0; k < motion.size(); ++k) {
    // Bounded by the least distance so far: the least stays exact.
    const double bound = std::max(out.min_distance_mm, 0.0);
    double d = eval.signedDistance(motion[k], bound).distance_mm;
    if (k > 0 && d > 0.0) {
      const int substeps = eval.substepsFor(motion[k - 1], motion[k], kDenseStepMm);
      d = std::min(d, eval.interpolatedDistance(motion[k - 1], motion[k], substeps, bound));
    }
    if (d <= 0.0) {
      out.first_bad = k;
      if (k == 0) out.min_distance_mm = d;
      break;
    }
    out.min_distance_mm = std::min(out.min_distance_mm, d);
  }
  return out;
}

// Section 4.2, last paragraphs: remove every configuration from the first one
// in collision to the end, then drag the fingertip on toward p_N with
// collision avoidance on, to (1) keep the clearance and (2) go as deep as
// possible.
Motion trimAndImprove(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c) {
  PoseEvaluator& eval = search.evaluator();
  const ManikinModel& model = eval.model();
  const HandInfo& hand = model.hand(in.side);
  const Eigen::Vector3d& p_N = in.waypoints.back();

  Motion m;
  m.theta_deg = sweepAngleDeg(in.study->parameters, c.angle_index);
  m.p_T = c.p_T;
  m.p_TS = c.p_TS;
  m.p_NS = c.p_NS;
  m.neg_dist_sum = c.neg_dist_sum;
  m.configurations = c.trace;
  m.configurations.insert(m.configurations.end(), c.insertion.begin(), c.insertion.end());
  const DenseCheck check = denseCheck(eval, m.configurations);
  m.configurations.resize(std::max<std::size_t>(check.first_bad, 1));
  // What is appended from here on is checked as densely before it is kept,
  // so the motion's least distance is kept up to date rather than re-checked.
  double least = check.min_distance_mm;

  Eigen::VectorXd q = m.configurations.back();
  Eigen::Vector3d tip = eval.framePosition(q, hand.end_effector);
  const Eigen::Vector3d direction = (p_N - c.p_T).normalized();
  double step = kDragStepMm;
  for (int k = 0; k < kDragMaxSteps && step >= kDragMinStepMm; ++k) {
    const Eigen::Vector3d remaining = p_N - tip;
    if (remaining.norm() < kDragMinStepMm) break;
    const Eigen::Vector3d target = tip + std::min(step, remaining.norm()) * remaining.normalized();
    const Eigen::VectorXd q_new = search.predictManikinConfig(q, target, c.theta_rad, true, nullptr);
    const Eigen::Vector3d tip_new = eval.framePosition(q_new, hand.end_effector);
    // Progress is toward p_N itself, not only along the insertion: a shifted
    // sample (p_NS) may end beside p_N, and the drag must be able to bring the
    // fingertip back sideways.
    double d_new = -1.0;
    if ((p_N - tip_new).norm() < remaining.norm() - 0.1) {
      const double bound = std::max(least, 0.0);  // the least stays exact, contacts are always seen
      d_new = eval.signedDistance(q_new, bound).distance_mm;
      if (d_new > 0.0) {
        d_new = std::min(d_new, eval.interpolatedDistance(q, q_new, eval.substepsFor(q, q_new, kDenseStepMm), bound));
      }
    }
    if (d_new <= 0.0) {
      step *= 0.5;
      continue;
    }
    least = std::min(least, d_new);
    m.configurations.push_back(q_new);
    q = q_new;
    tip = tip_new;
    step = std::min(step * 1.5, kDragMaxStepMm);
  }
  // (1) the clearance: settle at the reached fingertip position with the
  // repulsive potential on, kept when it adds clearance.
  double goal_clearance = eval.signedDistance(q).distance_mm;
  const Eigen::VectorXd q_settled = search.predictManikinConfig(q, tip, c.theta_rad, true, nullptr);
  if ((eval.framePosition(q_settled, hand.end_effector) - tip).norm() < 0.5) {
    const double d_settled = eval.signedDistance(q_settled).distance_mm;
    if (d_settled > goal_clearance) {
      const double d_between = eval.interpolatedDistance(q, q_settled, eval.substepsFor(q, q_settled, kDenseStepMm));
      if (d_between > 0.0) {
        m.configurations.push_back(q_settled);
        least = std::min({least, d_settled, d_between});
        goal_clearance = d_settled;
      }
    }
  }

  m.collision_free = check.first_bad > 0;  // the kept prefix is free, and so is all that was appended
  m.min_signed_distance_mm = least;
  m.goal_clearance_mm = goal_clearance;
  const Eigen::Vector3d p_final = eval.framePosition(m.configurations.back(), hand.end_effector);
  m.insertion_depth_mm = (p_final - c.p_T).dot(direction);
  const auto& gap = in.study->task.gap;
  m.inside_gap = gap ? gapContains(*gap, p_final) : m.insertion_depth_mm >= 20.0;
  return m;
}

// Runs work(worker, index) for index in [0, count) on `threads` threads, each
// with a worker made by make_worker(); results land by index.
template <typename Worker, typename MakeWorker, typename Work>
void parallelFor(int count, int threads, MakeWorker make_worker, Work work) {
  std::atomic<int> next{0};
  const auto loop = [&] {
    Worker worker = make_worker();
    for (int i = next++; i < count; i = next++) work(worker, i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
}

void addCounters(Counters& to, const Counters& from) {
  to.ik_solves += from.ik_solves;
  to.distance_queries += from.distance_queries;
  to.segment_tests += from.segment_tests;
}

}  // namespace

HandPlan planInsertion(const InsertionInputs& in) {
  const StudyParameters& params = in.study->parameters;
  const PreparedStudy& prepared = *in.prepared;
  const std::vector<double> angles = sweepAngles(params);
  const int threads = std::max(
      1, std::min<int>(static_cast<int>(angles.size()),
                       params.threads > 0 ? params.threads : static_cast<int>(std::thread::hardware_concurrency())));

  struct Worker {
    std::unique_ptr<CollisionWorld> world;
    std::unique_ptr<AngleSearch> search;
  };
  const auto make_worker = [&] {
    Worker w;
    w.world = prepared.backends.collision->clone();
    w.search = std::make_unique<AngleSearch>(in, *w.world);
    return w;
  };

  HandPlan plan;
  plan.side = in.side;
  std::vector<AngleOutcome> outcomes(angles.size());
  std::mutex progress_mutex;
  int done = 0;
  const auto search_start = Clock::now();
  parallelFor<Worker>(static_cast<int>(angles.size()), threads, make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = prepared.backends.ik->clone();
    w.search->setIk(*ik);
    outcomes[i] = w.search->searchAngle(i, angles[i]);
    if (in.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      in.progress(++done, static_cast<int>(angles.size()));
    }
  });
  plan.times.search_wall_s = secondsSince(search_start);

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
  if (ranked.empty()) {
    int visible = 0;
    for (const auto& a : plan.angles) visible += a.visible ? 1 : 0;
    plan.reason = visible == 0 ? "no waypoint of the sphere path sees the goal p_G at any wrist angle"
                               : "at every wrist angle where p_G was visible, every shifted insertion segment "
                                 "hit an obstacle in the line-segment test (Fig. 6)";
    return plan;
  }

  // Trim and improve the best few, in parallel; the chosen plan is the best
  // by negDistSum among those that succeed, else the best by negDistSum.
  const int keep = std::min<int>(static_cast<int>(ranked.size()), std::max(params.top_n, 3));
  std::vector<Motion> motions(keep);
  const auto improve_start = Clock::now();
  std::vector<Counters> improve_counters(keep);
  parallelFor<Worker>(keep, std::min(threads, keep), make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = prepared.backends.ik->clone();
    w.search->setIk(*ik);
    const long before = w.search->evaluator().distanceQueries();
    motions[i] = trimAndImprove(*w.search, in, *ranked[i]);
    improve_counters[i] = w.search->counters();
    improve_counters[i].distance_queries = w.search->evaluator().distanceQueries() - before;
    w.search->counters() = {};
  });
  plan.times.improvement_s = secondsSince(improve_start);
  for (const Counters& c : improve_counters) addCounters(plan.counters, c);

  std::stable_partition(motions.begin(), motions.end(), [](const Motion& m) { return m.success(); });
  motions.resize(std::min<std::size_t>(motions.size(), static_cast<std::size_t>(params.top_n)));
  plan.alternatives = std::move(motions);
  if (!plan.success()) {
    const Motion& best = plan.alternatives.front();
    plan.reason = !best.collision_free
                      ? "the least-penetrating insertion could not be made collision free"
                      : "the collision-free part of the best insertion ends outside the gap (fingertip " +
                            std::to_string(static_cast<int>(std::lround(best.insertion_depth_mm))) +
                            " mm past p_T)";
  }
  return plan;
}

}  // namespace narrowgap
