// The `options:` map of the grid planner, parsed in one place into a struct
// with defaults and units (as ceres::Solver::Options).
#pragma once

#include "narrowgap/options.h"

namespace narrowgap::planner_grid {

struct Options {
  // The lattice unit: the finest step of the search, mm. The lattice is
  // anchored at the start point; near obstacles the search moves one unit at
  // a time, so the unit bounds how narrow a passage it can thread.
  double step_mm = 1.0;
  // The longest step, mm. A node moves as far as its clearance certifies free
  // (at most this), so open space is crossed in long steps.
  double max_step_mm = 16.0;
  // Two searches. The first finds a path fast: a greedy A* (heuristic =
  // search_heuristic_weight * straight distance to the goal) with a mild
  // clearance cost. The second looks for a path of more clearance within
  // refine_radius of the first one: A* with refine_heuristic_weight (1 finds
  // the cheapest lattice path, more expands fewer nodes for a path at most
  // that factor costlier) and clearance_weight; when it exceeds its node
  // budget (8 times the first search's nodes, at least 20000, at most
  // refine_nodes) or the time limit, the first path is kept. refine_nodes 0
  // turns it off.
  //
  // Edge cost = length * (1 + weight * deficit^2), deficit =
  // max(0, 1 - clearance / preferred_clearance), averaged over the two ends.
  double search_heuristic_weight = 10.0;
  double search_clearance_weight = 4.0;
  double refine_heuristic_weight = 1.2;
  double clearance_weight = 10.0;
  double refine_radius_mm = 30.0;
  int refine_nodes = 100000;
  // Wall-clock budget of plan(), seconds; 0 takes PathRequest::time_limit_s.
  double time_limit_s = 0.0;
  // Most lattice nodes the first search evaluates (one clearance query each).
  int max_nodes = 2000000;
  // Straighten the lattice path: a vertex is skipped when the shortcut keeps
  // the clearance of the vertices it replaces (capped at the preferred one),
  // less shortcut_slack.
  bool shortcut = true;
  double shortcut_slack_mm = 0.5;
  // How far below the truth the reported least clearance may be, mm.
  double clearance_tolerance_mm = 0.05;

  // Throws OptionsError naming the first field outside its range, or
  // max_step below step (parseOptions checks the ranges as it reads, and
  // gives this one the study's place of max_step).
  void validate() const;
};

// Reads each key above once, validates, and rejects unknown keys (throws
// OptionsError naming the key).
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::planner_grid
