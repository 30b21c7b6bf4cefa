// Input past its limits, end to end (issue 13): each of these studies once
// crashed `narrowgap run` (segmentation fault, abort), hung, ran out of
// memory, or answered no_plan for a reason that was bad input. Now each is
// bad input, exit status 2, with file, key and limit named, and nothing is
// written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kBadInput = 2;

std::string study(const std::string& name = "limits", const std::string& obstacles =
                                                          "    - {name: shelf, shape: box, size: [300, 600, 20], "
                                                          "pose: {position: [650, 0, 800]}}\n") {
  return "study: " + name + "\nscene:\n  obstacles:\n" + obstacles + "task:\n  goal: [600, -150, 900]\n";
}

// "[&a0 [x, ...], &a1 [*a0, ...], ...]": 10^9 nodes once expanded.
std::string laughs() {
  std::string text = "[&a0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i < 9; ++i) {
    text += ", &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]";
  }
  return text + "]";
}

// `run` on the study must be bad input whose message contains every piece of
// `expected`, and leave no result folder.
void expectRefused(const ScratchDir& dir, const fs::path& study_file, const std::vector<std::string>& expected,
                   const std::vector<std::string>& sets = {}) {
  const fs::path out = dir.path() / "out";
  std::vector<std::string> args = {"run", study_file.string(), "--out", out.string(), "--quiet"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, kBadInput) << r.output;
  for (const auto& text : expected) EXPECT_THAT(r.output, HasSubstr(text));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("internal error")));
  EXPECT_FALSE(fs::exists(out)) << "a result was written for " << study_file;
}

TEST(CliLimits, RecursiveAlias) {
  ScratchDir dir;
  const auto file = dir.write("self.yaml", "study: x\nscene: &a\n  obstacles: [*a]\ntask: {goal: [600, 0, 900]}\n");
  expectRefused(dir, file, {file.string() + ":3: scene.obstacles.0:", "a recursive alias"});
}

TEST(CliLimits, BillionLaughsInTheFileAndThroughSet) {
  ScratchDir dir;
  const auto file = dir.write("laughs.yaml", study() + "description: " + laughs() + "\n");
  expectRefused(dir, file, {file.string() + ":7: description.5.0:", "limits.yaml_nodes"});
  const auto plain = dir.write("plain.yaml", study());
  expectRefused(dir, plain, {"--set description: description.5.0:", "limits.yaml_nodes"}, {"description=" + laughs()});
}

TEST(CliLimits, HundredThousandAliasedObstacles) {
  ScratchDir dir;
  std::string obstacles = "    - &o {shape: sphere, radius: 1, pose: {position: [0, 0, 3000]}}\n";
  for (int i = 1; i < 100000; ++i) obstacles += "    - *o\n";
  expectRefused(dir, dir.write("aliased.yaml", study("aliased", obstacles)), {"limits.yaml_nodes"});
}

TEST(CliLimits, FiftyMegabyteStudyAndDevZero) {
  ScratchDir dir;
  const auto file = dir.write("big.yaml", study());
  fs::resize_file(file, 50u << 20);
  expectRefused(dir, file, {file.string() + ": expected a file of at most 8 MiB (limits.file_size", "got 50 MiB"});
  expectRefused(dir, "/dev/zero", {"/dev/zero: expected a regular file, got a character device"});
}

TEST(CliLimits, PlyThatLies) {
  ScratchDir dir;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body(36, '\0');  // three vertices at the origin
  body += '\xff';              // a face of 255 corners, 3 written
  body += std::string(12, '\0');
  dir.write("list255.ply", header + body);
  dir.write("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");
  const std::string mesh = "    - {name: m, shape: mesh, file: ";
  const auto list = dir.write("list.yaml", study("ply", mesh + "list255.ply}\n"));
  expectRefused(dir, list, {list.string() + ":4: scene.obstacles.0.file:", "got the end of the file"});
  const auto no_end = dir.write("no_end.yaml", study("ply", mesh + "no_end.ply}\n"));
  expectRefused(dir, no_end, {"scene.obstacles.0.file:", "expected end_header to end the PLY header"});
}

TEST(CliLimits, StlThatLies) {
  ScratchDir dir;
  std::string stl(80, ' ');
  const std::uint32_t count = 1000000;
  stl.append(reinterpret_cast<const char*>(&count), 4);  // little-endian host
  stl += std::string(50, '\0');
  dir.write("lying.stl", stl);
  const auto file = dir.write("stl.yaml", study("stl", "    - {name: m, shape: mesh, file: lying.stl}\n"));
  expectRefused(dir, file, {"scene.obstacles.0.file:", "its header says 1000000 triangles), got 134 bytes"});
}

TEST(CliLimits, ParametersPastTheirLimits) {
  ScratchDir dir;
  const auto file = dir.write("plain.yaml", study());
  expectRefused(dir, file,
                {"--set parameters.insertion_steps: parameters.insertion_steps:", "(the limit limits.insertion_steps"},
                {"parameters.insertion_steps=2147483647"});
  expectRefused(dir, file, {"parameters.n1: expected an integer in [1, 1000], got 100000"}, {"parameters.n1=100000"});
  expectRefused(dir, file, {"parameters.theta_step:", "at most 3600 angles"}, {"parameters.theta_step=8e-8"});
  expectRefused(dir, file, {"task.goal.0: expected a coordinate in [-1e+06, 1e+06] mm, got 1e12"},
                {"task.goal=[1e12, 0, 900]"});
  expectRefused(dir, file, {"task.goal.0:", "got 1e308"}, {"task.goal=[1e308, 1e308, 1e308]"});
  expectRefused(dir, file, {"scene.obstacles.0.pose.position.0:", "got 1e300"},
                {"scene.obstacles.0.pose.position=[1e300, 0, 800]"});
}

TEST(CliLimits, InvalidUtf8) {
  ScratchDir dir;
  const auto name = dir.write("name.yaml", study("caf\xe9"));
  expectRefused(dir, name, {name.string() + ":1: study: expected UTF-8 text, got the byte 0xE9"});
  const auto obstacle =
      dir.write("obstacle.yaml",
                study("x", "    - {name: \"b\xff\", shape: sphere, radius: 5, pose: {position: [0, 0, 3000]}}\n"));
  expectRefused(dir, obstacle, {obstacle.string() + ":4: scene.obstacles.0.name: expected UTF-8 text"});
}

TEST(CliLimits, ValidateNamesTheLimitToo) {
  ScratchDir dir;
  const auto file = dir.write("plain.yaml", study());
  const CliResult r = runCli({"validate", file.string(), "--set", "parameters.n2=1000000"});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--set limits.n2=N"));
  const CliResult raised =
      runCli({"validate", file.string(), "--set", "parameters.n2=20000", "--set", "limits.n2=20000"});
  EXPECT_EQ(raised.status, 0) << raised.output;
}

}  // namespace
}  // namespace narrowgap::test
