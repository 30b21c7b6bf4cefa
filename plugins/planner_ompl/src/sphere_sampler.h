// The state sampler of every OMPL planner here: uniform samples of the bounds,
// a share retracted onto the medial axis of the free space, and (when a
// feasible path is known) a share drawn around that path. Seeded locally (see
// seeding.h). Units: mm.
#pragma once

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "sphere_probe.h"

namespace narrowgap::planner_ompl {

// A path to sample around, cut into pieces at most 1 mm long, each weighted by
// its length over its clearance: narrow stretches, where a tree needs its
// samples, get most of them.
class PathHint {
 public:
  PathHint(const std::vector<Eigen::Vector3d>& path_W, SphereProbe& probe);
  // A point of the path for u in [0, 1), and the clearance there.
  Eigen::Vector3d at(double u, double* clearance_mm) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> clearance_mm_;  // at points_
  std::vector<double> cumulative_;    // cumulative weight up to the end of piece i
};

// How the samplers of one plan draw; shared by all of them.
struct SamplingBias {
  SphereProbe* probe = nullptr;
  double medial_fraction = 0.0;  // share of samples moved onto the medial axis
  std::shared_ptr<const PathHint> hint;
  double hint_fraction = 0.0;  // share of samples drawn around the hint
  std::shared_ptr<const PathHint> line;
  double line_fraction = 0.0;  // share of samples drawn around the straight line start -> goal
};

// Uniform samples, a share of them retracted onto the medial axis of the free
// space (MAPRM): from a uniform point, walk along the clearance gradient while
// the clearance grows as fast as the distance walked; where it stops doing so,
// another obstacle is as near, which happens in every gap. A walk that leaves
// the bounds keeps the uniform point. Hint samples: a point of the hint path
// (PathHint's weights), moved by Gaussian noise of half the clearance there, so
// that trees and roadmaps can follow a known narrow passage. Line samples: a
// point of the straight segment from start to goal (PathHint's weights, so
// mostly where the segment is blocked), moved by Gaussian noise of 10, 30 or
// 90 mm, then retracted onto the medial axis: they find the openings next to
// where the direct way is blocked (a slot in a panel), which uniform samples of
// a large space rarely hit, so that the tree's route goes through them rather
// than round the panel.
class SphereStateSampler : public ompl::base::RealVectorStateSampler {
 public:
  SphereStateSampler(const ompl::base::StateSpace* space, std::uint32_t seed, SamplingBias bias);
  void sampleUniform(ompl::base::State* state) override;

 private:
  bool retract(Eigen::Vector3d& p_W);
  void sampleHint(Eigen::Vector3d& p_W);
  void sampleLine(Eigen::Vector3d& p_W);
  SamplingBias bias_;
};

}  // namespace narrowgap::planner_ompl
