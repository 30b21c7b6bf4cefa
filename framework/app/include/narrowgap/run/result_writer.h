// The result folder of a run (the contract of STUDY_FORMAT.md): result.json,
// trajectory.csv, study.effective.yaml, and for people report.html and
// result.glb (framework/app/src/report), with its marker .narrowgap-result. Put on
// disk by writeOutputFiles (output_folder.h): only where narrowgap may write,
// whole or not at all, removing nothing it did not write.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/insertion/reach.h"
#include "narrowgap/path_planner.h"
#include "narrowgap/run/study_setup.h"

namespace narrowgap {

// Everything one run found, for one or both hands.
struct RunRecord {
  std::string status;  // success | no_plan | error (a time limit cut the run: no verdict)
  std::string reason;
  std::vector<HandPlan> hands;  // in the order tried
  int chosen = -1;              // index into hands of the reported plan, -1 if none planned
  std::map<Side, PathResult> sphere_paths;
  std::map<Side, std::vector<Eigen::Vector3d>> waypoints;
  std::map<Side, Eigen::VectorXd> q_I;
  std::map<Side, ReachBall> reach;
  std::map<std::string, double> timing_s;  // stage -> seconds, with "total"
};

// The result.json document.
nlohmann::json resultJson(const Study& study, const PreparedStudy& prepared, const RunRecord& record);

// Writes the folder `dir`, replacing an earlier result there. Throws
// OutputError (exit status 2) where `dir` is not narrowgap's to write (see
// checkOutputFolder; `force` as --force) or the system refuses.
void writeResultFolder(const std::filesystem::path& dir, const Study& study, const PreparedStudy& prepared,
                       const RunRecord& record, bool force = false);

}  // namespace narrowgap
