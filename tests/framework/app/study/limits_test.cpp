// Limits on study input (docs/STUDY_FORMAT.md, "Limits"): file size and type,
// YAML depth, aliases and UTF-8, the number of obstacles, numeric ranges, and
// the limits: section and --set limits.* that raise them. Every case here once
// crashed, hung, ran out of memory or answered wrongly (issue 13).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/manikin_file.h"
#include "narrowgap/study/yaml_input.h"
#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::expectError;
using test::loadError;
using test::writeStudy;

namespace fs = std::filesystem;

// A valid study, with `extra` appended at the top level.
std::string study(const std::string& extra = "") {
  return "study: limits\n"
         "scene:\n"
         "  obstacles:\n"
         "    - {shape: box, size: [100, 100, 100], pose: {position: [600, 0, 900]}}\n"
         "task:\n"
         "  goal: [600, 0, 1000]\n" +
         extra;
}

// "[&a0 [x, x, ...], &a1 [*a0, *a0, ...], ...]": 10^levels nodes once expanded.
std::string laughs(int levels) {
  std::string text = "[&a0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i < levels; ++i) {
    text += ", &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]";
  }
  return text + "]";
}

TEST(YamlLimits, AliasInsideTheNodeItNamesIsRefused) {
  // Walking this cycle overflowed the stack (segmentation fault).
  const auto file = writeStudy("alias_self", "study: x\nscene: &a\n  obstacles: [*a]\ntask: {goal: [0, 0, 0]}\n");
  expectError(loadError(file), file.string(), 3, "scene.obstacles.0",
              "*a inside the node it names (a recursive alias)");
  const auto map = writeStudy("alias_self_map", study("description: &d {x: *d}\n"));
  expectError(loadError(map), map.string(), 7, "description.x", "a recursive alias");
}

TEST(YamlLimits, AliasesAreCountedExpanded) {
  // The billion laughs: 10^9 nodes from a few hundred bytes.
  const auto file = writeStudy("laughs", study("description: " + laughs(9) + "\n"));
  expectError(loadError(file), file.string(), 7, "description.5.0",
              "expected at most 200000 YAML nodes with aliases expanded (limits.yaml_nodes");
  // Below the budget aliases are fine, and expanded.
  const auto fine = writeStudy("aliases_fine",
                               "study: x\nscene:\n  obstacles: [&o {shape: sphere, radius: 5}, *o, *o]\n"
                               "task: {goal: [600, 0, 1000]}\n");
  const Study s = loadStudy(fine);
  ASSERT_EQ(s.scene.obstacles.size(), 3u);
  EXPECT_EQ(s.scene.obstacles[2].shape.radius_mm, 5.0);
}

TEST(YamlLimits, BillionLaughsThroughSet) {
  const auto file = writeStudy("laughs_set", study());
  expectError(loadError(file, {"description=" + laughs(9)}), "--set description", 0, "description.5.0",
              "YAML nodes with aliases expanded");
}

TEST(YamlLimits, HundredThousandAliasedObstacles) {
  std::string text =
      "study: x\no: &o {shape: sphere, radius: 1, pose: {position: [0, 0, 3000]}}\nscene:\n  obstacles:\n";
  for (int i = 0; i < 100000; ++i) text += "    - *o\n";
  text += "task: {goal: [600, 0, 1000]}\n";
  const auto file = writeStudy("aliased_obstacles", text);
  const InputError e = loadError(file);
  EXPECT_NE(std::string(e.what()).find("limits.yaml_nodes"), std::string::npos) << e.what();
  EXPECT_EQ(e.file(), file.string());
  // Within the node budget, the obstacle limit holds.
  std::string fewer = "study: x\nscene:\n  obstacles:\n    - &o {shape: sphere, radius: 1}\n";
  for (int i = 1; i < 1001; ++i) fewer += "    - *o\n";
  fewer += "task: {goal: [600, 0, 1000]}\n";
  const auto file2 = writeStudy("aliased_obstacles_1001", fewer);
  expectError(loadError(file2), file2.string(), 3, "scene.obstacles",
              "expected at most 1000 obstacles, got 1001 (the limit limits.obstacles");
}

TEST(YamlLimits, NestingDepth) {
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  const auto file = writeStudy("deep", study("description: " + deep + "\n"));
  const InputError e = loadError(file);
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("nested at most 64 deep (limits.yaml_depth"), std::string::npos) << e.what();
  // Raised, the nesting is read, and the description refused for its type.
  expectError(loadError(file, {"limits.yaml_depth=200"}), file.string(), 7, "description", "expected a string");
  // Far past yaml-cpp's own recursion guard: refused, no stack overflow.
  const auto deeper = writeStudy("deeper", "study: x\nd: " + std::string(200000, '[') + "\n");
  EXPECT_EQ(loadError(deeper).line(), 2);
}

TEST(FileLimits, StudyFileSizeIsCheckedBeforeReading) {
  const auto file = writeStudy("big", "study: big\n");
  fs::resize_file(file, 50u << 20);  // 50 MiB of zero bytes, sparse
  expectError(loadError(file), file.string(), 0, "", "expected a file of at most 8 MiB (limits.file_size");
  const auto small = writeStudy("small_limit", study());
  expectError(loadError(small, {"limits.file_size=0.0001"}), small.string(), 0, "",
              "expected a file of at most 0.0001001 MiB (limits.file_size; raise it with --set limits.file_size=MIB)");
  EXPECT_NO_THROW(loadStudy(small, {"limits.file_size=0.01"}));
}

TEST(FileLimits, DevicesAndPipesAreRefusedUnread) {
  expectError(loadError("/dev/zero"), "/dev/zero", 0, "", "expected a regular file, got a character device");
  const fs::path fifo = fs::path(::testing::TempDir()) / "narrowgap_limits_fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectError(loadError(fifo), fifo.string(), 0, "", "expected a regular file, got a pipe");
  fs::remove(fifo);
}

TEST(FileLimits, IncludedSceneFileIsHeldToTheStudysLimits) {
  const auto scene = writeStudy("limits_scene",
                                "obstacles:\n  - {shape: sphere, radius: 5}\n  - {shape: sphere, radius: 5, "
                                "pose: {position: [0, 0, 100]}}\n");
  const auto file = writeStudy("limits_include",
                               "study: x\nscene: {file: limits_scene.yaml}\n"
                               "task: {goal: [600, 0, 1000]}\nlimits: {obstacles: 1}\n");
  expectError(loadError(file), scene.string(), 1, "scene.obstacles", "expected at most 1 obstacles, got 2");
  // The study's own limits: apply to the scene file, not to the study itself.
  const auto tight = writeStudy("limits_include_tight",
                                "study: x\nscene: {file: limits_scene.yaml}\n"
                                "task: {goal: [600, 0, 1000]}\nlimits: {file_size: 0.00005}\n");
  expectError(loadError(tight), scene.string(), 0, "", "expected a file of at most");
}

TEST(Utf8, InvalidBytesInAnyStringNameFileLineAndKey) {
  const auto name = writeStudy("utf8_name", "study: caf\xe9\nscene: {obstacles: []}\ntask: {goal: [0, 0, 0]}\n");
  expectError(loadError(name), name.string(), 1, "study", "expected UTF-8 text, got the byte 0xE9 at byte 4");
  const auto obstacle = writeStudy("utf8_obstacle",
                                   "study: x\nscene:\n  obstacles:\n"
                                   "    - {name: \"b\xff\", shape: sphere, radius: 5}\n"
                                   "task: {goal: [0, 0, 0]}\n");
  expectError(loadError(obstacle), obstacle.string(), 4, "scene.obstacles.0.name", "got the byte 0xFF at byte 2");
  const auto key = writeStudy("utf8_key", study("descr\xc3\x28: x\n"));
  expectError(loadError(key), key.string(), 7, "", "a key: expected UTF-8 text, got the byte 0xC3");
  // Overlong forms and surrogates are not UTF-8 either; valid multi-byte text is.
  const auto overlong = writeStudy("utf8_overlong", study("description: \"\xc0\xaf\"\n"));
  expectError(loadError(overlong), overlong.string(), 7, "description", "got the byte 0xC0");
  const auto surrogate = writeStudy("utf8_surrogate", study("description: \"\xed\xa0\x80\"\n"));
  expectError(loadError(surrogate), surrogate.string(), 7, "description", "got the byte 0xED");
  const auto good = writeStudy("utf8_good", study("description: \"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"\n"));
  EXPECT_EQ(loadStudy(good).description, "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
  // From --set, the value and the key.
  const auto file = writeStudy("utf8_set", study());
  expectError(loadError(file, {"description=\xfe"}), "--set description", 0, "description", "got the byte 0xFE");
  expectError(loadError(file, {"descr\xfe=x"}), "--set", 0, "", "KEY: expected UTF-8 text, got the byte 0xFE");
}

TEST(Utf8, InvalidUtf8At) {
  EXPECT_EQ(invalidUtf8At("plain ascii"), std::string_view::npos);
  EXPECT_EQ(invalidUtf8At("\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\xf4\x8f\xbf\xbf"), std::string_view::npos);
  EXPECT_EQ(invalidUtf8At("ab\x80"), 2u);             // a lone continuation byte
  EXPECT_EQ(invalidUtf8At("ab\xc3"), 2u);             // truncated
  EXPECT_EQ(invalidUtf8At("\xe0\x80\x80"), 0u);       // overlong
  EXPECT_EQ(invalidUtf8At("x\xf4\x90\x80\x80"), 1u);  // past U+10FFFF
  EXPECT_EQ(invalidUtf8At("\xf5\x80\x80\x80"), 0u);
}

struct RangeCase {
  const char* name;
  std::string extra;  // appended to study()
  std::vector<std::string> overrides;
  int line;
  std::string key;
  std::string text;
};

// Named, not dumped byte by byte (the padding of a struct is uninitialised).
void PrintTo(const RangeCase& c, std::ostream* os) { *os << c.name; }

class Ranges : public ::testing::TestWithParam<RangeCase> {};

TEST_P(Ranges, AreRefusedWithTheLimitAndTheValue) {
  const RangeCase& c = GetParam();
  const auto file = writeStudy(std::string("range_") + c.name, study(c.extra));
  const std::string where =
      c.overrides.empty() ? file.string() : "--set " + c.overrides[0].substr(0, c.overrides[0].find('='));
  expectError(loadError(file, c.overrides), where, c.line, c.key, c.text);
}

INSTANTIATE_TEST_SUITE_P(
    Issue13, Ranges,
    ::testing::Values(
        RangeCase{"n1",
                  "parameters: {n1: 100000}\n",
                  {},
                  7,
                  "parameters.n1",
                  "expected an integer in [1, 1000], got 100000 (the limit limits.n1; raise it with limits: {n1: N} "
                  "or --set limits.n1=N)"},
        RangeCase{"n1_set", "", {"parameters.n1=100000"}, 0, "parameters.n1", "got 100000 (the limit limits.n1"},
        RangeCase{"n2", "parameters: {n2: 20000}\n", {}, 7, "parameters.n2", "[1, 10000], got 20000"},
        RangeCase{"insertion_steps",
                  "parameters: {insertion_steps: 2147483647}\n",
                  {},
                  7,
                  "parameters.insertion_steps",
                  "expected an integer in [1, 1000], got 2147483647 (the limit limits.insertion_steps"},
        RangeCase{"insertion_steps_64bit",
                  "parameters: {insertion_steps: 99999999999}\n",
                  {},
                  7,
                  "parameters.insertion_steps",
                  "got 99999999999"},
        RangeCase{"threads", "parameters: {threads: 5000}\n", {}, 7, "parameters.threads", "[0, 1024], got 5000"},
        RangeCase{"top_n", "parameters: {top_n: 1000}\n", {}, 7, "parameters.top_n", "[1, 100], got 1000"},
        RangeCase{"theta_step",
                  "parameters: {theta_step: 8e-8}\n",
                  {},
                  7,
                  "parameters.theta_step",
                  "at most 3600 angles), got 8e-08 (the limit limits.roll_angles"},
        RangeCase{"goal_1e12",
                  "",
                  {"task.goal=[1e12, 0, 1000]"},
                  0,
                  "task.goal.0",
                  "expected a coordinate in [-1e+06, 1e+06] mm, got 1e12 (the limit limits.extent"},
        RangeCase{"goal_1e308", "", {"task.goal=[1e308, 1e308, 1e308]"}, 0, "task.goal.0", "got 1e308"},
        RangeCase{"start", "", {"task.start=[0, -2e6, 0]"}, 0, "task.start.1", "got -2e6"},
        RangeCase{"obstacle_1e300",
                  "",
                  {"scene.obstacles.0.pose.position=[1e300, 0, 0]"},
                  0,
                  "scene.obstacles.0.pose.position.0",
                  "got 1e300"},
        RangeCase{"radius",
                  "",
                  {"scene.obstacles.1={shape: sphere, radius: 1e300}"},
                  0,
                  "scene.obstacles.1.radius",
                  "expected a length of at most 1e+06 mm, got 1e300"},
        RangeCase{"box_size", "", {"scene.obstacles.0.size=[1, 1, 1e7]"}, 0, "scene.obstacles.0.size.2", "got 1e7"},
        RangeCase{"rpy",
                  "",
                  {"scene.obstacles.0.pose.rpy=[0, 1e300, 0]"},
                  0,
                  "scene.obstacles.0.pose.rpy.1",
                  "expected a number in [-720, 720], got 1e300"},
        RangeCase{"manikin_position", "manikin: {position: [1e9, 0]}\n", {}, 7, "manikin.position.0", "got 1e9"},
        RangeCase{"yaw", "manikin: {yaw: 1e6}\n", {}, 7, "manikin.yaw", "[-720, 720], got 1e6"},
        RangeCase{"joint",
                  "manikin: {joints: {RootTranslationX: 1e200}}\n",
                  {},
                  7,
                  "manikin.joints.RootTranslationX",
                  "got 1e200"},
        RangeCase{
            "gap_center", "", {"task.gap={center: [0, 0, 1e7], size: [1, 1, 1]}"}, 0, "task.gap.center.2", "got 1e7"},
        RangeCase{"sigma", "parameters: {sigma: 1e300}\n", {}, 7, "parameters.sigma", "at most 1e+06 mm, got 1e300"},
        RangeCase{
            "sphere_diameter", "parameters: {sphere_diameter: 1e9}\n", {}, 7, "parameters.sphere_diameter", "got 1e9"},
        RangeCase{"waypoint_spacing",
                  "parameters: {waypoint_spacing: 1e-9}\n",
                  {},
                  7,
                  "parameters.waypoint_spacing",
                  "expected a spacing of at least 0.01 mm, got 1e-9"},
        RangeCase{
            "d_star", "parameters: {repulsive: {d_star: 1e300}}\n", {}, 7, "parameters.repulsive.d_star", "got 1e300"},
        RangeCase{"eta",
                  "parameters: {repulsive: {eta: 1e300}}\n",
                  {},
                  7,
                  "parameters.repulsive.eta",
                  "[0, 1e+06], got 1e300"},
        RangeCase{"mesh_scale",
                  "",
                  {"scene.obstacles.1={shape: mesh, file: x.stl, scale: 1e300}"},
                  0,
                  "scene.obstacles.1.scale",
                  "(0, 1e+06], got 1e300"},
        RangeCase{"obstacles", "limits: {obstacles: 0}\n", {}, 7, "limits.obstacles", "[1, 1e+08], got 0"},
        RangeCase{"extent_ceiling", "limits: {extent: 1e300}\n", {}, 7, "limits.extent", "(0, 1e+09], got 1e300"},
        RangeCase{"unknown_limit", "limits: {n3: 5}\n", {}, 7, "limits.n3", "unknown key; did you mean n1?"},
        RangeCase{"yaml_depth_ceiling", "", {"limits.yaml_depth=5000"}, 0, "limits.yaml_depth", "[1, 1000], got 5000"}),
    [](const ::testing::TestParamInfo<RangeCase>& info) { return std::string(info.param.name); });

TEST(Limits, RaisedOnPurpose) {
  const auto file = writeStudy("raised", study("parameters: {n1: 2000, insertion_steps: 5000}\n"
                                               "limits: {n1: 2000, insertion_steps: 5000, extent: 1e9}\n"));
  const Study s = loadStudy(file, {"task.goal=[1e8, 0, 1000]", "limits.threads=4096", "parameters.threads=4096"});
  EXPECT_EQ(s.parameters.n1, 2000);
  EXPECT_EQ(s.parameters.insertion_steps, 5000);
  EXPECT_EQ(s.parameters.threads, 4096);
  EXPECT_EQ(s.task.goal_mm.x(), 1e8);
  EXPECT_EQ(s.limits.extent_mm, 1e9);
  // --set wins over the file's limits, and a lowered limit holds too.
  expectError(loadError(file, {"limits.n1=1500"}), file.string(), 7, "parameters.n1", "[1, 1500], got 2000");
  // The effective study keeps the limits it needs, and reads back the same.
  const auto again = writeStudy("raised_effective", effectiveStudyYaml(s));
  const Study back = loadStudy(again);
  EXPECT_EQ(back.limits.n1, 2000);
  EXPECT_EQ(back.limits.threads, 4096);
  EXPECT_EQ(back.limits.extent_mm, 1e9);
  EXPECT_EQ(back.limits.obstacles, InputLimits{}.obstacles);
  EXPECT_EQ(back.task.goal_mm.x(), 1e8);
  // A study that changes no limit writes none.
  EXPECT_EQ(effectiveStudyYaml(loadStudy(writeStudy("plain", study()))).find("\nlimits:"), std::string::npos);
  EXPECT_NE(effectiveStudyYaml(s).find("\nlimits:"), std::string::npos);
}

TEST(Limits, MeshLimitsComeFromTheStudy) {
  const fs::path cube = fs::path(NARROWGAP_SOURCE_DIR) / "tests/data/meshes/cube_ascii.stl";
  const auto file = writeStudy("mesh_limits", study("limits: {mesh_triangles: 5}\n"));
  const std::string obstacle = "scene.obstacles.1={shape: mesh, file: " + cube.string() + "}";
  expectError(loadError(file, {obstacle}), "--set scene.obstacles.1", 0, "scene.obstacles.1.file",
              "expected at most 5 triangles (limits.mesh_triangles)");
  expectError(loadError(file, {obstacle, "limits.mesh_triangles=12", "limits.mesh_file_size=0.0001"}),
              "--set scene.obstacles.1", 0, "scene.obstacles.1.file", "(limits.mesh_file_size)");
  EXPECT_EQ(loadStudy(file, {obstacle, "limits.mesh_triangles=12"}).scene.obstacles.size(), 2u);
  expectError(loadError(file, {obstacle, "limits.mesh_triangles=12", "scene.obstacles.1.scale=2e5"}),
              "--set scene.obstacles.1", 0, "scene.obstacles.1.file", "(limits.extent)");
}

TEST(ManikinFileLimits, AliasesAndUtf8) {
  const fs::path dir = fs::path(::testing::TempDir()) / "narrowgap_study_tests";
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    const fs::path f = dir / name;
    std::ofstream(f) << text;
    return f;
  };
  const auto self = write("manikin_self.yaml", "base: default\njoints: &j {x: *j}\n");
  try {
    loadManikinFile(self);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("recursive alias"), std::string::npos) << e.what();
  }
  const auto name = write("manikin_utf8.yaml", "base: default\nname: \"m\xff\"\n");
  try {
    loadManikinFile(name);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_EQ(e.key(), "name") << e.what();
    EXPECT_NE(std::string(e.what()).find("expected UTF-8 text"), std::string::npos) << e.what();
  }
  const auto laughs_file = write("manikin_laughs.yaml", "base: default\nname: " + laughs(9) + "\n");
  EXPECT_THROW(loadManikinFile(laughs_file), InputError);
  EXPECT_THROW(loadManikinFile("/dev/zero"), InputError);
  const auto huge =
      write("manikin_huge.yaml", "base: default\njoints:\n  JointRightWristRotation: {comfort_weight: 1e300}\n");
  try {
    loadManikinFile(huge);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_EQ(e.key(), "joints.JointRightWristRotation.comfort_weight") << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a number in [-1000000, 1000000]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace narrowgap
