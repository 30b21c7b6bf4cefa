// The insertion planner: section 4 of the paper (Figs. 4 to 6), for one hand.
//
// Given the discretised sphere path p_1..p_N (p_1 = p_I, p_N = p_G), for each
// roll angle theta of the hand about the insertion direction it chooses p_T,
// the waypoint nearest the opening from which p_N is visible and the hand,
// aligned with p_T -> p_N and rolled by theta, is still clear of everything;
// traces the path to p_T with collision avoidance on, turning the hand into
// that orientation over the last stretch (Fig. 4, lines 2-15); samples
// shifted insertion segments p_TS -> p_NS tested with the fingers' line
// segments (Fig. 6) and then with the whole hand's shapes swept along them;
// inserts the hand along each with obstacle avoidance off (self-collision
// avoidance stays on), and scores it by negDistSum, the sum of the negative
// signed distances (Fig. 4, lines 16-35). The best motions are trimmed at
// their first configuration in collision with an obstacle or with the body
// itself, and improved with collision avoidance on (section 4.2, last
// paragraph). docs/planner.md says where this reads the paper one way.
//
// Beyond the paper: the angles are searched in parallel (each angle has its
// own random stream derived from the seed, so the result is the same for any
// thread count), and the best few distinct goal configurations are returned.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "narrowgap/geometry.h"
#include "narrowgap/insertion/backends.h"
#include "narrowgap/insertion/parameters.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap {

// The planner's fixed choices, each documented, with the study's parameters
// beside them in InsertionInputs. Lengths mm, angles degrees.
struct InsertionOptions {
  int sweep_steps = 10;        // steps mapping a finger's line onto its shifted line (Fig. 6, line 12)
  double dense_step_mm = 1.0;  // no body shape moves more than this between checked states
  // The drag toward p_N (section 4.2, last paragraph).
  double drag_step_mm = 4.0;
  double drag_min_step_mm = 0.5;
  double drag_max_step_mm = 8.0;
  int drag_max_steps = 80;
  // Path length before p_T over which the hand turns from the traced
  // orientation into the insertion orientation.
  double approach_length_mm = 200.0;
  // Share of the approach over which the hand turns; over the rest it
  // translates toward p_T in the insertion orientation.
  double approach_turn_share = 0.5;
  // Clearance the aligned hand needs at p_T: it starts the insertion outside
  // the opening. Small, so that the straight insertion is short; an approach
  // that touches on the way is tried again from farther out.
  double hand_standoff_mm = 5.0;
  // Smallest step of the hand's swept test (conservative advancement).
  double sweep_min_step_mm = 1.0;
  // An IK solve whose targets are met this closely counts as reached (the
  // shared trace, the insertion, the drag); a few degrees, since solvers that
  // weigh the targets against comfort (Ceres) stop a little short of a pose.
  double reached_tolerance_mm = 1.0;
  double reached_tolerance_deg = 3.0;
  // The approach's targets may be missed by more: it only brings the hand
  // near p_T; the insertion holds the insertion orientation itself, and its
  // first steps, the obstacles' potential off, correct the rest.
  double approach_tolerance_mm = 3.0;
  double approach_tolerance_deg = 8.0;
  // Without task.gap, how far past p_T toward p_G the fingertip must end.
  double depth_without_gap_mm = 20.0;
  // How many of the best angles are trimmed and improved: max(top_n, this).
  int min_improved = 3;
  // Self-collision counts from this signed distance down, mm. The capsules
  // enclose soft tissue: an upper arm pressed 5 mm into the chest's capsule
  // is an arm against the chest, which people do, not a limb through the
  // body. Deeper counts. (Adjacent shapes of the flat hand touch by
  // construction and are not self pairs.)
  double self_contact_mm = -5.0;
};

// Which step stopped a roll angle short of an insertion to score.
enum class AngleStop {
  kNone,         // an insertion was scored
  kUnseen,       // no waypoint of the sphere path sees p_G
  kHandTouches,  // the aligned hand touches at every waypoint that sees p_G
  kApproach,     // the approach to the opening touched, from every p_T tried
  kIk,           // IK could not follow the sphere path or turn the hand
  kFingerLines,  // the fingers' own lines from p_T to p_G hit an obstacle
  kNoSample,     // no shifted sample passed the line and hand tests
};

// What happened at one roll angle (the `angles` table of result.json).
struct AngleReport {
  double theta_deg = 0.0;
  bool visible = false;                // some waypoint p_T sees p_N
  int p_T_index = -1;                  // index of p_T among the waypoints
  int valid_samples = 0;               // samples that passed the line and hand tests (<= n1)
  int attempts = 0;                    // samples drawn (<= n1 * n2)
  int blocked_p_T = 0;                 // 1 when the fingers' own lines p_T + v -> p_N + v hit an obstacle
  int line_valid = 0;                  // samples that passed the fingers' line test
  int hand_rejected = 0;               // of those, samples the whole hand's swept test refused
  int ik_failures = 0;                 // IK solves at this angle that did not reach their targets
  std::optional<double> neg_dist_sum;  // of the best sample at this angle, mm
  std::string note;                    // why nothing was evaluated, if so
  AngleStop stop = AngleStop::kNone;   // which step that was
  // Where the hand met the opening: the obstacle the aligned hand touched
  // first in the swept test, and how far the fingertip had gone past p_T, mm.
  std::string blocking_obstacle;
  std::string blocking_shape;  // "palm", "fingers", "thumb"
  double blocked_depth_mm = std::numeric_limits<double>::quiet_NaN();
};

// A motion from the initial configuration to a goal configuration.
struct Motion {
  double theta_deg = 0.0;
  std::vector<Eigen::VectorXd> configurations;
  Eigen::Vector3d p_T = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_TS = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_NS = Eigen::Vector3d::Zero();
  double neg_dist_sum = 0.0;         // of the untrimmed insertion, mm
  bool collision_free = false;       // at every configuration and between consecutive ones
  bool self_collision_free = false;  // no self pair touches, at every configuration and between
  bool inside_gap = false;           // final fingertip in task.gap (or 20 mm past p_T when no gap)
  double insertion_depth_mm = 0.0;
  double min_signed_distance_mm = 0.0;
  double min_self_distance_mm = 0.0;
  double goal_clearance_mm = 0.0;
  // Where the untrimmed insertion first touched: obstacle name, hand part, depth past p_T.
  std::string first_contact_obstacle;
  std::string first_contact_shape;
  double first_contact_depth_mm = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d first_contact_point_W = Eigen::Vector3d::Zero();  // on the obstacle
  bool first_contact_self = false;                                  // the first contact was with the body itself
  // Balance (narrowgap/manikin/balance.h): how deep the centre of mass's
  // ground projection lies in the support polygon of both soles, mm (negative
  // outside), at the goal and the least over the motion; NaN for a manikin
  // whose feet have no sole outlines (not checked). The goal must be at least
  // the stance's margin deep, less kBalanceToleranceMm.
  double goal_balance_mm = std::numeric_limits<double>::quiet_NaN();
  double least_balance_mm = std::numeric_limits<double>::quiet_NaN();
  int least_balance_index = -1;    // the configuration where it is least
  double balance_margin_mm = 0.0;  // the stance's, in force
  // The most either sole frame left the floor (|z|) over the motion, mm; at
  // most kSoleLiftToleranceMm.
  double sole_lift_mm = 0.0;
  // The floor (Stance::floor): the least height above z = 0 of any body
  // shape but the feet's over the motion, mm (negative: below the floor), of
  // which shape and at which configuration; at least -kFloorToleranceMm.
  // NaN without a floor (not checked).
  double floor_lowest_mm = std::numeric_limits<double>::quiet_NaN();
  std::string floor_shape;  // its link's name
  int floor_index = -1;
  bool balanced() const { return !(goal_balance_mm < balance_margin_mm - kBalanceToleranceMm); }
  bool on_floor() const { return sole_lift_mm <= kSoleLiftToleranceMm; }
  bool above_floor() const { return !(floor_lowest_mm < -kFloorToleranceMm); }
  bool success() const {
    return collision_free && self_collision_free && inside_gap && balanced() && on_floor() && above_floor();
  }

  // The IK keeps balance and the soles by stiff penalties and targets met to
  // tolerances: these are what the checks allow on top.
  static constexpr double kBalanceToleranceMm = 1.0;
  static constexpr double kSoleLiftToleranceMm = 1.0;
  static constexpr double kFloorToleranceMm = 1.0;
};

struct StageTimes {
  double trace_s = 0.0;        // tracing to p_T, summed over angles
  double sampling_s = 0.0;     // Fig. 6
  double insertion_s = 0.0;    // IK along p_TS -> p_NS and scoring
  double improvement_s = 0.0;  // trimming and dragging deeper
  double search_wall_s = 0.0;  // wall time of the parallel angle search
};

struct Counters {
  long ik_solves = 0;
  long ik_failures = 0;       // solves that did not reach their targets (never used as reached)
  long distance_queries = 0;  // whole-manikin signed distances
  long segment_tests = 0;
  long hand_sweeps = 0;  // whole-hand swept tests of samples
};

struct HandPlan {
  Side side = Side::kRight;
  std::vector<AngleReport> angles;
  std::vector<Motion> alternatives;  // best first, distinct angles, up to top_n
  std::string reason;                // when no alternative succeeded
  StageTimes times;
  Counters counters;
  bool success() const { return !alternatives.empty() && alternatives.front().success(); }
};

struct InsertionInputs {
  StudyParameters parameters;    // the paper's parameters (the study's `parameters:`)
  std::optional<GapRegion> gap;  // task.gap: where the fingertip must end
  Stance stance;                 // manikin.foot_lock, balance_margin, slide_radius
  double yaw_deg = 0.0;          // manikin.yaw_deg: the way the body faces
  std::shared_ptr<const ManikinModel> model;
  std::shared_ptr<const SceneGeometry> scene;
  const Backends* backends = nullptr;  // the calling thread's; every worker clones them
  Side side = Side::kRight;
  Eigen::VectorXd q_I;                     // fingertip at p_1
  std::vector<Eigen::Vector3d> waypoints;  // p_1..p_N
  // Called after each angle with (angles done, angles in all); from worker threads, serialised.
  std::function<void(int, int)> progress;
  // Polled from every thread between angles and between sampling attempts;
  // once it returns true the workers stop and planInsertion throws
  // InsertionStopped. Empty: never.
  std::function<bool()> stop_requested;
  InsertionOptions options;
};

// What planInsertion throws when stop_requested() said to stop; stage() is
// the step it was in, e.g. "the wrist-angle search".
class InsertionStopped : public std::runtime_error {
 public:
  explicit InsertionStopped(const char* stage)
      : std::runtime_error(std::string("stopped during ") + stage), stage_(stage) {}
  const char* stage() const { return stage_; }

 private:
  const char* stage_;
};

HandPlan planInsertion(const InsertionInputs& inputs);

}  // namespace narrowgap
