// What the insertion is asked to do, in the study file's terms: the paper's
// parameters (the `parameters:` section of a study, STUDY_FORMAT.md) and the
// task's gap region. The study loader fills these; the insertion reads them.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace narrowgap {

// The task's gap (`task.gap`): an oriented box that judges "hand inside the gap".
struct GapRegion {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();  // full edge lengths of the oriented box
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
};

// Names follow the paper (Fig. 4 to 6, Eq. 3).
struct StudyParameters {
  double theta_min_deg = -90.0;  // wrist rotation sweep
  double theta_max_deg = 90.0;
  double theta_step_deg = 5.0;
  int n1 = 10;                       // max valid samples of end-effector positions per angle
  int n2 = 100;                      // max attempts per sample
  double sigma_mm = 10.0;            // std. dev. of the random shift
  double sphere_diameter_mm = 10.0;  // sphere S
  double preferred_clearance_mm = 15.0;
  double waypoint_spacing_mm = 10.0;
  int insertion_steps = 20;  // waypoints along p_TS -> p_NS
  double eta = 1.0;          // repulsive potential, Eq. 3
  double d_star_mm = 20.0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = all cores
  int top_n = 3;
};

}  // namespace narrowgap
