// The insertion planner's steps (insertion_planner.h), each callable on its
// own so that tests can check it on small hand-made worlds: the sample's
// shift (Fig. 6), the insertion's score negDistSum (Fig. 4, lines 24-32), the
// IK problem of one step (Fig. 5), the hand as a rigid body and its swept
// test, the dense check that finds where a motion is trimmed (section 4.2).
//
// Units: mm, radians inside, world frame W; EF is the middle fingertip's frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/ik_solver.h"
#include "narrowgap/insertion/pose_evaluator.h"
#include "narrowgap/manikin/model.h"

namespace narrowgap {

struct InsertionOptions;

// Fig. 6, lines 5-8: projecting p + v + epsilon onto the plane through p + v
// with normal n = p_N - p_T removes epsilon's component along n; the same
// shift moves p_T to p_TS and p_N to p_NS.
Eigen::Vector3d projectedShift(const Eigen::Vector3d& epsilon, const Eigen::Vector3d& p_T, const Eigen::Vector3d& p_N);

// Fig. 4, lines 24-32: negDistSum, the sum of the negative signed distances
// met along an insertion, and the least distance, the tie-break.
struct InsertionScore {
  double neg_dist_sum = 0.0;
  double least_mm = std::numeric_limits<double>::infinity();
  void add(double distance_mm) {
    least_mm = std::min(least_mm, distance_mm);
    if (distance_mm < 0.0) neg_dist_sum += distance_mm;
  }
  // The paper keeps the largest negDistSum (least penetration); ties go to
  // the larger least distance.
  bool betterThan(const InsertionScore& other) const {
    if (neg_dist_sum != other.neg_dist_sum) return neg_dist_sum > other.neg_dist_sum;
    return least_mm > other.least_mm;
  }
  // Both only fall as an insertion goes on: once this is worse than `best`,
  // it stays worse.
  bool cannotBeat(const InsertionScore& best) const {
    return neg_dist_sum < best.neg_dist_sum || (neg_dist_sum == best.neg_dist_sum && least_mm < best.least_mm);
  }
};

// The IK problem of one step of Fig. 5 (PREDICTMANIKINCONFIG), from the
// hand's base problem: the fingertip to p_target; with R_target, its
// orientation too and the wrist rotation joint free, else position only and
// the wrist rotation held; the obstacles' potential on all body shapes when
// avoid_obstacles, none otherwise; self-collision avoidance always (the
// paper: IK keeps the RSS models from intersecting).
void configureStep(IkProblem& problem, const HandInfo& hand, const Eigen::Vector3d& p_target,
                   const Eigen::Matrix3d* R_target, bool avoid_obstacles, int body_shapes, CollisionWorld* world);

// The hand's orientation for an insertion along `direction_W` rolled by
// theta: its distal axis (wrist to middle fingertip) along the direction, its
// palm normal turned by theta about it from the reference, the manikin's
// medial side (the palm facing the body's midline, as the wrist rotation joint
// at 0); positive theta supinates (palm up for a forward reach). The distal
// and palmar axes are given in the end-effector frame. Where the direction is
// within 6 degrees of the medial axis, the reference is the world's up.
Eigen::Matrix3d insertionOrientation(const Eigen::Vector3d& direction_W, double theta_rad, Side side,
                                     const Eigen::Vector3d& medial_W, const Eigen::Vector3d& distal_EF,
                                     const Eigen::Vector3d& palmar_EF);

// The flat hand as a rigid body in its end-effector frame EF, read at q: its
// shapes' poses, its distal and palmar axes, its breadth, and which part of
// the hand each shape is ("palm", "fingers", "thumb"), for the reasons.
struct RigidHand {
  std::vector<int> shapes;
  std::vector<Eigen::Isometry3d> X_EFS;
  std::vector<std::string> part;
  Eigen::Vector3d distal_EF = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d palmar_EF = Eigen::Vector3d::UnitY();
  double breadth_mm = 0.0;  // across the palm's shapes, radial to ulnar
};
RigidHand rigidHand(PoseEvaluator& eval, const HandInfo& hand, const Eigen::VectorXd& q, Side side);

// The rigid hand with its end-effector frame at X_WEF: its least distance to
// the obstacles (bounded as DistanceQuery::max_distance_mm), and in *part the
// index into hand.shapes of the nearest shape (-1 if none within the bound).
// `poses` is scratch of one pose per body shape.
ShapeDistance rigidHandDistance(PoseEvaluator& eval, const RigidHand& hand, const Eigen::Isometry3d& X_WEF,
                                std::vector<Eigen::Isometry3d>& poses, double max_distance_mm, int* part = nullptr);

// The whole hand's test of a sample: the rigid hand, oriented R_W, translated
// from p_TS toward p_NS by conservative advancement (a translated shape at
// distance d may move d, at least min_step_mm), must touch nothing until
// arrived(fingertip). A coarse pass every lookahead_mm goes first and refuses
// a hand that penetrates there at once (travel_mm is then that place's).
struct HandSweep {
  bool passed = false;
  double travel_mm = 0.0;                           // how far it went before touching (or arriving)
  int obstacle = -1;                                // what it touched
  int part = -1;                                    // which of hand.shapes touched
  Eigen::Vector3d tip_W = Eigen::Vector3d::Zero();  // the fingertip where it stopped
  double least_mm = 0.0;                            // the least distance met on the way, at most the lookahead
};
HandSweep sweepRigidHand(PoseEvaluator& eval, const RigidHand& hand, std::vector<Eigen::Isometry3d>& poses,
                         const Eigen::Matrix3d& R_W, const Eigen::Vector3d& p_TS, const Eigen::Vector3d& p_NS,
                         const std::function<bool(const Eigen::Vector3d&)>& arrived, double min_step_mm,
                         double lookahead_mm);

// Dense check of a motion, up to its first configuration that is in
// collision with an obstacle or with the body itself, or reached through such
// a collision (first_bad; size() if none): the least signed distances over
// the part before it, at every configuration and between consecutive ones,
// no body shape moving more than step_mm between checked states. Self-contact
// counts from self_contact_mm down.
struct DenseCheck {
  double min_distance_mm = std::numeric_limits<double>::infinity();
  double min_self_distance_mm = std::numeric_limits<double>::infinity();
  std::size_t first_bad = 0;
  bool bad_is_self = false;  // the first bad configuration touches the body, not an obstacle
  ShapeDistance contact;     // at first_bad: the shape and obstacle (or the two self shapes)
  // The least distances over configurations 0..k, for each k < first_bad:
  // what a check of a motion with the same start resumes from.
  std::vector<double> least_until_mm, least_self_until_mm;
};
DenseCheck denseCheck(PoseEvaluator& eval, const std::vector<Eigen::VectorXd>& motion, double step_mm,
                      double self_contact_mm);
// The same check of `motion`, whose first `length` configurations are those
// of the motion `start` was made of: only the rest is checked.
DenseCheck denseCheck(PoseEvaluator& eval, const std::vector<Eigen::VectorXd>& motion, double step_mm,
                      double self_contact_mm, const DenseCheck& start, std::size_t length);

// The least obstacle and self distances between qa and qb (qa excluded, qb
// included; qb alone when qa is null), sampled so that no shape moves more
// than step_mm, stopping at the first contact with an obstacle or the first
// self-contact at or below self_contact_mm. The bounds (mm) let the backend
// stop looking beyond them; below 0 they count as 0.
struct StepDistances {
  double obstacle_mm = std::numeric_limits<double>::infinity();
  double self_mm = std::numeric_limits<double>::infinity();
  ShapeDistance obstacle_contact, self_contact;
};
StepDistances stepDistances(PoseEvaluator& eval, const Eigen::VectorXd* qa, const Eigen::VectorXd& qb, double step_mm,
                            double obstacle_bound, double self_bound, double self_contact_mm);

// Section 4.2's last improvement: from q (the trimmed insertion's last
// configuration), drag the fingertip on toward p_N with collision avoidance
// on, so that it goes as deep as it can. Each step aims at most step_mm
// further toward p_N itself, not only along the insertion, so that a shifted
// sample that ended beside p_N is brought back sideways; it first tries
// holding the hand's orientation (turn = false), then letting it turn. A step
// is kept when `solve` reached its target, the fingertip came at least 0.1 mm
// nearer p_N, and `allowed(q, q_new)` (the caller's dense check) passes; a
// refused step halves the step length, a kept one grows it by half, between
// the bounds, for at most max_steps steps. Returns the configurations kept,
// in order (none when the first step is refused at the least length).
struct DragSteps {
  double step_mm = 4.0;
  double min_step_mm = 0.5;
  double max_step_mm = 8.0;
  int max_steps = 80;
};
using DragSolve =
    std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd& q, const Eigen::Vector3d& target, bool turn)>;
using StepAllowed = std::function<bool(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb)>;
std::vector<Eigen::VectorXd> dragToward(PoseEvaluator& eval, int end_effector, const Eigen::VectorXd& q,
                                        const Eigen::Vector3d& p_N, const DragSteps& steps, const DragSolve& solve,
                                        const StepAllowed& allowed);

}  // namespace narrowgap
