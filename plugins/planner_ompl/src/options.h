// The `options:` map of the ompl planner, parsed in one place (parseOptions)
// into a struct with defaults and units.
#pragma once

#include <string>
#include <vector>

#include "narrowgap/options.h"

namespace narrowgap::planner_ompl {

// Names accepted by the `algorithm` option: OMPL's class names.
const std::vector<std::string>& algorithmNames();
// True for the asymptotically optimal planners, which use the clearance objective.
bool isOptimizingAlgorithm(const std::string& algorithm);

struct Options {
  // The OMPL planner. RRTConnect finds a feasible path fast; the smoothing below
  // then gives it clearance. RRTstar, BITstar and PRMstar optimise the clearance
  // objective until max_iterations (or the time limit).
  std::string algorithm = "RRTConnect";
  // Wall-clock guard on the whole plan(), seconds; 0 takes PathRequest::time_limit_s.
  // The search is bounded by iteration budgets (routes, max_rounds, max_iterations),
  // so that a seed gives one path however loaded the machine; this limit only
  // stops a runaway search, and the path's message then says so.
  double time_limit_s = 0.0;
  // Independent RRTConnect routes, each shortened by OMPL's simplifier; the
  // shortest is kept (a route within 5 % of the straight distance ends the search).
  int routes = 8;
  // Rounds of the first route's attempts (sphere radius 100 %, 25 %, 10 %), the
  // iteration budgets doubling each round from 1000, 2000, 4000; the other
  // routes get route_rounds.
  int max_rounds = 7;
  int route_rounds = 2;
  // Optimizing planners stop after this many iterations (RRTstar: samples, BITstar:
  // queue expansions, PRMstar: roadmap milestones), which keeps them repeatable;
  // 0 picks a default per algorithm. The time limit still applies.
  int max_iterations = 0;
  // Longest tree edge of RRTConnect and RRTstar, mm; 0 lets OMPL choose (20 % of the bounds' extent).
  double range_mm = 0.0;
  // Largest spacing of the collision checks along a motion, mm. States are checked
  // with the sphere radius inflated to sqrt(r^2 + (s/2)^2), which keeps the true
  // sphere free between two checks at most s apart.
  double check_resolution_mm = 1.0;
  // Share of the planner's samples drawn near the medial axis of the free space
  // (uniform samples moved uphill in clearance), which finds narrow gaps; 0 = uniform only.
  double medial_fraction = 0.5;
  // Share of the route searches' samples drawn around the straight line from
  // start to goal and retracted onto the medial axis: they find the opening
  // next to where the direct way is blocked; 0 turns them off.
  double line_fraction = 0.3;
  // Rounds of OMPL's PathSimplifier (vertex reduction, shortcuts, collapsing close vertices).
  int simplify_rounds = 3;
  // Iterations of the clearance smoothing (0 turns it off) and its waypoint spacing, mm.
  int smooth_iterations = 60;
  double smooth_spacing_mm = 4.0;
  // The smoothing's result is kept only when it lengthens the route by this
  // fraction at most (clearance is a soft goal, traded against length).
  double max_stretch = 0.1;
  // Objective of the optimizing planners: cost = length * (1 + clearance_weight * deficit^2),
  // deficit = max(0, 1 - clearance / preferred_clearance).
  double clearance_weight = 4.0;

  // Throws OptionsError naming the first field outside its range (for
  // options built in code; parseOptions checks the ranges as it reads, with
  // the study's place of the value).
  void validate() const;
};

// Reads each key above once, validates, and rejects unknown keys (throws
// OptionsError naming the key).
Options parseOptions(const PluginOptions& options);

}  // namespace narrowgap::planner_ompl
