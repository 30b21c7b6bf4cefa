#include "narrowgap/insertion/insertion_planner.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>

#include "narrowgap/insertion/gap_region.h"
#include "narrowgap/insertion/insertion_steps.h"
#include "narrowgap/insertion/pose_evaluator.h"

namespace narrowgap {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// How often p_T is chosen again, farther out, when the approach touches, and
// how many waypoints before the last p_T the scan goes on from.
constexpr int kApproachAttempts = 3;
constexpr std::size_t kApproachBackoff = 3;
constexpr double kApproachCheckStepMm = 5.0;
// How much of the sphere path before p_G a reason searches for the opening, mm.
constexpr double kOpeningSearchMm = 300.0;
// How far ahead the hand's swept test looks in one distance query, mm.
constexpr double kSweepLookaheadMm = 25.0;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Whether the caller asked the plan to stop (InsertionInputs::stop_requested).
bool stopRequested(const InsertionInputs& in) { return in.stop_requested && in.stop_requested(); }

// The i-th roll angle of the sweep, degrees (computed from the index, so
// that the reported angles are the study's round numbers).
double sweepAngleDeg(const StudyParameters& p, int i) { return p.theta_min_deg + i * p.theta_step_deg; }

std::vector<double> sweepAngles(const StudyParameters& p) {
  std::vector<double> out;
  const int count = static_cast<int>(std::floor((p.theta_max_deg - p.theta_min_deg) / p.theta_step_deg + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) out.push_back(sweepAngleDeg(p, i) * kDegToRad);
  return out;
}

std::string mmText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", value);
  return buffer;
}

// Which part of the hand, or which link, a body shape is.
std::string shapePart(const RigidHand& hand, const ManikinModel& model, int shape) {
  for (std::size_t k = 0; k < hand.shapes.size(); ++k) {
    if (hand.shapes[k] == shape) return hand.part[k];
  }
  return shape >= 0 && shape < static_cast<int>(model.body.shapes.size()) ? model.body.shapes[shape].link_name
                                                                         : "body";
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
  InsertionScore score;  // negDistSum and the least distance, of the insertion
  std::size_t shared_length = 0;  // trace[0..shared_length) is the shared trace's start

  bool found() const { return !insertion.empty(); }
  bool betterThan(const AngleCandidate& other) const { return score.betterThan(other.score); }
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

// The trace every roll angle shares: q at p_1, p_2, ... until IK could not
// follow (failure says where).
struct SharedTrace {
  std::vector<Eigen::VectorXd> q;
  std::string failure;
  Counters counters;
  DenseCheck check;  // of q_I, q[0], q[1], ...: each angle's motion starts with a part of it
};

// The free width of the opening across `direction_W` at p_W: for chords
// through p_W in the plane normal to the direction, every 15 degrees, the
// distance to the obstacles either way (sphere tracing); the narrowest and
// the widest chord, mm (capped at kMaxChordMm each way).
std::pair<double, double> openingWidths(CollisionWorld& world, const Eigen::Vector3d& p_W,
                                        const Eigen::Vector3d& direction_W) {
  constexpr double kMaxChordMm = 500.0;
  const Eigen::Vector3d d = direction_W.normalized();
  const Eigen::Vector3d a = d.unitOrthogonal();
  const Eigen::Vector3d b = d.cross(a);
  const auto reach = [&](const Eigen::Vector3d& w) {
    double t = 0.0;
    for (int k = 0; k < 200 && t < kMaxChordMm; ++k) {
      const double clear = world.sphereDistance(p_W + t * w, 0.0);
      if (clear < 0.05) break;
      t += clear;
    }
    return std::min(t, kMaxChordMm);
  };
  double narrowest = std::numeric_limits<double>::infinity(), widest = 0.0;
  for (int k = 0; k < 12; ++k) {
    const double phi = k * std::numbers::pi / 12.0;
    const Eigen::Vector3d w = std::cos(phi) * a + std::sin(phi) * b;
    const double chord = reach(w) + reach(-w);
    narrowest = std::min(narrowest, chord);
    widest = std::max(widest, chord);
  }
  return {narrowest, widest};
}

// One thread's machinery for Figs. 4 to 6.
class AngleSearch {
 public:
  AngleSearch(const InsertionInputs& inputs, CollisionWorld& world)
      : in_(inputs),
        params_(inputs.parameters),
        opt_(inputs.options),
        model_(*inputs.model),
        hand_(model_.hand(inputs.side)),
        evaluator_(inputs.model, world),
        base_problem_(handIkProblem(model_, inputs.side, inputs.foot_lock, inputs.q_I)),
        rigid_(rigidHand(evaluator_, hand_, inputs.q_I, inputs.side)) {
    base_problem_.repulsive = {params_.eta, params_.d_star_mm};
    // The manikin's medial side for this hand: toward its left for the right hand.
    const double yaw = inputs.yaw_deg * kDegToRad;
    const Eigen::Vector3d left(-std::sin(yaw), std::cos(yaw), 0.0);
    medial_W_ = inputs.side == Side::kRight ? left : Eigen::Vector3d(-left);
    evaluator_.planArm(inputs.side);
    evaluator_.place(inputs.q_I);
    body_poses_ = evaluator_.data().X_WS;
  }

  PoseEvaluator& evaluator() { return evaluator_; }
  Counters& counters() { return counters_; }
  const RigidHand& rigid() const { return rigid_; }

  // Uses `ik` for the angle; a fresh clone per angle keeps solver state from
  // leaking between angles (determinism across thread counts).
  void setIk(IkSolver& ik) { ik_ = &ik; }
  void setSharedTrace(const SharedTrace& shared) { shared_ = &shared; }
  const SharedTrace& sharedTrace() const { return *shared_; }

  Eigen::Matrix3d alignedOrientation(const Eigen::Vector3d& direction_W, double theta_rad) const {
    return insertionOrientation(direction_W, theta_rad, in_.side, medial_W_, rigid_.distal_EF, rigid_.palmar_EF);
  }

  // The hand alone, rigid, with its end-effector frame at X_WEF.
  ShapeDistance handDistance(const Eigen::Isometry3d& X_WEF, double max_distance_mm, int* part = nullptr) {
    return rigidHandDistance(evaluator_, rigid_, X_WEF, body_poses_, max_distance_mm, part);
  }

  AngleOutcome searchAngle(int angle_index, double theta_rad) {
    AngleOutcome out;
    out.report.theta_deg = sweepAngleDeg(params_, angle_index);
    AngleCandidate& best = out.candidate;
    best.angle_index = angle_index;
    best.theta_rad = theta_rad;
    const long queries_before = evaluator_.distanceQueries();

    // p_T and the approach to it. An approach that touches an obstacle (it
    // follows the sphere path, which may run along the surface before the
    // opening, while the hand turns) is tried again from a p_T farther out:
    // the scan goes on from kApproachBackoff waypoints before the last p_T.
    auto start = Clock::now();
    std::optional<Eigen::VectorXd> q_T;
    std::size_t scan_from = in_.waypoints.size() - 1;
    for (int attempt = 0; attempt < kApproachAttempts; ++attempt) {
      const std::string approach_note = out.report.note;
      const AngleStop approach_stop = out.report.stop;
      const std::optional<std::size_t> k_T = chooseInsertionStart(theta_rad, out.report, scan_from);
      if (!k_T) {
        if (attempt > 0) {  // what stopped it is the approach, not the scan
          out.report.note = approach_note;
          out.report.stop = approach_stop;
        }
        break;
      }
      out.report.visible = true;
      out.report.p_T_index = static_cast<int>(*k_T);
      best.trace.clear();
      q_T = traceTo(*k_T, theta_rad, best.trace, out.report);
      if (!q_T) break;
      const std::optional<std::string> contact = approachContact(best.trace);
      if (!contact) break;
      q_T.reset();
      out.report.stop = AngleStop::kApproach;
      out.report.note = "the approach to the opening touched from each of " + std::to_string(attempt + 1) +
                        " p_T tried; from the last, at waypoint " + std::to_string(*k_T) + ", " + *contact;
      if (*k_T <= kApproachBackoff) break;
      scan_from = *k_T - kApproachBackoff;
    }
    out.times.trace_s = secondsSince(start);
    if (!q_T) {
      best.trace.clear();
      return finish(out, queries_before);
    }
    out.report.note.clear();
    out.report.stop = AngleStop::kNone;
    best.p_T = evaluator_.framePosition(*q_T, hand_.end_effector);
    best.shared_length = shared_length_;
    std::mt19937_64 rng(angleSeed(params_.seed, in_.side, angle_index));
    std::normal_distribution<double> shift(0.0, params_.sigma_mm);
    sampleAndInsert(*q_T, R_insert_, theta_rad, rng, shift, out);
    if (best.found()) {
      out.report.neg_dist_sum = best.score.neg_dist_sum;
    } else if (out.report.note.empty()) {
      out.report.stop = AngleStop::kNoSample;
      out.report.note = "no shifted insertion passed the tests in " + std::to_string(out.report.attempts) +
                        " attempts (" + std::to_string(out.report.line_valid) + " passed the fingers' line test, " +
                        std::to_string(out.report.hand_rejected) + " of them refused by the whole hand's test)";
      if (!out.report.blocking_obstacle.empty()) {
        out.report.note += "; the " + out.report.blocking_shape + " met '" + out.report.blocking_obstacle + "' " +
                           mmText(out.report.blocked_depth_mm) + " mm past p_T";
      }
    }
    return finish(out, queries_before);
  }

  // p_T: scanning back from p_{N-1}, the first waypoint that sees p_N and at
  // which the hand, aligned with the insertion and rolled by theta, keeps
  // hand_standoff_mm from every obstacle: the insertion starts just outside
  // the opening ("close to the opening of the narrow gap", section 4), not
  // wherever p_N first came into view.
  std::optional<std::size_t> chooseInsertionStart(double theta_rad, AngleReport& report, std::size_t scan_from) {
    const auto& p = in_.waypoints;
    const Eigen::Vector3d& p_N = p.back();
    bool any_visible = false;
    double closest = -std::numeric_limits<double>::infinity();
    std::string closest_obstacle;
    for (std::size_t k = std::min(scan_from, p.size() - 1); k-- > 0;) {
      if ((p_N - p[k]).norm() < 1e-6) continue;
      ++counters_.segment_tests;
      if (evaluator_.world().segmentHits(p[k], p_N)) continue;
      any_visible = true;
      Eigen::Isometry3d X_WEF = Eigen::Isometry3d::Identity();
      X_WEF.linear() = alignedOrientation(p_N - p[k], theta_rad);
      X_WEF.translation() = p[k];
      const ShapeDistance d = handDistance(X_WEF, opt_.hand_standoff_mm + 1.0);
      if (d.distance_mm >= opt_.hand_standoff_mm) return k;
      if (d.distance_mm > closest) {
        closest = d.distance_mm;
        closest_obstacle = obstacleName(d.obstacle);
      }
    }
    report.stop = any_visible ? AngleStop::kHandTouches : AngleStop::kUnseen;
    report.note = !any_visible ? "no waypoint of the sphere path sees p_G"
                               : "the hand, aligned with the insertion at this roll, touches '" + closest_obstacle +
                                     "' at every waypoint that sees p_G (best clearance " + mmText(closest) + " mm)";
    return std::nullopt;
  }

  // Whether the angle's own part of the trace (the approach, after the
  // shared trace) is free of obstacles and of self-contact, densely.
  // Only contact matters here, a filter that decides whether to try from
  // farther out: the queries are bounded at contact, and the states are
  // kApproachCheckStepMm apart (the chosen motion is checked at
  // dense_step_mm before it is kept).
  // Returns what touched, in a designer's words, or nothing when it is free.
  std::optional<std::string> approachContact(const std::vector<Eigen::VectorXd>& trace) {
    for (std::size_t k = shared_length_; k < trace.size(); ++k) {
      const StepDistances d = stepDistances(evaluator_, &trace[k - 1], trace[k], kApproachCheckStepMm, 0.0,
                                            0.0, opt_.self_contact_mm);
      if (d.obstacle_mm <= 0.0) {
        return "the " + shapePart(rigid_, model_, d.obstacle_contact.shape) + " touched '" +
               obstacleName(d.obstacle_contact.obstacle) + "' (" + mmText(-d.obstacle_mm) + " mm deep)";
      }
      if (d.self_mm <= opt_.self_contact_mm) {
        return "the " + shapePart(rigid_, model_, d.self_contact.shape) + " touched the manikin's own " +
               shapePart(rigid_, model_, d.self_contact.obstacle) + " (" + mmText(-d.self_mm) + " mm deep)";
      }
    }
    return std::nullopt;
  }

  // The part of Fig. 4, lines 3-12 that every roll angle shares: the
  // fingertip follows p_1..p_{N-1} with collision avoidance on and the wrist
  // rotation held at its neutral value (clamped to the limits), until IK
  // cannot follow. The roll matters only at the opening; each angle turns the
  // hand over its own approach (traceTo).
  void traceShared(SharedTrace& shared) {
    const auto& p = in_.waypoints;
    const Link& wrist = model_.links[hand_.wrist_rotation];
    const double neutral = std::clamp(0.0, wrist.lower, wrist.upper);
    Eigen::VectorXd q = in_.q_I;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const Eigen::VectorXd q_next = predictManikinConfig(q, p[i], neutral, true, nullptr);
      if (!reached()) {
        // Where: how far along the path before p_G, and how wide the free
        // space is across the path there.
        double to_go = 0.0;
        for (std::size_t k = i; k + 1 < p.size(); ++k) to_go += (p[k + 1] - p[k]).norm();
        const Eigen::Vector3d along = p[std::min(i + 1, p.size() - 1)] - p[i > 0 ? i - 1 : 0];
        const auto [narrowest, widest] = openingWidths(evaluator_.world(), p[i], along);
        shared.failure = "the hand could not follow the sphere path " + mmText(to_go) + " mm before p_G (waypoint " +
                         std::to_string(i) + "), where the free space across the path is " + mmText(narrowest) +
                         " mm at its narrowest and " + mmText(widest) + " mm the other way, the hand " +
                         mmText(hand_.hand_thickness_mm) + " mm thick at the knuckles: IK " +
                         ikStatusName(last_ik_.status) + ", " + mmText(last_ik_.position_error_mm) + " mm short";
        break;
      }
      q = q_next;
      shared.q.push_back(q);
    }
    shared.counters = counters_;
    counters_ = {};
  }

  // Fig. 4, lines 3-12 for one roll angle, with collision avoidance on: the
  // shared trace up to where the approach begins, approach_length_mm of path
  // before p_T, then the approach, over which the hand turns in equal steps
  // into the insertion orientation, the wrist rotation free. Returns q_T, or
  // nothing (note set) when IK could not follow.
  std::optional<Eigen::VectorXd> traceTo(std::size_t k_T, double theta_rad, std::vector<Eigen::VectorXd>& trace,
                                         AngleReport& report) {
    const auto& p = in_.waypoints;
    const SharedTrace& shared = *shared_;
    const Eigen::Matrix3d R_T = alignedOrientation(p.back() - p[k_T], theta_rad);
    R_insert_ = R_T;
    // The approach (k_A, k_T]: from the waypoint approach_length_mm before
    // p_T, and at least p_T itself.
    long k_A = static_cast<long>(k_T);
    for (double along = 0.0; k_A > 0 && along < opt_.approach_length_mm; --k_A) along += (p[k_A] - p[k_A - 1]).norm();
    k_A = std::min(k_A, static_cast<long>(k_T) - 1);
    if (k_A >= static_cast<long>(shared.q.size())) {
      ++report.ik_failures;
      report.stop = AngleStop::kIk;
      report.note = shared.failure;
      return std::nullopt;
    }
    trace.push_back(in_.q_I);
    for (long i = 0; i <= k_A; ++i) trace.push_back(shared.q[i]);
    shared_length_ = trace.size();
    Eigen::VectorXd q = trace.back();
    const Eigen::Quaterniond R_A(evaluator_.framePose(q, hand_.end_effector).linear());
    for (long i = k_A + 1; i <= static_cast<long>(k_T); ++i) {
      // The turn is over by the approach's middle: the hand comes up to the
      // opening already aligned, translating, not turning beside it.
      const double t = static_cast<double>(i - k_A) / static_cast<double>(static_cast<long>(k_T) - k_A);
      const double s = std::min(1.0, t / opt_.approach_turn_share);
      const Eigen::Matrix3d R = R_A.slerp(s, Eigen::Quaterniond(R_T)).toRotationMatrix();
      const Eigen::VectorXd q_next = predictManikinConfig(q, p[i], theta_rad, true, &R);
      if (!reached(opt_.approach_tolerance_mm, opt_.approach_tolerance_deg)) {
        ++report.ik_failures;
        report.stop = AngleStop::kIk;
        report.note = "IK could not turn the hand toward the opening at waypoint " + std::to_string(i) + " (" +
                      ikStatusName(last_ik_.status) + ", " + mmText(last_ik_.position_error_mm) + " mm, " +
                      mmText(last_ik_.orientation_error_rad / kDegToRad) + " deg off)";
        return std::nullopt;
      }
      q = q_next;
      trace.push_back(q);
    }
    return q;
  }

  // Fig. 4, lines 16-35 at q_T: up to n1 valid samples of up to n2 attempts
  // each, each valid one inserted and scored.
  void sampleAndInsert(const Eigen::VectorXd& q_T, const Eigen::Matrix3d& R_insert, double theta_rad,
                       std::mt19937_64& rng, std::normal_distribution<double>& shift, AngleOutcome& out) {
    AngleCandidate& best = out.candidate;
    const Eigen::Vector3d& p_N = in_.waypoints.back();
    // The displacement vectors v_I, v_M, v_R from the middle fingertip to the
    // index, middle and ring fingertips, constant for the flat hand: taken in
    // world coordinates at q_T, where the insertion keeps the hand's orientation.
    // They and the rigid hand are taken in the insertion orientation itself,
    // which the insertion then holds: the approach may end a few degrees off
    // it (approach_tolerance_deg), and the first insertion steps, with the
    // obstacles' potential off, bring the hand onto it.
    const Eigen::Isometry3d X_WEF = evaluator_.framePose(q_T, hand_.end_effector);
    const Eigen::Matrix3d& R_hold = R_insert;
    const auto offset = [&](int frame) {
      return Eigen::Vector3d(R_hold * (X_WEF.inverse() * evaluator_.framePosition(q_T, frame)));
    };
    const std::array<Eigen::Vector3d, 3> v = {offset(hand_.index_tip), Eigen::Vector3d::Zero(), offset(hand_.ring_tip)};
    // Every sweep starts on the fingers' own lines p_T + v -> p_N + v, the
    // same for every attempt: tested once here. If one hits, no shift can
    // give a valid sample at this p_T.
    for (const Eigen::Vector3d& vf : v) {
      ++counters_.segment_tests;
      if (evaluator_.world().segmentHits(best.p_T + vf, p_N + vf)) {
        out.report.blocked_p_T = 1;
        out.report.stop = AngleStop::kFingerLines;
        out.report.note = "the fingers' own lines from p_T to p_G already hit an obstacle at this roll";
        return;
      }
    }
    // Fig. 4, lines 17-22: up to n1 valid samples, each of up to n2 attempts.
    struct Valid {
      Eigen::Vector3d p_TS, p_NS;
      double least_mm;  // the hand's least clearance in its swept test
    };
    std::vector<Valid> samples;
    auto start = Clock::now();
    for (int i = 0; i < params_.n1; ++i) {
      for (int j = 0; j < params_.n2; ++j) {
        if (stopRequested(in_)) return;  // planInsertion throws InsertionStopped
        ++out.report.attempts;
        const Eigen::Vector3d epsilon(shift(rng), shift(rng), shift(rng));
        const auto sample = sampleEndEffectorPositions(best.p_T, p_N, v, epsilon);
        if (!sample) continue;
        ++out.report.line_valid;
        double least = 0.0;
        if (!handPasses(R_hold, best.p_T, sample->first, sample->second, out.report, &least)) {
          ++out.report.hand_rejected;
          continue;
        }
        samples.push_back({sample->first, sample->second, least});
        break;
      }
    }
    out.times.sampling_s += secondsSince(start);
    out.report.valid_samples = static_cast<int>(samples.size());

    // Fig. 4, lines 24-32: insert each with obstacle avoidance off, summing the
    // negative signed distances at the waypoints and between them. The
    // roomiest first (the hand's clearance in its swept test): the best
    // insertion is then usually found early and the bound cuts the others
    // short. The choice is the same in any order.
    std::stable_sort(samples.begin(), samples.end(),
                     [](const Valid& a, const Valid& b) { return a.least_mm > b.least_mm; });
    start = Clock::now();
    for (const Valid& sample : samples) {
      if (stopRequested(in_)) return;  // planInsertion throws InsertionStopped
      // A bound without IK: the insertion's least distance is at most the
      // hand's own along the same segment (IK puts the hand within the
      // reached tolerance of those poses). Once the best touches nothing,
      // a sample whose hand alone comes nearer cannot beat it, nor can the
      // ones after it (sorted). Not where the swept test's lookahead capped
      // the hand's clearance.
      if (best.found() && best.score.neg_dist_sum == 0.0 && sample.least_mm < kSweepLookaheadMm &&
          sample.least_mm + opt_.reached_tolerance_mm <= best.score.least_mm) {
        break;
      }
      insertSample(q_T, sample.p_TS, sample.p_NS, theta_rad, R_hold, best, out.report);
    }
    out.times.insertion_s += secondsSince(start);
  }

  // The whole hand's test of a sample that passed the fingers' lines: the
  // hand's shapes, rigid in the insertion orientation, translated from p_TS
  // toward p_NS, must touch nothing until the fingertip is where success asks
  // it to be (inside task.gap, or depth_without_gap_mm past p_T), checked by
  // conservative advancement (a translated shape at distance d may move d).
  // Beyond that point the paper's insertion may penetrate and is trimmed.
  bool handPasses(const Eigen::Matrix3d& R_hold, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_TS,
                  const Eigen::Vector3d& p_NS, AngleReport& report, double* least_mm) {
    ++counters_.hand_sweeps;
    const Eigen::Vector3d toward_goal = (in_.waypoints.back() - p_T).normalized();
    const auto& gap = in_.gap;
    const auto arrived = [&](const Eigen::Vector3d& tip) {
      return gap ? gapContains(*gap, tip) : (tip - p_T).dot(toward_goal) >= opt_.depth_without_gap_mm;
    };
    const HandSweep sweep = sweepRigidHand(evaluator_, rigid_, body_poses_, R_hold, p_TS, p_NS, arrived,
                                           opt_.sweep_min_step_mm, kSweepLookaheadMm);
    *least_mm = sweep.least_mm;
    if (sweep.passed) return true;
    const double depth = (sweep.tip_W - p_T).dot(toward_goal);
    if (std::isnan(report.blocked_depth_mm) || depth > report.blocked_depth_mm) {
      report.blocked_depth_mm = depth;
      report.blocking_obstacle = obstacleName(sweep.obstacle);
      report.blocking_shape = sweep.part >= 0 ? rigid_.part[sweep.part] : "hand";
    }
    return false;
  }

  // Fig. 5, PREDICTMANIKINCONFIG. The paper solves Eq. 2 to the position
  // (line 6), sets the wrist rotation joint to theta (line 7), reads the
  // fingertip orientation (line 8) and solves again to the position with that
  // orientation (line 9). Line 6's orientation target "I_3" is read as no
  // orientation constraint. Without `R_target` the wrist rotation joint is
  // set to theta and held, and a single solve brings the fingertip to the
  // position: along a warm-started trace both reach the same posture, at
  // half the solves. With `R_target` (the approach and the insertion) the
  // fingertip's orientation is a target and the wrist rotation is free.
  // colli_avoid switches the obstacles' potential; self-collision avoidance
  // stays on always (the paper: IK keeps the RSS models from intersecting).
  Eigen::VectorXd predictManikinConfig(const Eigen::VectorXd& q_in, const Eigen::Vector3d& p_target, double theta_rad,
                                       bool colli_avoid, const Eigen::Matrix3d* R_target) {
    Eigen::VectorXd q = q_in;
    if (!R_target) q[hand_.wrist_rotation] = theta_rad;
    configureStep(base_problem_, hand_, p_target, R_target, colli_avoid, static_cast<int>(model_.body.shapes.size()),
                  &evaluator_.world());
    ++counters_.ik_solves;
    last_ik_ = ik_->solve(base_problem_, q);
    if (!reached()) ++counters_.ik_failures;
    return q;
  }
  // Whether the last solve met its targets within the reached tolerances.
  bool reached() const { return reached(opt_.reached_tolerance_mm, opt_.reached_tolerance_deg); }
  bool reached(double position_tolerance_mm, double orientation_tolerance_deg) const {
    if (last_ik_.status == IkStatus::kFailed) return false;
    return last_ik_.converged() || (last_ik_.position_error_mm <= position_tolerance_mm &&
                                    last_ik_.orientation_error_rad <= orientation_tolerance_deg * kDegToRad);
  }

  std::string obstacleName(int index) const {
    const auto& obstacles = in_.scene->obstacles;
    return index >= 0 && index < static_cast<int>(obstacles.size()) ? obstacles[index].name : "(unknown)";
  }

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
    const Eigen::Vector3d shift = projectedShift(epsilon, p_T, p_N);
    const Eigen::Vector3d p_TS = p_T + shift;
    const Eigen::Vector3d p_NS = p_N + shift;
    // The unshifted lines (t = 0) were tested by the caller. The fully
    // shifted ones go first: most rejections happen there.
    for (int k = opt_.sweep_steps; k >= 1; --k) {
      const double t = static_cast<double>(k) / opt_.sweep_steps;
      for (const Eigen::Vector3d& vf : v) {
        ++counters_.segment_tests;
        if (evaluator_.world().segmentHits(p_T + vf + t * shift, p_N + vf + t * shift)) return std::nullopt;
      }
    }
    return std::make_pair(p_TS, p_NS);
  }

  void insertSample(const Eigen::VectorXd& q_T, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                    double theta_rad, const Eigen::Matrix3d& R_hold, AngleCandidate& best, AngleReport& report) {
    std::vector<Eigen::VectorXd> configs;
    configs.reserve(params_.insertion_steps + 1);
    InsertionScore score;
    Eigen::VectorXd q = q_T;
    for (int k = 0; k <= params_.insertion_steps; ++k) {
      const double t = static_cast<double>(k) / params_.insertion_steps;
      const Eigen::VectorXd q_prev = q;
      const Eigen::VectorXd q_next = predictManikinConfig(q, p_TS + t * (p_NS - p_TS), theta_rad, false, &R_hold);
      // A solve that did not reach its target is not a reached configuration:
      // the insertion ends at the last one that was.
      if (!reached()) {
        ++report.ik_failures;
        break;
      }
      q = q_next;
      // Distances beyond the least so far (or beyond contact) change neither
      // the sum nor the least: the backend may stop looking there.
      if (k > 0) score.add(evaluator_.interpolatedDistance(q_prev, q, 2, std::max(score.least_mm, 0.0)));
      score.add(evaluator_.signedDistance(q, std::max(score.least_mm, 0.0)).distance_mm);
      configs.push_back(q);
      // Bound: a sample already worse than the best at this angle cannot replace it.
      if (best.found() && score.cannotBeat(best.score)) return;
    }
    if (configs.empty() || (best.found() && !score.betterThan(best.score))) return;
    best.insertion = std::move(configs);
    best.p_TS = p_TS;
    best.p_NS = p_NS;
    best.score = score;
  }

  const InsertionInputs& in_;
  const StudyParameters& params_;
  const InsertionOptions& opt_;
  const ManikinModel& model_;
  const HandInfo& hand_;
  PoseEvaluator evaluator_;
  IkProblem base_problem_;
  RigidHand rigid_;
  std::vector<Eigen::Isometry3d> body_poses_;  // scratch for the rigid hand's queries
  Eigen::Vector3d medial_W_ = Eigen::Vector3d::UnitY();
  IkSolver* ik_ = nullptr;
  const SharedTrace* shared_ = nullptr;
  std::size_t shared_length_ = 0;
  Eigen::Matrix3d R_insert_ = Eigen::Matrix3d::Identity();  // the insertion orientation of the last traceTo
  IkResult last_ik_;
  Counters counters_;
};


// Section 4.2, last paragraphs: remove every configuration from the first one
// in collision to the end, then drag the fingertip on toward p_N with
// collision avoidance on, to (1) keep the clearance and (2) go as deep as
// possible.
Motion trimAndImprove(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c) {
  PoseEvaluator& eval = search.evaluator();
  const ManikinModel& model = eval.model();
  const HandInfo& hand = model.hand(in.side);
  const InsertionOptions& opt = in.options;
  const Eigen::Vector3d& p_N = in.waypoints.back();
  const Eigen::Vector3d direction = (p_N - c.p_T).normalized();

  Motion m;
  m.theta_deg = sweepAngleDeg(in.parameters, c.angle_index);
  m.p_T = c.p_T;
  m.p_TS = c.p_TS;
  m.p_NS = c.p_NS;
  m.neg_dist_sum = c.score.neg_dist_sum;
  m.configurations = c.trace;
  m.configurations.insert(m.configurations.end(), c.insertion.begin(), c.insertion.end());
  const DenseCheck check = denseCheck(eval, m.configurations, opt.dense_step_mm, opt.self_contact_mm,
                                     search.sharedTrace().check, c.shared_length);
  if (check.first_bad < m.configurations.size()) {
    const Eigen::Vector3d tip = eval.framePosition(m.configurations[check.first_bad], hand.end_effector);
    m.first_contact_depth_mm = (tip - c.p_T).dot(direction);
    m.first_contact_shape = shapePart(search.rigid(), model, check.contact.shape);
    m.first_contact_self = check.bad_is_self;
    m.first_contact_obstacle = check.bad_is_self ? "the manikin's own " + shapePart(search.rigid(), model, check.contact.obstacle)
                                                 : search.obstacleName(check.contact.obstacle);
    m.first_contact_point_W = check.contact.p_W_obstacle;
  }
  m.configurations.resize(std::max<std::size_t>(check.first_bad, 1));
  // What is appended from here on is checked as densely before it is kept,
  // so the motion's least distances are kept up to date rather than re-checked.
  double least = check.min_distance_mm;
  double least_self = check.min_self_distance_mm;
  const auto stepFree = [&](const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) {
    const StepDistances d = stepDistances(eval, &qa, qb, opt.dense_step_mm, std::max(least, 0.0),
                                          std::max(least_self, opt.self_contact_mm), opt.self_contact_mm);
    if (d.obstacle_mm <= 0.0 || d.self_mm <= opt.self_contact_mm) return false;
    least = std::min(least, d.obstacle_mm);
    least_self = std::min(least_self, d.self_mm);
    return true;
  };

  // The hand first keeps the orientation the insertion gave it (inside the
  // opening it translates, as it went in); where that cannot go on, it may
  // turn, the wrist rotation held. An unreached solve is never kept.
  const Eigen::Matrix3d R_hold = eval.framePose(m.configurations.back(), hand.end_effector).linear();
  const DragSolve solve = [&](const Eigen::VectorXd& q, const Eigen::Vector3d& target,
                              bool turn) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd q_new = turn ? search.predictManikinConfig(q, target, q[hand.wrist_rotation], true, nullptr)
                                 : search.predictManikinConfig(q, target, c.theta_rad, true, &R_hold);
    if (!search.reached()) return std::nullopt;
    return q_new;
  };
  const std::vector<Eigen::VectorXd> dragged =
      dragToward(eval, hand.end_effector, m.configurations.back(), p_N,
                 {opt.drag_step_mm, opt.drag_min_step_mm, opt.drag_max_step_mm, opt.drag_max_steps}, solve,
                 stepFree);
  m.configurations.insert(m.configurations.end(), dragged.begin(), dragged.end());
  const Eigen::VectorXd q = m.configurations.back();
  const Eigen::Vector3d tip = eval.framePosition(q, hand.end_effector);
  // (1) the clearance: settle at the reached fingertip position with the
  // repulsive potential on, kept when it adds clearance.
  double goal_clearance = eval.signedDistance(q).distance_mm;
  const Eigen::VectorXd q_settled = search.predictManikinConfig(q, tip, c.theta_rad, true, &R_hold);
  if (search.reached() && (eval.framePosition(q_settled, hand.end_effector) - tip).norm() < 0.5) {
    const double d_settled = eval.signedDistance(q_settled).distance_mm;
    if (d_settled > goal_clearance && stepFree(q, q_settled)) {
      m.configurations.push_back(q_settled);
      goal_clearance = d_settled;
    }
  }

  // The kept prefix is free, and so is all that was appended; a motion bad
  // from its first configuration on is bad in the way that configuration is.
  m.collision_free = check.first_bad > 0 || check.bad_is_self;
  m.self_collision_free = check.first_bad > 0 || !check.bad_is_self;
  m.min_signed_distance_mm = least;
  m.min_self_distance_mm = least_self;
  m.goal_clearance_mm = goal_clearance;
  const Eigen::Vector3d p_final = eval.framePosition(m.configurations.back(), hand.end_effector);
  m.insertion_depth_mm = (p_final - c.p_T).dot(direction);
  const auto& gap = in.gap;
  m.inside_gap = gap ? gapContains(*gap, p_final) : m.insertion_depth_mm >= opt.depth_without_gap_mm;
  return m;
}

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

// Why no angle gave an insertion to score, in a designer's words: which
// step stopped most angles, with the details of one.
std::string searchFailure(const std::vector<AngleReport>& angles, std::size_t count) {
  int unseen = 0, ik = 0, aligned = 0, blocked_lines = 0, sampled = 0;
  const AngleReport* deepest = nullptr;
  const AngleReport* example_aligned = nullptr;
  const AngleReport* example_ik = nullptr;
  for (const AngleReport& a : angles) {
    if (a.stop == AngleStop::kUnseen) {
      ++unseen;
    } else if (a.stop == AngleStop::kIk) {
      ++ik;
      example_ik = &a;
    } else if (a.stop == AngleStop::kHandTouches || a.stop == AngleStop::kApproach) {
      ++aligned;
      example_aligned = &a;
    } else if (a.stop == AngleStop::kFingerLines) {
      ++blocked_lines;
    } else {
      ++sampled;
      if (!std::isnan(a.blocked_depth_mm) && (!deepest || a.blocked_depth_mm > deepest->blocked_depth_mm)) deepest = &a;
    }
  }
  const std::string of = " of " + std::to_string(count) + " roll angles";
  if (unseen == static_cast<int>(count)) return "no waypoint of the sphere path sees the goal p_G";
  std::string why = "no insertion to try at any roll angle:";
  std::string sep = " ";
  if (sampled > 0) {
    why += sep + std::to_string(sampled) + of + " found no shifted insertion the hand passes";
    if (deepest) {
      char text[160];
      std::snprintf(text, sizeof text, " (deepest at theta %.0f deg: the %s met '%s' %.0f mm past p_T)",
                    deepest->theta_deg, deepest->blocking_shape.c_str(), deepest->blocking_obstacle.c_str(),
                    deepest->blocked_depth_mm);
      why += text;
    }
    sep = "; ";
  }
  // One angle's note stands for its kind, and says which angle it is.
  const auto at = [](const AngleReport& a) {
    return " (theta " + std::to_string(static_cast<int>(std::lround(a.theta_deg))) + " deg)";
  };
  if (aligned > 0) {
    why += sep + std::to_string(aligned) + of + ": " + example_aligned->note + at(*example_aligned);
    sep = "; ";
  }
  if (blocked_lines > 0) {
    why += sep + std::to_string(blocked_lines) + of + ": the fingers' lines from p_T to p_G hit an obstacle";
    sep = "; ";
  }
  if (ik > 0) {
    why += sep + std::to_string(ik) + of + " (IK failures decided these): " + example_ik->note + at(*example_ik);
    sep = "; ";
  }
  if (unseen > 0) why += sep + std::to_string(unseen) + of + ": no waypoint sees p_G";
  return why;
}

// Why the best insertion did not succeed, in a designer's words: where the
// hand stopped, what touched what, how wide the opening is there against the
// hand's thickness and breadth, how far the fingertip is from the gap.
std::string insertionFailure(AngleSearch& search, const InsertionInputs& in, const Motion& best) {
  PoseEvaluator& eval = search.evaluator();
  const ManikinModel& model = eval.model();
  const HandInfo& hand = model.hand(in.side);
  const Eigen::Vector3d tip = eval.framePosition(best.configurations.back(), hand.end_effector);
  char text[512];
  std::string why;
  if (!best.collision_free || !best.self_collision_free) {
    std::snprintf(text, sizeof text, "the motion at theta %.0f deg is not free from its first configuration on (%s)",
                  best.theta_deg, best.first_contact_obstacle.c_str());
    return text;
  }
  const double depth = best.insertion_depth_mm;
  const Eigen::Vector3d& p_N = in.waypoints.back();
  const std::string touched = best.first_contact_self ? best.first_contact_obstacle : "'" + best.first_contact_obstacle + "'";
  if (best.first_contact_obstacle.empty()) {
    std::snprintf(text, sizeof text, "at theta %.0f deg the fingertip went %.0f mm past p_T without touching anything",
                  best.theta_deg, std::max(0.0, depth));
    why = text;
  } else if (!(best.first_contact_depth_mm >= 0.0)) {
    // The contact came before the insertion began: on the way to p_T.
    std::snprintf(text, sizeof text,
                  "the hand did not reach the opening: at theta %.0f deg the %s touched %s on the way, %.0f mm before "
                  "p_T (the start of the straight insertion), %.0f mm from p_G",
                  best.theta_deg, best.first_contact_shape.c_str(), touched.c_str(), -best.first_contact_depth_mm,
                  (p_N - tip).norm());
    why = text;
    // The opening: the narrowest place of the sphere path's last stretch.
    const auto& p = in.waypoints;
    std::size_t narrowest_k = p.size() - 1;
    double least = std::numeric_limits<double>::infinity(), along = 0.0;
    for (std::size_t k = p.size() - 1; k > 0 && along < kOpeningSearchMm; --k) {
      along += (p[k] - p[k - 1]).norm();
      const double clear = eval.world().sphereDistance(p[k - 1], 0.0);
      if (clear < least) {
        least = clear;
        narrowest_k = k - 1;
      }
    }
    if (std::isfinite(least) && narrowest_k + 1 < p.size()) {
      const auto [narrowest, widest] = openingWidths(eval.world(), p[narrowest_k], p[narrowest_k + 1] - p[narrowest_k]);
      std::snprintf(text, sizeof text,
                    "; the sphere path's narrowest place before p_G is %.0f mm wide (%.0f mm across the other way), "
                    "the hand %.0f mm thick at the knuckles and %.0f mm broad",
                    narrowest, widest, hand.hand_thickness_mm, search.rigid().breadth_mm);
      why += text;
    }
    return why;
  } else {
    std::snprintf(text, sizeof text,
                  "the hand stopped at the opening: at theta %.0f deg the %s met %s %.0f mm past p_T, and the "
                  "fingertip ends %.0f mm past p_T",
                  best.theta_deg, best.first_contact_shape.c_str(), touched.c_str(), best.first_contact_depth_mm,
                  std::max(0.0, depth));
    why = text;
  }
  // The opening: the narrowest place of the straight insertion p_T -> p_N.
  const Eigen::Vector3d direction = (p_N - best.p_T).normalized();
  const double length = (p_N - best.p_T).norm();
  double least = std::numeric_limits<double>::infinity();
  Eigen::Vector3d narrowest_at = p_N;
  for (double t = 0.0; t <= length; t += 1.0) {
    const double clear = eval.world().sphereDistance(best.p_T + t * direction, 0.0);
    if (clear < least) {
      least = clear;
      narrowest_at = best.p_T + t * direction;
    }
  }
  if (std::isfinite(least)) {
    const auto [narrowest, widest] = openingWidths(eval.world(), narrowest_at, direction);
    std::snprintf(text, sizeof text,
                  "; the opening along the insertion is %.0f mm at its narrowest and %.0f mm across the other way, "
                  "the hand %.0f mm thick at the knuckles and %.0f mm broad",
                  narrowest, widest, hand.hand_thickness_mm, search.rigid().breadth_mm);
    why += text;
  }
  const auto& gap = in.gap;
  if (gap) {
    std::snprintf(text, sizeof text, "; it ends %.0f mm from p_G, outside the gap box", (in.waypoints.back() - tip).norm());
  } else {
    std::snprintf(text, sizeof text, "; success needs %.0f mm", in.options.depth_without_gap_mm);
  }
  return why + text;
}

}  // namespace

HandPlan planInsertion(const InsertionInputs& in) {
  const StudyParameters& params = in.parameters;
  const Backends& backends = *in.backends;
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
    w.world = backends.collision->clone();
    w.search = std::make_unique<AngleSearch>(in, *w.world);
    return w;
  };

  HandPlan plan;
  plan.side = in.side;
  SharedTrace shared;
  {
    const auto trace_start = Clock::now();
    Worker w = make_worker();
    const std::unique_ptr<IkSolver> ik = backends.ik->clone();
    w.search->setIk(*ik);
    const long before = w.search->evaluator().distanceQueries();
    w.search->traceShared(shared);
    std::vector<Eigen::VectorXd> motion{in.q_I};
    motion.insert(motion.end(), shared.q.begin(), shared.q.end());
    shared.check = denseCheck(w.search->evaluator(), motion, in.options.dense_step_mm, in.options.self_contact_mm);
    shared.counters.distance_queries = w.search->evaluator().distanceQueries() - before;
    addCounters(plan.counters, shared.counters);
    plan.times.trace_s += secondsSince(trace_start);
  }
  std::vector<AngleOutcome> outcomes(angles.size());
  std::mutex progress_mutex;
  int done = 0;
  const auto search_start = Clock::now();
  parallelFor<Worker>(static_cast<int>(angles.size()), threads, in, make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = backends.ik->clone();
    w.search->setIk(*ik);
    w.search->setSharedTrace(shared);
    outcomes[i] = w.search->searchAngle(i, angles[i]);
    if (in.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      in.progress(++done, static_cast<int>(angles.size()));
    }
  });
  plan.times.search_wall_s = secondsSince(search_start);
  if (stopRequested(in)) throw InsertionStopped("the wrist-angle search");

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
    plan.reason = searchFailure(plan.angles, angles.size());
    return plan;
  }

  // Trim and improve the best few, in parallel; the chosen plan is the best
  // by negDistSum among those that succeed, else the best by negDistSum.
  const int keep = std::min<int>(static_cast<int>(ranked.size()), std::max(params.top_n, in.options.min_improved));
  std::vector<Motion> motions(keep);
  const auto improve_start = Clock::now();
  std::vector<Counters> improve_counters(keep);
  parallelFor<Worker>(keep, std::min(threads, keep), in, make_worker, [&](Worker& w, int i) {
    const std::unique_ptr<IkSolver> ik = backends.ik->clone();
    w.search->setIk(*ik);
    w.search->setSharedTrace(shared);
    const long before = w.search->evaluator().distanceQueries();
    motions[i] = trimAndImprove(*w.search, in, *ranked[i]);
    improve_counters[i] = w.search->counters();
    improve_counters[i].distance_queries = w.search->evaluator().distanceQueries() - before;
    w.search->counters() = {};
  });
  plan.times.improvement_s = secondsSince(improve_start);
  if (stopRequested(in)) throw InsertionStopped("the improvement of the best insertions");
  for (const Counters& c : improve_counters) addCounters(plan.counters, c);

  std::stable_partition(motions.begin(), motions.end(), [](const Motion& m) { return m.success(); });
  motions.resize(std::min<std::size_t>(motions.size(), static_cast<std::size_t>(params.top_n)));
  plan.alternatives = std::move(motions);
  if (!plan.success()) {
    Worker w = make_worker();
    plan.reason = insertionFailure(*w.search, in, plan.alternatives.front());
  }
  return plan;
}

}  // namespace narrowgap
