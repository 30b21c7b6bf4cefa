// AngleSearch's sampling and insertion at p_T (Fig. 4, lines 16-35, and
// Fig. 6): the fingers' offsets, the shifted samples each finger line and
// then the whole hand must pass, and the insertion of each valid sample,
// scored by negDistSum. The trace and the approach to p_T are in
// angle_search.cpp.
#include <algorithm>
#include <cmath>

#include "angle_search.h"
#include "narrowgap/insertion/gap_region.h"
#include "search_common.h"

namespace narrowgap::insertion_internal {

namespace {

// How far ahead the hand's swept test looks in one distance query, mm.
constexpr double kSweepLookaheadMm = 25.0;

}  // namespace

void AngleSearch::sampleAndInsert(const Eigen::VectorXd& q_T, const Eigen::Matrix3d& R_insert, double theta_rad,
                                  std::mt19937_64& rng, std::normal_distribution<double>& shift, AngleOutcome& out) {
  const Eigen::Matrix3d& R_hold = R_insert;
  const std::optional<std::array<Eigen::Vector3d, 3>> v = fingerOffsets(q_T, R_hold, out);
  if (!v) return;
  std::vector<ValidSample> samples;
  if (!drawValidSamples(R_hold, *v, rng, shift, out, samples)) return;  // planInsertion throws InsertionStopped
  insertValidSamples(q_T, theta_rad, R_hold, samples, out);
}

// The displacement vectors v_I, v_M, v_R from the middle fingertip to the
// index, middle and ring fingertips, constant for the flat hand: taken in
// world coordinates at q_T, where the insertion keeps the hand's orientation.
// They and the rigid hand are taken in the insertion orientation itself,
// which the insertion then holds: the approach may end a few degrees off it
// (approach_tolerance_deg), and the first insertion steps, with the
// obstacles' potential off, bring the hand onto it.
std::optional<std::array<Eigen::Vector3d, 3>> AngleSearch::fingerOffsets(const Eigen::VectorXd& q_T,
                                                                         const Eigen::Matrix3d& R_hold,
                                                                         AngleOutcome& out) {
  const AngleCandidate& best = out.candidate;
  const Eigen::Vector3d& p_N = in_.waypoints.back();
  const Eigen::Isometry3d X_WEF = evaluator_.framePose(q_T, hand_.end_effector);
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
      return std::nullopt;
    }
  }
  return v;
}

// Up to n1 valid samples, each of up to n2 attempts. The draws' order (three
// per attempt, attempt after attempt) is the angle's random stream: it must
// not change, or neither would the results.
bool AngleSearch::drawValidSamples(const Eigen::Matrix3d& R_hold, const std::array<Eigen::Vector3d, 3>& v,
                                   std::mt19937_64& rng, std::normal_distribution<double>& shift, AngleOutcome& out,
                                   std::vector<ValidSample>& samples) {
  const AngleCandidate& best = out.candidate;
  const Eigen::Vector3d& p_N = in_.waypoints.back();
  const auto start = Clock::now();
  for (int i = 0; i < params_.n1; ++i) {
    for (int j = 0; j < params_.n2; ++j) {
      if (stopRequested(in_)) return false;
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
  return true;
}

// Each valid sample inserted with obstacle avoidance off, summing the
// negative signed distances at the waypoints and between them. The roomiest
// first (the hand's clearance in its swept test): the best insertion is then
// usually found early and the bound cuts the others short. The choice is the
// same in any order.
void AngleSearch::insertValidSamples(const Eigen::VectorXd& q_T, double theta_rad, const Eigen::Matrix3d& R_hold,
                                     std::vector<ValidSample>& samples, AngleOutcome& out) {
  AngleCandidate& best = out.candidate;
  std::stable_sort(samples.begin(), samples.end(),
                   [](const ValidSample& a, const ValidSample& b) { return a.least_mm > b.least_mm; });
  const auto start = Clock::now();
  for (const ValidSample& sample : samples) {
    if (stopRequested(in_)) return;  // planInsertion throws InsertionStopped
    // A bound without IK: the insertion's least distance is at most the
    // hand's own along the same segment (IK puts the hand within the
    // reached tolerance of those poses). Once the best touches nothing, a
    // sample whose hand alone comes nearer cannot beat it, nor can the ones
    // after it (sorted). Not where the swept test's lookahead capped the
    // hand's clearance.
    if (best.found() && best.score.neg_dist_sum == 0.0 && sample.least_mm < kSweepLookaheadMm &&
        sample.least_mm + opt_.reached_tolerance_mm <= best.score.least_mm) {
      break;
    }
    insertSample(q_T, sample.p_TS, sample.p_NS, theta_rad, R_hold, best, out.report);
  }
  out.times.insertion_s += secondsSince(start);
}

// The hand's shapes, rigid in the insertion orientation, translated from
// p_TS toward p_NS, must touch nothing until the fingertip is where success
// asks it to be (inside task.gap, or depthWithoutGapMm past p_T), checked
// by conservative advancement (a translated shape at distance d may move d).
// Beyond that point the paper's insertion may penetrate and is trimmed.
bool AngleSearch::handPasses(const Eigen::Matrix3d& R_hold, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_TS,
                             const Eigen::Vector3d& p_NS, AngleReport& report, double* least_mm) {
  ++counters_.hand_sweeps;
  const Eigen::Vector3d toward_goal = (in_.waypoints.back() - p_T).normalized();
  const auto& gap = in_.gap;
  const double depth_needed = depthWithoutGapMm(opt_, p_T, in_.waypoints.back());
  const auto arrived = [&](const Eigen::Vector3d& tip) {
    return gap ? gapContains(*gap, tip) : (tip - p_T).dot(toward_goal) >= depth_needed;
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

// Each finger's line p_T + v -> p_N + v is mapped onto its shifted line by
// sweeping both ends (line 12-18); any contact rejects the sample. Line
// 13-14 of the paper write p_T and p_N where p_T + v and p_N + v are meant
// (the sweep starts on the finger's own line); that is what is done.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> AngleSearch::sampleEndEffectorPositions(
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

// One sample's insertion, p_TS -> p_NS in insertion_steps steps, kept as the
// angle's best when it scores better.
void AngleSearch::insertSample(const Eigen::VectorXd& q_T, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                               double theta_rad, const Eigen::Matrix3d& R_hold, AngleCandidate& best,
                               AngleReport& report) {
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

}  // namespace narrowgap::insertion_internal
