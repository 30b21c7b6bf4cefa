// One thread's machinery for Figs. 4 to 6 of the paper: the trace every roll
// angle shares, and, per roll angle, p_T, the approach, the Fig. 6 sampling
// and the insertion of each valid sample (AngleSearch). The members are
// defined in angle_search.cpp (the trace, p_T, the approach, the IK step) and
// angle_sampling.cpp (sampling and insertion). Private to
// framework/insertion/src.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/insertion/insertion_steps.h"
#include "narrowgap/insertion/pose_evaluator.h"

namespace narrowgap::insertion_internal {

// The best insertion found at one angle.
struct AngleCandidate {
  int angle_index = -1;
  double theta_rad = 0.0;
  std::vector<Eigen::VectorXd> trace;      // q_I, then q at p_1..p_T
  std::vector<Eigen::VectorXd> insertion;  // q along p_TS -> p_NS
  Eigen::Vector3d p_T = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_TS = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_NS = Eigen::Vector3d::Zero();
  InsertionScore score;           // negDistSum and the least distance, of the insertion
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

// The trace every roll angle shares: q at p_1, p_2, ... until IK could not
// follow (failure says where).
struct SharedTrace {
  std::vector<Eigen::VectorXd> q;
  std::string failure;
  Counters counters;
  DenseCheck check;  // of q_I, q[0], q[1], ...: each angle's motion starts with a part of it
};

// One thread's machinery for Figs. 4 to 6.
class AngleSearch {
 public:
  AngleSearch(const InsertionInputs& inputs, CollisionWorld& world);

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

  // One roll angle from p_T to its best insertion (angle_search.cpp).
  AngleOutcome searchAngle(int angle_index, double theta_rad);

  // p_T: scanning back from p_{N-1}, the first waypoint that sees p_N and at
  // which the hand, aligned with the insertion and rolled by theta, keeps
  // hand_standoff_mm from every obstacle: the insertion starts just outside
  // the opening ("close to the opening of the narrow gap", section 4), not
  // wherever p_N first came into view.
  std::optional<std::size_t> chooseInsertionStart(double theta_rad, AngleReport& report, std::size_t scan_from);

  // Whether the angle's own part of the trace (the approach, after the
  // shared trace) is free of obstacles and of self-contact, densely.
  // Returns what touched, in a designer's words, or nothing when it is free.
  std::optional<std::string> approachContact(const std::vector<Eigen::VectorXd>& trace);

  // The part of Fig. 4, lines 3-12 that every roll angle shares (see
  // angle_search.cpp).
  void traceShared(SharedTrace& shared);

  // Fig. 4, lines 3-12 for one roll angle: returns q_T, or nothing (note
  // set) when IK could not follow (see angle_search.cpp).
  std::optional<Eigen::VectorXd> traceTo(std::size_t k_T, double theta_rad, std::vector<Eigen::VectorXd>& trace,
                                         AngleReport& report);

  // Fig. 4, lines 16-35 at q_T: up to n1 valid samples of up to n2 attempts
  // each, each valid one inserted and scored (angle_sampling.cpp).
  void sampleAndInsert(const Eigen::VectorXd& q_T, const Eigen::Matrix3d& R_insert, double theta_rad,
                       std::mt19937_64& rng, std::normal_distribution<double>& shift, AngleOutcome& out);

  // The whole hand's test of a sample that passed the fingers' lines
  // (angle_sampling.cpp).
  bool handPasses(const Eigen::Matrix3d& R_hold, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_TS,
                  const Eigen::Vector3d& p_NS, AngleReport& report, double* least_mm);

  // Fig. 5, PREDICTMANIKINCONFIG (see angle_search.cpp).
  Eigen::VectorXd predictManikinConfig(const Eigen::VectorXd& q_in, const Eigen::Vector3d& p_target, double theta_rad,
                                       bool colli_avoid, const Eigen::Matrix3d* R_target);
  // Whether the last solve met its targets within the reached tolerances.
  bool reached() const { return reached(opt_.reached_tolerance_mm, opt_.reached_tolerance_deg); }
  bool reached(double position_tolerance_mm, double orientation_tolerance_deg) const;

  std::string obstacleName(int index) const;

 private:
  // A sample that passed the fingers' lines and the whole hand's test.
  struct ValidSample {
    Eigen::Vector3d p_TS, p_NS;
    double least_mm;  // the hand's least clearance in its swept test
  };

  AngleOutcome& finish(AngleOutcome& out, long queries_before);

  // searchAngle's first step: p_T and a free approach to it, tried again
  // from farther out when the approach touches. Returns q_T, or nothing
  // (the report says why).
  std::optional<Eigen::VectorXd> approachInsertionStart(double theta_rad, AngleCandidate& best, AngleReport& report);
  // The note of an angle whose samples all failed the tests.
  static void noteNoValidSample(AngleReport& report);

  // The fingertip offsets v_I, v_M, v_R in the insertion orientation, or
  // nothing (report set) when a finger's own line already hits an obstacle.
  std::optional<std::array<Eigen::Vector3d, 3>> fingerOffsets(const Eigen::VectorXd& q_T, const Eigen::Matrix3d& R_hold,
                                                              AngleOutcome& out);
  // Fig. 4, lines 17-22. False when a stop was requested.
  bool drawValidSamples(const Eigen::Matrix3d& R_hold, const std::array<Eigen::Vector3d, 3>& v, std::mt19937_64& rng,
                        std::normal_distribution<double>& shift, AngleOutcome& out, std::vector<ValidSample>& samples);
  // Fig. 4, lines 24-32.
  void insertValidSamples(const Eigen::VectorXd& q_T, double theta_rad, const Eigen::Matrix3d& R_hold,
                          std::vector<ValidSample>& samples, AngleOutcome& out);

  // Fig. 6, SAMPLEENDEFFECTORPOSITIONS with the shift epsilon drawn by the
  // caller (angle_sampling.cpp).
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> sampleEndEffectorPositions(
      const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_N, const std::array<Eigen::Vector3d, 3>& v,
      const Eigen::Vector3d& epsilon);

  void insertSample(const Eigen::VectorXd& q_T, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                    double theta_rad, const Eigen::Matrix3d& R_hold, AngleCandidate& best, AngleReport& report);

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

}  // namespace narrowgap::insertion_internal
