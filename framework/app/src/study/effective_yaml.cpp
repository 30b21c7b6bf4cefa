// effectiveStudyYaml: the study as loadStudy understood it, every default
// filled in, in the contract's keys and units, readable again by loadStudy.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "limits_reader.h"
#include "narrowgap/scene/rpy.h"
#include "narrowgap/study/study.h"
#include "node_reader.h"

namespace narrowgap {

namespace {

using study_detail::formatNumber;

void number(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << formatNumber(value);
}

void text(YAML::Emitter& out, const char* key, const std::string& value) {
  out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
}

template <typename Vector>
void vector(YAML::Emitter& out, const char* key, const Vector& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << formatNumber(v[i]);
  out << YAML::EndSeq;
}

// Angles recovered from a rotation matrix carry rounding noise (89.99999999999999).
Eigen::Vector3d cleanAngles(const Eigen::Vector3d& deg) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[i] = std::round(deg[i] * 1e9) / 1e9 + 0.0;  // + 0.0 turns -0 into 0
  return out;
}

std::string absoluteText(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal().string();
}

void emitObstacle(YAML::Emitter& out, const Study& study, const Obstacle& o) {
  out << YAML::BeginMap;
  text(out, "name", o.name);
  out << YAML::Key << "shape" << YAML::Value << shapeTypeName(o.shape.type);
  switch (o.shape.type) {
    case ShapeType::kBox:
      vector(out, "size", o.shape.size_mm);
      break;
    case ShapeType::kSphere:
      number(out, "radius", o.shape.radius_mm);
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      number(out, "radius", o.shape.radius_mm);
      number(out, "length", o.shape.length_mm);
      break;
    case ShapeType::kMesh: {
      const auto it = study.mesh_sources.find(o.name);
      const std::string file = it != study.mesh_sources.end() ? absoluteText(it->second.file)
                                                              : (o.shape.mesh ? o.shape.mesh->source : std::string());
      text(out, "file", file);
      number(out, "scale", it != study.mesh_sources.end() ? it->second.scale : 1.0);
      break;
    }
  }
  out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
  vector(out, "position", Eigen::Vector3d(o.X_WO.translation()));
  vector(out, "rpy", cleanAngles(rpyDegFromRotation(o.X_WO.linear())));
  out << YAML::EndMap << YAML::EndMap;
}

void emitManikin(YAML::Emitter& out, const ManikinSpec& m) {
  out << YAML::Key << "manikin" << YAML::Value << YAML::BeginMap;
  if (m.model_file.empty()) {
    out << YAML::Key << "model" << YAML::Value << "default";
    number(out, "stature", m.stature_mm.value_or(1755.0));
  } else {
    text(out, "model", absoluteText(m.model_file));
  }
  vector(out, "position", m.position_mm);
  number(out, "yaw", m.yaw_deg);
  out << YAML::Key << "posture" << YAML::Value << m.posture;
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginMap;
  for (const auto& [joint, value] : m.joints_deg) out << YAML::Key << joint << YAML::Value << formatNumber(value);
  out << YAML::EndMap;
  out << YAML::Key << "foot_lock" << YAML::Value << m.foot_lock;
  out << YAML::Key << "balance_margin" << YAML::Value << m.balance_margin_mm;
  out << YAML::Key << "slide_radius" << YAML::Value << m.slide_radius_mm;
  out << YAML::EndMap;
}

void emitTask(YAML::Emitter& out, const TaskSpec& t) {
  out << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "hand" << YAML::Value << t.hand;
  vector(out, "goal", t.goal_mm);
  if (t.start_mm) vector(out, "start", *t.start_mm);
  if (t.gap) {
    out << YAML::Key << "gap" << YAML::Value << YAML::BeginMap;
    vector(out, "center", t.gap->center_mm);
    vector(out, "size", t.gap->size_mm);
    vector(out, "rpy", t.gap->rpy_deg);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void emitStackEntry(YAML::Emitter& out, const char* key, const StackEntry& e) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "plugin" << YAML::Value << e.plugin;
  out << YAML::Key << "options" << YAML::Value << YAML::BeginMap;
  for (const auto& [option, value] : e.options.values()) out << YAML::Key << option << YAML::Value << value.text;
  out << YAML::EndMap << YAML::EndMap;
}

void emitParameters(YAML::Emitter& out, const StudyParameters& p) {
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  number(out, "theta_min", p.theta_min_deg);
  number(out, "theta_max", p.theta_max_deg);
  number(out, "theta_step", p.theta_step_deg);
  out << YAML::Key << "n1" << YAML::Value << p.n1;
  out << YAML::Key << "n2" << YAML::Value << p.n2;
  number(out, "sigma", p.sigma_mm);
  number(out, "sphere_diameter", p.sphere_diameter_mm);
  number(out, "preferred_clearance", p.preferred_clearance_mm);
  number(out, "waypoint_spacing", p.waypoint_spacing_mm);
  out << YAML::Key << "insertion_steps" << YAML::Value << p.insertion_steps;
  out << YAML::Key << "repulsive" << YAML::Value << YAML::Flow << YAML::BeginMap;
  number(out, "eta", p.eta);
  number(out, "d_star", p.d_star_mm);
  out << YAML::EndMap;
  out << YAML::Key << "seed" << YAML::Value << p.seed;
  out << YAML::Key << "threads" << YAML::Value << p.threads;
  out << YAML::Key << "top_n" << YAML::Value << p.top_n;
  out << YAML::EndMap;
}

// Only the limits the study changed: a default one is no part of the study.
void emitLimits(YAML::Emitter& out, const InputLimits& limits) {
  const auto given = study_detail::limitValues(limits);
  const auto defaults = study_detail::limitValues(InputLimits{});
  bool any = false;
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (given[i].second == defaults[i].second) continue;
    if (!any) out << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
    any = true;
    out << YAML::Key << given[i].first << YAML::Value << given[i].second;
  }
  if (any) out << YAML::EndMap;
}

}  // namespace

std::string effectiveStudyYaml(const Study& study) {
  YAML::Emitter out;
  out << YAML::Comment("Effective study: every default filled in; lengths mm, angles degrees.") << YAML::Newline;
  out << YAML::BeginMap;
  text(out, "study", study.name);
  text(out, "description", study.description);
  out << YAML::Key << "scene" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "floor" << YAML::Value << study.floor;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : study.scene.obstacles) emitObstacle(out, study, o);
  out << YAML::EndSeq << YAML::EndMap;
  emitManikin(out, study.manikin);
  emitTask(out, study.task);
  out << YAML::Key << "stack" << YAML::Value << YAML::BeginMap;
  emitStackEntry(out, "collision", study.stack.collision);
  emitStackEntry(out, "ik", study.stack.ik);
  emitStackEntry(out, "planner", study.stack.planner);
  out << YAML::EndMap;
  emitParameters(out, study.parameters);
  emitLimits(out, study.limits);
  out << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  if (study.output_dir) text(out, "dir", study.output_dir->string());
  out << YAML::Key << "scene_triangles" << YAML::Value << study.display.triangles;
  number(out, "full_resolution_radius", study.display.full_resolution_radius_mm);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace narrowgap
