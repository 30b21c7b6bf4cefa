#include "narrowgap/run/study_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "narrowgap/error.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/manikin/manikin_file.h"
#include "narrowgap/scene/mesh_io.h"

namespace narrowgap {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Margin of the sphere planner's workspace around everything of the study.
constexpr double kWorkspaceMarginMm = 150.0;

std::shared_ptr<const ManikinModel> buildModel(const Study& study) {
  const ManikinSpec& spec = study.manikin;
  if (spec.model == "default") return buildDefaultManikin(spec.stature_mm.value_or(1755.0));
  return loadManikinFile(spec.model_file);
}

void applyJointOverrides(const Study& study, const ManikinModel& model, Eigen::VectorXd& q) {
  for (const auto& [name, value] : study.manikin.joints_deg) {
    const std::string key = "manikin.joints." + name;
    const int i = model.jointIndex(name);
    if (i < 0) throw InputError(study.where(key), key, "no joint of that name in manikin " + model.name);
    const Link& link = model.links[i];
    const double v = link.type == JointType::kRevolute ? value * kDegToRad : value;
    if (v < link.lower - 1e-9 || v > link.upper + 1e-9) {
      const double k = link.type == JointType::kRevolute ? 1.0 / kDegToRad : 1.0;
      throw InputError(study.where(key), key,
                       "expected a value in [" + std::to_string(link.lower * k) + ", " +
                           std::to_string(link.upper * k) + "], got " + std::to_string(value));
    }
    q[i] = v;
  }
}

void extend(Aabb& box, const Aabb& other) {
  box.min_mm = box.min_mm.cwiseMin(other.min_mm);
  box.max_mm = box.max_mm.cwiseMax(other.max_mm);
}

Aabb studyWorkspace(const Study& study, const ManikinModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateShapes(model, data);
  Aabb box;
  box.min_mm = box.max_mm = study.task.goal_mm;
  for (std::size_t s = 0; s < model.body.shapes.size(); ++s)
    extend(box, shapeBounds(model.body.shapes[s].shape, data.X_WS[s]));
  if (study.task.start_mm) extend(box, Aabb{*study.task.start_mm, *study.task.start_mm});
  for (const Obstacle& o : study.scene.obstacles) extend(box, shapeBounds(o.shape, o.X_WO));
  box.min_mm.array() -= kWorkspaceMarginMm;
  box.max_mm.array() += kWorkspaceMarginMm;
  return box;
}

StackInfo stackInfo(const Study& study, const PluginRegistry& registry) {
  const auto version = [&](PluginKind kind, const std::string& name) {
    const LoadedPlugin* p = registry.find(kind, name);
    return p ? p->version : std::string();
  };
  StackInfo info;
  info.collision = study.stack.collision.plugin;
  info.collision_version = version(PluginKind::kCollision, info.collision);
  info.ik = study.stack.ik.plugin;
  info.ik_version = version(PluginKind::kIk, info.ik);
  info.planner = study.stack.planner.plugin;
  info.planner_version = version(PluginKind::kPlanner, info.planner);
  return info;
}

const std::string& obstacleName(const SceneGeometry& scene, int index) {
  static const std::string unknown = "(unknown)";
  return index >= 0 && index < static_cast<int>(scene.obstacles.size()) ? scene.obstacles[index].name : unknown;
}

// The roll sweep theta_min..theta_max within the hand's wrist rotation
// limits: the roll is made mostly by that joint.
void checkRollRange(const Study& study, const ManikinModel& model, Side side) {
  const Link& wrist = model.links[model.hand(side).wrist_rotation];
  const double lo = wrist.lower / kDegToRad, hi = wrist.upper / kDegToRad;
  const StudyParameters& p = study.parameters;
  for (const char* key : {"theta_min", "theta_max"}) {
    const double value = std::string(key) == "theta_min" ? p.theta_min_deg : p.theta_max_deg;
    if (value < lo - 1e-9 || value > hi + 1e-9) {
      const std::string dotted = std::string("parameters.") + key;
      throw InputError(study.where(dotted), dotted,
                       "expected a value within the " + std::string(side == Side::kRight ? "right" : "left") +
                           " hand's wrist rotation limits " + wrist.joint_name + " [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "] deg of manikin " + model.name + ", got " + std::to_string(value));
    }
  }
}

// Bad input that only the collision backend can see: the sphere S at the goal
// and at the start, the manikin at its initial configuration.
void checkTaskGeometry(const Study& study, const PreparedStudy& prepared) {
  CollisionWorld& world = *prepared.backends.collision;
  const double radius = 0.5 * study.parameters.sphere_diameter_mm;
  if (study.floor) {
    const auto above = [&](const char* key, const Eigen::Vector3d& p) {
      if (p.z() >= 0.0) return;
      throw InputError(study.where(key), key,
                       "expected a point on or above the floor (z >= 0 mm; scene.floor is true, the plane z = 0 where "
                       "the soles stand), got z = " +
                           std::to_string(p.z()) + " mm");
    };
    above("task.goal", study.task.goal_mm);
    if (study.task.start_mm) above("task.start", *study.task.start_mm);
  }
  int obstacle = -1;
  const double at_goal = world.sphereDistance(study.task.goal_mm, radius, &obstacle);
  if (at_goal <= 0.0) {
    throw InputError(
        study.where("task.goal"), "task.goal",
        "expected a point where the sphere S (diameter " + std::to_string(study.parameters.sphere_diameter_mm) +
            " mm) is free, got a goal inside or touching obstacle '" + obstacleName(*prepared.scene, obstacle) +
            "' (sphere clearance " + std::to_string(at_goal) + " mm)");
  }
  if (study.task.start_mm) {
    const double at_start = world.sphereDistance(*study.task.start_mm, radius, &obstacle);
    if (at_start <= 0.0) {
      throw InputError(study.where("task.start"), "task.start",
                       "expected a collision-free start p_I, got one inside or touching obstacle '" +
                           obstacleName(*prepared.scene, obstacle) + "'");
    }
  }
  KinematicsData data(*prepared.model);
  forwardKinematics(*prepared.model, data, prepared.q_standing);
  updateShapes(*prepared.model, data);
  world.setBodyPoses(data.X_WS);
  const ShapeDistance d = world.minBodyDistance(DistanceQuery{});
  if (d.distance_mm <= 0.0) {
    throw InputError(study.where("manikin.position"), "manikin",
                     "expected a collision-free initial configuration, got link '" +
                         prepared.model->body.shapes[d.shape].link_name + "' in obstacle '" +
                         obstacleName(*prepared.scene, d.obstacle) + "' (depth " + std::to_string(-d.distance_mm) +
                         " mm)");
  }
}

}  // namespace

PreparedStudy prepareStudy(const Study& study, const PluginRegistry& registry) {
  PreparedStudy prepared;
  prepared.model = buildModel(study);
  const ManikinModel& model = *prepared.model;
  prepared.q_standing = standingConfiguration(model, study.manikin.position_mm, study.manikin.yaw_deg * kDegToRad);
  applyJointOverrides(study, model, prepared.q_standing);

  auto scene = std::make_shared<SceneGeometry>(study.scene);
  scene->workspace = studyWorkspace(study, model, prepared.q_standing);
  prepared.scene = scene;

  CollisionSetup collision_setup{prepared.scene, std::shared_ptr<const BodyGeometry>(prepared.model, &model.body),
                                 static_cast<unsigned>(std::max(0, study.parameters.threads))};
  prepared.backends.collision =
      registry.createCollision(study.stack.collision.plugin, collision_setup, study.stack.collision.options);
  prepared.backends.ik = registry.createIk(study.stack.ik.plugin, IkSetup{prepared.model}, study.stack.ik.options);
  prepared.backends.planner =
      registry.createPlanner(study.stack.planner.plugin, PlannerSetup{prepared.scene}, study.stack.planner.options);
  prepared.stack = stackInfo(study, registry);

  if (study.task.hand == "auto") {
    prepared.hands = {Side::kRight, Side::kLeft};
  } else {
    prepared.hands = {study.task.hand == "left" ? Side::kLeft : Side::kRight};
  }
  for (Side side : prepared.hands) checkRollRange(study, model, side);
  checkTaskGeometry(study, prepared);
  return prepared;
}

}  // namespace narrowgap
