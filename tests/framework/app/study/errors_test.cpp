// Every class of bad input in a study file: the message names the file, the
// line and the key, says what was expected and what was got.
#include <gtest/gtest.h>

#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::expectError;
using test::loadError;
using test::writeStudy;

// A valid study of six lines; a case appends to it (line 7 on) or replaces it.
const std::string kBase =
    "study: t\n"
    "scene:\n"
    "  obstacles:\n"
    "    - {name: pipe, shape: sphere, radius: 10, pose: {position: [0, 0, 1000]}}\n"
    "task:\n"
    "  goal: [500, 0, 1000]\n";

struct BadCase {
  std::string name;
  std::string text;  // the whole study
  int line;
  std::string key;
  std::string message;  // a part of the message
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

class BadStudy : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadStudy, NamesFileLineAndKey) {
  const BadCase& c = GetParam();
  const auto file = writeStudy(c.name, c.text);
  expectError(loadError(file), file.string(), c.line, c.key, c.message);
}

BadCase appended(std::string name, const std::string& tail, int line, std::string key, std::string message) {
  return {std::move(name), kBase + tail, line, std::move(key), std::move(message)};
}

// The base study with its obstacle line (line 4) replaced.
BadCase obstacle(std::string name, const std::string& line4, std::string key, std::string message, int line = 4) {
  std::string text = kBase;
  const auto start = text.find("    - {name: pipe");
  text.replace(start, text.find('\n', start) - start, line4);
  return {std::move(name), text, line, std::move(key), std::move(message)};
}

const BadCase kUnknownKeys[] = {
    appended("top_typo", "paramters:\n  seed: 1\n", 7, "paramters", "unknown key; did you mean parameters?"),
    appended("parameter_typo", "parameters:\n  thetastep: 5\n", 8, "parameters.thetastep",
             "unknown key; did you mean theta_step?"),
    appended("parameter_case", "parameters:\n  Theta_Step: 5\n", 8, "parameters.Theta_Step",
             "did you mean theta_step?"),
    appended("parameter_unrelated", "parameters:\n  banana: 1\n", 8, "parameters.banana",
             "unknown key; expected one of: theta_min, theta_max"),
    appended("repulsive_typo", "parameters:\n  repulsive:\n    dstar: 20\n", 9, "parameters.repulsive.dstar",
             "did you mean d_star?"),
    appended("task_typo", "  goall: [1, 2, 3]\n", 7, "task.goall", "did you mean goal?"),
    appended("manikin_typo", "manikin:\n  footlock: right\n", 8, "manikin.footlock", "did you mean foot_lock?"),
    appended("stack_typo", "stack:\n  colision: fcl\n", 8, "stack.colision", "did you mean collision?"),
    appended("stack_entry_typo", "stack:\n  planner: {plugn: ompl}\n", 8, "stack.planner.plugn",
             "did you mean plugin?"),
    appended("gap_typo", "  gap: {centre: [0, 0, 0], size: [1, 1, 1]}\n", 7, "task.gap.centre", "did you mean center?"),
    appended("output_typo", "output:\n  folder: out\n", 8, "output.folder", "expected one of: dir"),
    obstacle("obstacle_typo", "    - {name: pipe, shape: sphere, radus: 10}", "scene.obstacles.0.radus",
             "did you mean radius?"),
    obstacle("pose_typo", "    - {name: pipe, shape: sphere, radius: 10, pose: {positon: [0, 0, 0]}}",
             "scene.obstacles.0.pose.positon", "did you mean position?"),
    obstacle("key_of_other_shape", "    - {name: pipe, shape: sphere, radius: 10, size: [1, 2, 3]}",
             "scene.obstacles.0.size", "not a key of a sphere obstacle; expected only name, shape, radius, pose"),
    appended("duplicate_key", "parameters:\n  seed: 1\n  seed: 2\n", 9, "parameters.seed",
             "expected each key once, got it again (first at line 8)"),
};
INSTANTIATE_TEST_SUITE_P(UnknownKey, BadStudy, ::testing::ValuesIn(kUnknownKeys),
                         [](const auto& info) { return info.param.name; });

const BadCase kWrongTypes[] = {
    appended("word_for_number", "parameters:\n  theta_step: five\n", 8, "parameters.theta_step",
             "expected a number, got five"),
    appended("quoted_number", "parameters:\n  theta_step: \"5\"\n", 8, "parameters.theta_step",
             "expected a number, got \"5\""),
    appended("fraction_for_integer", "parameters:\n  n1: 2.5\n", 8, "parameters.n1", "expected an integer, got 2.5"),
    appended("list_for_number", "parameters:\n  sigma: [1, 2]\n", 8, "parameters.sigma",
             "expected a number, got a list of 2"),
    appended("null_number", "parameters:\n  sigma:\n", 8, "parameters.sigma", "expected a number, got nothing"),
    appended("infinite_number", "parameters:\n  sigma: 1e999\n", 8, "parameters.sigma", "expected a number, got 1e999"),
    appended("list_for_section", "parameters: [1, 2]\n", 7, "parameters", "expected a map with keys theta_min"),
    appended("short_goal", "  start: [1, 2]\n", 7, "task.start", "expected a point [x, y, z], got a list of 2"),
    appended("word_in_point", "  start: [1, a, 3]\n", 7, "task.start.1", "expected a number, got a"),
    appended("map_for_point", "  start: {x: 1}\n", 7, "task.start", "expected a point [x, y, z], got a map"),
    appended("position_3d", "manikin:\n  position: [1, 2, 3]\n", 8, "manikin.position",
             "expected a point [x, y], got a list of 3"),
    appended("yaw_word", "manikin:\n  yaw: north\n", 8, "manikin.yaw", "expected a number, got north"),
    appended("joints_list", "manikin:\n  joints: [1, 2]\n", 8, "manikin.joints",
             "expected a map of joint name -> angle"),
    appended("joint_word", "manikin:\n  joints: {JointRightElbow: bent}\n", 8, "manikin.joints.JointRightElbow",
             "expected a number, got bent"),
    appended("stack_entry_list", "stack:\n  collision: [fcl]\n", 8, "stack.collision",
             "expected a plugin name or {plugin: NAME, options: {...}}, got a list of 1"),
    appended("stack_option_list", "stack:\n  planner: {plugin: ompl, options: {time_limit: [1, 2]}}\n", 8,
             "stack.planner.options.time_limit", "expected a scalar (number, string or true/false), got a list of 2"),
    appended("stack_options_list", "stack:\n  planner: {plugin: ompl, options: [1]}\n", 8, "stack.planner.options",
             "expected a map of option -> value"),
    appended("description_map", "description: {a: 1}\n", 7, "description", "expected a string, got a map"),
    appended("output_dir_empty", "output:\n  dir: \"\"\n", 8, "output.dir", "expected a folder, got \"\""),
    appended("output_scene_triangles_negative", "output:\n  scene_triangles: -1\n", 8, "output.scene_triangles",
             "got -1"),
    appended("output_scene_triangles_words", "output:\n  scene_triangles: many\n", 8, "output.scene_triangles",
             "got many"),
    appended("output_full_resolution_radius_negative", "output:\n  full_resolution_radius: -5\n", 8,
             "output.full_resolution_radius", "got -5"),
    {"study_name_path", "study: a/b\n" + kBase.substr(kBase.find('\n') + 1), 1, "study", "expected a name without /"},
    {"root_list", "- a\n- b\n", 1, "", "expected a study (a map with keys study, scene, task, ...), got a list of 2"},
    {"root_scalar", "just words\n", 1, "", "got just words"},
    {"scene_string", "study: t\nscene: pipes.yaml\ntask:\n  goal: [1, 2, 3]\n", 2, "scene",
     "expected a map with keys file, obstacles, floor, got pipes.yaml"},
    {"obstacles_map", "study: t\nscene:\n  obstacles: {a: 1}\ntask:\n  goal: [1, 2, 3]\n", 3, "scene.obstacles",
     "expected a list of obstacles, got a map"},
    {"scene_floor_word", "study: t\nscene:\n  floor: maybe\n  obstacles: []\ntask:\n  goal: [1, 2, 3]\n", 3,
     "scene.floor", "expected true or false, got maybe"},
    obstacle("obstacle_scalar", "    - pipe", "scene.obstacles.0", "expected a map with keys name, shape"),
    obstacle("rpy_short", "    - {shape: sphere, radius: 10, pose: {rpy: [0, 90]}}", "scene.obstacles.0.pose.rpy",
             "expected angles [roll, pitch, yaw] in degrees, got a list of 2"),
    obstacle("name_list", "    - {name: [a], shape: sphere, radius: 10}", "scene.obstacles.0.name",
             "expected a string, got a list of 1"),
    obstacle("syntax", "    - {name: pipe, shape: sphere: radius}", "", "expected valid YAML, got a syntax error"),
};
INSTANTIATE_TEST_SUITE_P(WrongType, BadStudy, ::testing::ValuesIn(kWrongTypes),
                         [](const auto& info) { return info.param.name; });

const BadCase kOutOfRange[] = {
    appended("theta_min_low", "parameters:\n  theta_min: -181\n", 8, "parameters.theta_min",
             "expected a number in [-180, 180], got -181"),
    appended("theta_max_high", "parameters:\n  theta_max: 180.5\n", 8, "parameters.theta_max",
             "expected a number in [-180, 180], got 180.5"),
    appended("theta_step_beyond_range", "parameters:\n  theta_min: 0\n  theta_max: 10\n  theta_step: 20\n", 10,
             "parameters.theta_step", "10] (at most the range theta_max - theta_min = 10 deg"),
    appended("theta_step_tiny", "parameters:\n  theta_step: 1e-9\n", 8, "parameters.theta_step",
             "at most 3600 angles), got 1e-09"),
    appended("theta_min_above_max", "parameters:\n  theta_min: 30\n  theta_max: 10\n", 9, "parameters.theta_max",
             "expected theta_max >= theta_min (30), got 10"),
    appended("theta_step_zero", "parameters:\n  theta_step: 0\n", 8, "parameters.theta_step",
             "expected a number > 0, got 0"),
    appended("theta_step_negative", "parameters:\n  theta_step: -5\n", 8, "parameters.theta_step",
             "expected a number > 0, got -5"),
    appended("n1_zero", "parameters:\n  n1: 0\n", 8, "parameters.n1", "expected an integer in [1, 1000], got 0"),
    appended("n2_zero", "parameters:\n  n2: 0\n", 8, "parameters.n2", "expected an integer in [1, 10000], got 0"),
    appended("n2_huge", "parameters:\n  n2: 99999999999\n", 8, "parameters.n2", "got 99999999999"),
    appended("sigma_negative", "parameters:\n  sigma: -0.1\n", 8, "parameters.sigma",
             "expected a number > 0, got -0.1"),
    appended("sigma_zero", "parameters:\n  sigma: 0\n", 8, "parameters.sigma", "expected a number > 0, got 0"),
    appended("sphere_zero", "parameters:\n  sphere_diameter: 0\n", 8, "parameters.sphere_diameter",
             "expected a number > 0"),
    appended("clearance_negative", "parameters:\n  preferred_clearance: -1\n", 8, "parameters.preferred_clearance",
             "expected a number >= 0"),
    appended("spacing_zero", "parameters:\n  waypoint_spacing: 0\n", 8, "parameters.waypoint_spacing",
             "expected a number > 0"),
    appended("insertion_zero", "parameters:\n  insertion_steps: 0\n", 8, "parameters.insertion_steps",
             "expected an integer in [1, 1000], got 0"),
    appended("threads_negative", "parameters:\n  threads: -1\n", 8, "parameters.threads",
             "expected an integer in [0, 1024], got -1"),
    appended("top_n_zero", "parameters:\n  top_n: 0\n", 8, "parameters.top_n",
             "expected an integer in [1, 100], got 0"),
    appended("d_star_zero", "parameters:\n  repulsive:\n    d_star: 0\n", 9, "parameters.repulsive.d_star",
             "expected a number > 0, got 0"),
    appended("eta_negative", "parameters:\n  repulsive: {eta: -1}\n", 8, "parameters.repulsive.eta",
             "expected a number in [0, 1e+06], got -1"),
    appended("seed_negative", "parameters:\n  seed: -1\n", 8, "parameters.seed", "expected an integer >= 0, got -1"),
    appended("stature_zero", "manikin:\n  stature: 0\n", 8, "manikin.stature",
             "expected a number in [1400, 2100], got 0"),
    appended("stature_tall", "manikin:\n  stature: 2500\n", 8, "manikin.stature",
             "expected a number in [1400, 2100], got 2500"),
    appended("hand_both", "  hand: both\n", 7, "task.hand", "expected one of right, left, auto, got both"),
    appended("hand_typo", "  hand: rigth\n", 7, "task.hand", "got rigth; did you mean right?"),
    appended("foot_lock_one", "manikin:\n  foot_lock: one\n", 8, "manikin.foot_lock",
             "expected one of right, left, both, none, got one"),
    appended("posture_sitting", "manikin:\n  posture: sitting\n", 8, "manikin.posture",
             "expected one of standing, got sitting"),
    appended("gap_size_zero", "  gap: {center: [0, 0, 0], size: [0, 1, 1]}\n", 7, "task.gap.size.0",
             "expected sizes [x, y, z] > 0"),
    obstacle("shape_typo", "    - {name: pipe, shape: cylnder, radius: 10, length: 5}", "scene.obstacles.0.shape",
             "expected one of box, sphere, cylinder, capsule, mesh, got cylnder; did you mean cylinder?"),
    obstacle("shape_unknown", "    - {name: pipe, shape: torus, radius: 10}", "scene.obstacles.0.shape",
             "expected one of box, sphere, cylinder, capsule, mesh, got torus"),
    obstacle("sphere_radius_zero", "    - {shape: sphere, radius: 0}", "scene.obstacles.0.radius",
             "expected a number > 0, got 0"),
    obstacle("cylinder_length_negative", "    - {shape: cylinder, radius: 5, length: -600}", "scene.obstacles.0.length",
             "expected a number > 0, got -600"),
    obstacle("capsule_radius_negative", "    - {shape: capsule, radius: -1, length: 6}", "scene.obstacles.0.radius",
             "expected a number > 0, got -1"),
    obstacle("box_size_negative", "    - {shape: box, size: [10, -1, 10]}", "scene.obstacles.0.size.1",
             "expected sizes [x, y, z] > 0 (full edge lengths, mm), got -1"),
    obstacle("box_size_short", "    - {shape: box, size: [10, 10]}", "scene.obstacles.0.size",
             "expected sizes [x, y, z] > 0 (full edge lengths, mm), got a list of 2"),
    obstacle("mesh_scale_zero", "    - {shape: mesh, file: x.stl, scale: 0}", "scene.obstacles.0.scale",
             "expected a number in (0, 1e+06], got 0"),
    obstacle("empty_name", "    - {name: \"\", shape: sphere, radius: 1}", "scene.obstacles.0.name",
             "expected a non-empty name"),
};
INSTANTIATE_TEST_SUITE_P(OutOfRange, BadStudy, ::testing::ValuesIn(kOutOfRange),
                         [](const auto& info) { return info.param.name; });

const BadCase kMissing[] = {
    {"no_study", kBase.substr(kBase.find('\n') + 1), 1, "study", "missing required key; expected the study's name"},
    {"no_study_after_comment", "# comment\n\n" + kBase.substr(kBase.find('\n') + 1), 3, "study",
     "missing required key"},
    {"no_scene", "study: t\ntask:\n  goal: [1, 2, 3]\n", 1, "scene", "missing required key; expected obstacles"},
    {"no_obstacles", "study: t\nscene:\n  description: x\ntask:\n  goal: [1, 2, 3]\n", 3, "scene.description",
     "unknown key"},
    {"no_obstacles_key", "study: t\nscene: {}\ntask:\n  goal: [1, 2, 3]\n", 2, "scene.obstacles",
     "missing required key; expected a list of obstacles"},
    {"no_task", kBase.substr(0, kBase.find("task:")), 1, "task",
     "missing required key; expected a map with at least goal"},
    {"no_goal", kBase.substr(0, kBase.find("  goal")) + "  hand: left\n", 5, "task.goal",
     "missing required key; expected the goal point p_G [x, y, z] (mm)"},
    appended("no_gap_center", "  gap: {size: [1, 1, 1]}\n", 7, "task.gap.center", "missing required key"),
    appended("no_gap_size", "  gap:\n    center: [0, 0, 0]\n", 7, "task.gap.size", "missing required key"),
    obstacle("no_shape", "    - {name: pipe, radius: 10}", "scene.obstacles.0.shape",
             "missing required key; expected one of box, sphere"),
    obstacle("no_radius", "    - {name: pipe, shape: sphere}", "scene.obstacles.0.radius",
             "missing required key; expected a radius > 0 (mm)"),
    obstacle("no_length", "    - {shape: capsule, radius: 3}", "scene.obstacles.0.length",
             "between the end-sphere centres"),
    obstacle("no_size", "    - {shape: box}", "scene.obstacles.0.size", "missing required key; expected sizes"),
    obstacle("no_file", "    - {shape: mesh}", "scene.obstacles.0.file", "missing required key; expected a mesh file"),
};
INSTANTIATE_TEST_SUITE_P(MissingKey, BadStudy, ::testing::ValuesIn(kMissing),
                         [](const auto& info) { return info.param.name; });

const BadCase kNames[] = {
    {"duplicate_names",
     "study: t\nscene:\n  obstacles:\n    - {name: pipe, shape: sphere, radius: 1}\n"
     "    - {name: pipe, shape: sphere, radius: 2}\ntask:\n  goal: [1, 2, 3]\n",
     5, "scene.obstacles.1.name",
     "expected a unique obstacle name, got \"pipe\", already the name of scene.obstacles.0"},
    {"default_name_clash",
     "study: t\nscene:\n  obstacles:\n    - {name: obstacle_1, shape: sphere, radius: 1}\n"
     "    - {shape: sphere, radius: 2}\ntask:\n  goal: [1, 2, 3]\n",
     5, "scene.obstacles.1", "got \"obstacle_1\", already the name of scene.obstacles.0"},
    {"inline_scene_and_file", "study: t\nscene:\n  file: x.yaml\n  obstacles: []\ntask:\n  goal: [1, 2, 3]\n", 4,
     "scene.obstacles", "expected either scene.file or an inline scene, got both"},
};
INSTANTIATE_TEST_SUITE_P(Names, BadStudy, ::testing::ValuesIn(kNames),
                         [](const auto& info) { return info.param.name; });

TEST(BadStudy, TheBaseIsValid) {
  const Study study = loadStudy(writeStudy("base", kBase));
  EXPECT_EQ(study.name, "t");
  ASSERT_EQ(study.scene.obstacles.size(), 1u);
}

}  // namespace
}  // namespace narrowgap
