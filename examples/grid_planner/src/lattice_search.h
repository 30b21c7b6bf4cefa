// A* over a sparse 3D lattice of sphere centres, anchored at the start point,
// expanded lazily (a node's clearance is queried when it is first reached).
//
// The lattice unit is the finest step; each node moves, along the 26 lattice
// directions, 2^j units: the most its clearance certifies free (up to
// max_step) and its cell's alignment allows (every coordinate a multiple of
// 2^j), so the search takes long steps on a coarse grid in open space and unit
// steps near obstacles: an octree-like grid refined where the clearance is small. A move from a (clearance
// c_a) to b (c_b) is free when c_a + c_b > |b - a| (segment_clearance.h), and
// costs |b - a| * (1 + w * mean deficit^2), which rewards clearance. The goal,
// generally off the lattice, is joined from any node that certifies the
// segment to it. Deterministic: no randomness, ties broken by node order.
// Units: mm, world frame W; seconds.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "narrowgap/path_planner.h"
#include "options.h"
#include "segment_clearance.h"

namespace narrowgap::planner_grid {

struct LatticePath {
  std::vector<Eigen::Vector3d> points_W;  // start first, goal last
  std::vector<double> clearances_mm;      // the sphere's clearance at each point
};

enum class SearchOutcome { kFound, kExhausted, kTimeLimit, kNodeLimit, kTooLarge };

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kExhausted;
  LatticePath path;       // when kFound
  std::size_t nodes = 0;  // lattice nodes evaluated (one clearance query each)
  std::string message;    // what happened, in words
};

struct SearchInputs {
  const narrowgap::PathRequest* request = nullptr;
  double start_clearance_mm = 0.0;  // positive: checked by the caller
  double goal_clearance_mm = 0.0;
  double heuristic_weight = 1.0;  // A* heuristic = weight * distance to the goal
  double clearance_weight = 0.0;  // of the deficit in the edge cost
  std::size_t max_nodes = 0;      // lattice nodes evaluated at most
  // When set, only nodes within tube_radius_mm of this polyline are searched.
  const std::vector<Eigen::Vector3d>* tube_W = nullptr;
  double tube_radius_mm = 0.0;
  std::chrono::steady_clock::time_point deadline;
};

SearchResult searchLattice(const SearchInputs& inputs, const Options& options, const ClearanceFn& clearance);

}  // namespace narrowgap::planner_grid
