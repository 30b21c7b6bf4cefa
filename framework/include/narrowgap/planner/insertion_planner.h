// The insertion planner: section 4 of the paper (Figs. 4 to 6), for one hand.
//
// Given the discretised sphere path p_1..p_N (p_1 = p_I, p_N = p_G), for each
// wrist rotation angle theta it traces the path with collision avoidance on
// until the first waypoint p_T from which p_N is visible (Fig. 4, lines 2-15),
// samples shifted insertion segments p_TS -> p_NS tested with line segments
// (Fig. 6), inserts the hand along each with collision avoidance off, and
// scores it by negDistSum, the sum of the negative signed distances (Fig. 4,
// lines 16-35). The best motions are trimmed at their first configuration in
// collision and improved with collision avoidance on (section 4.2, last
// paragraph).
//
// Beyond the paper: the angles are searched in parallel (each angle has its
// own random stream derived from the seed, so the result is the same for any
// thread count), and the best few distinct goal configurations are returned.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/manikin/model.h"
#include "narrowgap/planner/study_setup.h"
#include "narrowgap/study/study.h"

namespace narrowgap {

// What happened at one wrist angle (the `angles` table of result.json).
struct AngleReport {
  double theta_deg = 0.0;
  bool visible = false;       // some waypoint p_T sees p_N
  int p_T_index = -1;         // index of p_T among the waypoints
  int valid_samples = 0;      // samples that passed the line-segment test (<= n1)
  int attempts = 0;           // samples drawn (<= n1 * n2 per p_T tried)
  int blocked_p_T = 0;        // p_T tried at which the fingers' own lines to p_N hit an obstacle
  std::optional<double> neg_dist_sum;  // of the best sample at this angle, mm
  std::string note;           // why nothing was evaluated, if so
};

// A motion from the initial configuration to a goal configuration.
struct Motion {
  double theta_deg = 0.0;
  std::vector<Eigen::VectorXd> configurations;
  Eigen::Vector3d p_T = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_TS = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_NS = Eigen::Vector3d::Zero();
  double neg_dist_sum = 0.0;      // of the untrimmed insertion, mm
  bool collision_free = false;    // at every configuration and between consecutive ones
  bool inside_gap = false;        // final fingertip in task.gap (or 20 mm past p_T when no gap)
  double insertion_depth_mm = 0.0;
  double min_signed_distance_mm = 0.0;
  double goal_clearance_mm = 0.0;
  bool success() const { return collision_free && inside_gap; }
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
  long distance_queries = 0;  // whole-manikin signed distances
  long segment_tests = 0;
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
  const Study* study = nullptr;
  const PreparedStudy* prepared = nullptr;
  Side side = Side::kRight;
  Eigen::VectorXd q_I;                      // fingertip at p_1
  std::vector<Eigen::Vector3d> waypoints;   // p_1..p_N
  // Called after each angle with (angles done, angles in all); from worker threads, serialised.
  std::function<void(int, int)> progress;
};

HandPlan planInsertion(const InsertionInputs& inputs);

}  // namespace narrowgap
