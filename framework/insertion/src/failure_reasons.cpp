#include "failure_reasons.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "search_common.h"

namespace narrowgap::insertion_internal {

namespace {

// How much of the sphere path before p_G a reason searches for the opening, mm.
constexpr double kOpeningSearchMm = 300.0;

// The contact came before the insertion began, on the way to p_T: where,
// and the narrowest place of the sphere path's last stretch against the
// hand's size.
std::string beforeOpeningReason(AngleSearch& search, const InsertionInputs& in, const Motion& best,
                                const std::string& touched, const Eigen::Vector3d& tip) {
  PoseEvaluator& eval = search.evaluator();
  const HandInfo& hand = eval.model().hand(in.side);
  const Eigen::Vector3d& p_N = in.waypoints.back();
  char text[512];
  std::snprintf(text, sizeof text,
                "the hand did not reach the opening: at theta %.0f deg the %s touched %s on the way, %.0f mm before "
                "p_T (the start of the straight insertion), %.0f mm from p_G",
                best.theta_deg, best.first_contact_shape.c_str(), touched.c_str(), -best.first_contact_depth_mm,
                (p_N - tip).norm());
  std::string why = text;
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
}

// The opening: the narrowest place of the straight insertion p_T -> p_N,
// against the hand's size ("" when no place along it is clear).
std::string openingAlongInsertion(AngleSearch& search, const InsertionInputs& in, const Motion& best) {
  PoseEvaluator& eval = search.evaluator();
  const HandInfo& hand = eval.model().hand(in.side);
  const Eigen::Vector3d& p_N = in.waypoints.back();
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
  if (!std::isfinite(least)) return "";
  const auto [narrowest, widest] = openingWidths(eval.world(), narrowest_at, direction);
  char text[512];
  std::snprintf(text, sizeof text,
                "; the opening along the insertion is %.0f mm at its narrowest and %.0f mm across the other way, "
                "the hand %.0f mm thick at the knuckles and %.0f mm broad",
                narrowest, widest, hand.hand_thickness_mm, search.rigid().breadth_mm);
  return text;
}

}  // namespace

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

std::string insertionFailure(AngleSearch& search, const InsertionInputs& in, const Motion& best) {
  PoseEvaluator& eval = search.evaluator();
  const HandInfo& hand = eval.model().hand(in.side);
  const Eigen::Vector3d tip = eval.framePosition(best.configurations.back(), hand.end_effector);
  char text[512];
  if (!best.collision_free || !best.self_collision_free) {
    std::snprintf(text, sizeof text, "the motion at theta %.0f deg is not free from its first configuration on (%s)",
                  best.theta_deg, best.first_contact_obstacle.c_str());
    return text;
  }
  if (best.inside_gap && !best.balanced()) {
    std::snprintf(text, sizeof text,
                  "balance: at theta %.0f deg the hand reaches the goal, but the centre of mass is %.0f mm %s the "
                  "support polygon of the feet there, and manikin.balance_margin asks %.0f mm inside",
                  best.theta_deg, std::abs(best.goal_balance_mm), best.goal_balance_mm < 0.0 ? "outside" : "inside",
                  best.balance_margin_mm);
    return text;
  }
  if (best.inside_gap && !best.on_floor()) {
    std::snprintf(text, sizeof text,
                  "stance: at theta %.0f deg the hand reaches the goal, but a sole leaves the floor by %.1f mm "
                  "(at most %.0f mm allowed)",
                  best.theta_deg, best.sole_lift_mm, Motion::kSoleLiftToleranceMm);
    return text;
  }
  if (best.inside_gap && !best.above_floor()) {
    std::snprintf(text, sizeof text,
                  "floor: at theta %.0f deg the hand reaches the goal, but %s goes %.0f mm into the floor on the way "
                  "(configuration %d; scene.floor)",
                  best.theta_deg, best.floor_shape.c_str(), -best.floor_lowest_mm, best.floor_index);
    return text;
  }
  const double depth = best.insertion_depth_mm;
  const std::string touched =
      best.first_contact_self ? best.first_contact_obstacle : "'" + best.first_contact_obstacle + "'";
  std::string why;
  if (best.first_contact_obstacle.empty()) {
    std::snprintf(text, sizeof text, "at theta %.0f deg the fingertip went %.0f mm past p_T without touching anything",
                  best.theta_deg, std::max(0.0, depth));
    why = text;
  } else if (!(best.first_contact_depth_mm >= 0.0)) {
    return beforeOpeningReason(search, in, best, touched, tip);
  } else {
    std::snprintf(text, sizeof text,
                  "the hand stopped at the opening: at theta %.0f deg the %s met %s %.0f mm past p_T, and the "
                  "fingertip ends %.0f mm past p_T",
                  best.theta_deg, best.first_contact_shape.c_str(), touched.c_str(), best.first_contact_depth_mm,
                  std::max(0.0, depth));
    why = text;
  }
  why += openingAlongInsertion(search, in, best);
  if (in.gap) {
    std::snprintf(text, sizeof text, "; it ends %.0f mm from p_G, outside the gap box",
                  (in.waypoints.back() - tip).norm());
  } else {
    std::snprintf(text, sizeof text, "; success needs %.0f mm",
                  depthWithoutGapMm(in.options, best.p_T, in.waypoints.back()));
  }
  return why + text;
}

}  // namespace narrowgap::insertion_internal
