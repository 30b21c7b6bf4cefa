// A gap study as read from its YAML file (../shared/STUDY_FORMAT.md is the
// public contract). This is the one place the study's keys are turned into
// typed values; every field carries its default and its unit.
//
// Units as in the file: lengths mm, angles degrees, time seconds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/geometry.h"
#include "narrowgap/insertion/parameters.h"
#include "narrowgap/options.h"
#include "narrowgap/study/limits.h"

namespace narrowgap {

struct ManikinSpec {
  std::string model = "default";                          // "default" or a manikin file (resolved path in model_file)
  std::filesystem::path model_file;                       // empty for the built-in model
  std::optional<double> stature_mm;                       // scales the built-in model; default 1755
  Eigen::Vector2d position_mm = Eigen::Vector2d::Zero();  // midway between the ankles, on the floor
  double yaw_deg = 0.0;                                   // 0 faces +x, left hand side is +y
  std::string posture = "standing";
  std::map<std::string, double> joints_deg;  // overrides: joint name -> degrees (mm for root translations)
  std::string foot_lock = "right";           // right | left | both | none
  double balance_margin_mm = 20.0;           // the centre of mass at least this far inside the support polygon
  double slide_radius_mm = 0.0;              // how far an unlocked sole may slide on the floor (0: it stays, turning)
};

struct TaskSpec {
  std::string hand = "right";                         // right | left | auto
  Eigen::Vector3d goal_mm = Eigen::Vector3d::Zero();  // p_G
  std::optional<Eigen::Vector3d> start_mm;            // p_I; default: fingertip at the initial configuration
  std::optional<GapRegion> gap;
};

struct StackEntry {
  std::string plugin;
  PluginOptions options;
  SourceLocation where;  // of the entry, for messages
};

struct StackSpec {
  StackEntry collision{"fcl", {}, {}};
  StackEntry ik{"ceres", {}, {}};
  StackEntry planner{"ompl", {}, {}};
};

// Where a mesh obstacle came from (its vertices are already scaled), so that
// the effective study can name the file again.
struct MeshSource {
  std::filesystem::path file;  // resolved: relative to the file that named it, or absolute
  double scale = 1.0;
};

// (narrowgap addition) `output.scene_triangles` and `output.full_resolution_radius`:
// how report.html and result.glb draw the scene (narrowgap/report/display_scene.h).
struct SceneDisplay {
  std::int64_t triangles = 150000;           // of the whole scene as drawn; 0: every triangle
  double full_resolution_radius_mm = 150.0;  // around the gap's centre (p_G without a gap), drawn as it is
};

struct Study {
  std::string name;
  std::string description;
  std::filesystem::path file;        // the study file as given
  SceneGeometry scene;               // obstacles placed in the world (workspace filled by the planner)
  std::filesystem::path scene_file;  // when the scene was included from a file
  // (narrowgap addition) `scene.floor`: the plane z = 0, where the soles
  // stand, is solid ground: no part of the manikin but its feet may go below
  // it, nor the sphere S's path (false: no floor, as the paper's scenes).
  bool floor = true;
  std::map<std::string, MeshSource> mesh_sources;  // mesh obstacles: obstacle name -> file and scale
  ManikinSpec manikin;
  TaskSpec task;
  StackSpec stack;
  StudyParameters parameters;
  std::optional<std::filesystem::path> output_dir;  // as written: relative to the current directory
  SceneDisplay display;
  InputLimits limits;  // the study's `limits:` and --set limits.*, over the defaults

  // Where a key was written, by its dotted path ("task.goal",
  // "scene.obstacles.2", list items by 0-based index), or "--set KEY" for a
  // value from --set, for
  // errors found after parsing (a goal inside an obstacle); the file alone
  // when the key was not written (the scene file for scene.obstacles... of an
  // included scene).
  SourceLocation where(const std::string& dotted_key) const;
  std::map<std::string, SourceLocation> locations;  // dotted key -> where written
};

// Reads, validates and returns a study. `overrides` are "key=value" strings
// of --set (dotted path, value read as YAML), applied before validation.
// Every problem throws InputError with file, line, key, expected and got;
// so does every input past its limit (narrowgap/study/limits.h).
// The rules (required keys, ranges, path resolution, --set) are in
// docs/study_format_details.md. Meshes are loaded here; plugin names, joint
// names and the manikin file's content are checked later by their users.
Study loadStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The effective study, every default filled in, as YAML text (written next to
// results as study.effective.yaml): the scene inline, paths absolute, read
// back by loadStudy into the same study from any folder.
std::string effectiveStudyYaml(const Study& study);

}  // namespace narrowgap
