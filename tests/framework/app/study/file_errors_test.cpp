// Bad input that involves other files: missing or broken meshes, scene
// includes, manikin files, YAML syntax errors, the study file itself.
#include <gtest/gtest.h>

#include "study_test_util.h"

namespace narrowgap {
namespace {

using test::expectError;
using test::kData;
using test::kStudies;
using test::lineOf;
using test::loadError;

TEST(FileErrors, MissingStudyFile) {
  const auto file = kStudies / "no_such_study.yaml";
  expectError(loadError(file), file.string(), 0, "", "expected an existing file, got no such file");
}

TEST(FileErrors, StudyFileIsADirectory) {
  expectError(loadError(kStudies), kStudies.string(), 0, "", "got a directory");
}

TEST(FileErrors, EmptyStudyFile) {
  const auto file = test::writeStudy("empty", "");
  expectError(loadError(file), file.string(), 1, "", "got an empty file");
}

TEST(FileErrors, YamlSyntaxErrorHasItsLine) {
  const auto file = kStudies / "bad_syntax.yaml";
  expectError(loadError(file), file.string(), lineOf(file, "hand: right: left"), "",
              "expected valid YAML, got a syntax error: ");
}

TEST(FileErrors, MissingMesh) {
  const auto file = kStudies / "bad_mesh_missing.yaml";
  const InputError e = loadError(file);
  expectError(e, file.string(), lineOf(file, "file: ../meshes"), "scene.obstacles.0.file", "no such file");
  // The resolved path, relative to the study file's folder.
  EXPECT_NE(std::string(e.what()).find((kData / "meshes/no_such_mesh.stl").string()), std::string::npos) << e.what();
}

TEST(FileErrors, CorruptMesh) {
  const auto file = kStudies / "bad_mesh_corrupt.yaml";
  const InputError e = loadError(file);
  expectError(e, file.string(), lineOf(file, "file: ../meshes"), "scene.obstacles.0.file",
              "expected a binary STL of 84 + 50 x 100 = 5084 bytes (its header says 100 triangles), got 187 bytes");
  EXPECT_NE(std::string(e.what()).find("corrupt.stl"), std::string::npos) << e.what();
}

TEST(FileErrors, EmptyMesh) {
  const auto file = kStudies / "bad_mesh_empty.yaml";
  expectError(loadError(file), file.string(), lineOf(file, "file: ../meshes"), "scene.obstacles.0.file", "empty file");
}

TEST(FileErrors, MissingSceneInclude) {
  const auto file = kStudies / "bad_scene_missing.yaml";
  const InputError e = loadError(file);
  expectError(e, file.string(), lineOf(file, "file: ../scenes"), "scene.file",
              "expected an existing scene file, got ../scenes/no_such_scene.yaml");
  EXPECT_NE(std::string(e.what()).find((kData / "scenes/no_such_scene.yaml").string()), std::string::npos) << e.what();
}

TEST(FileErrors, ErrorInsideSceneFileNamesTheSceneFile) {
  const auto scene = kData / "scenes/bad_radius.yaml";
  expectError(loadError(kStudies / "bad_scene_content.yaml"), scene.string(), lineOf(scene, "radius: -5"),
              "scene.obstacles.0.radius", "expected a number > 0, got -5");
}

TEST(FileErrors, SceneFilesDoNotNest) {
  const auto scene = kData / "scenes/nested_include.yaml";
  expectError(loadError(kStudies / "bad_scene_nested.yaml"), scene.string(), lineOf(scene, "file: pipes.yaml"),
              "scene.file", "scene files do not nest");
}

TEST(FileErrors, MissingManikinFile) {
  const auto file = kStudies / "bad_manikin_missing.yaml";
  expectError(loadError(file), file.string(), lineOf(file, "model:"), "manikin.model",
              "expected default or an existing manikin file, got ../manikins/no_such_manikin.yaml");
}

TEST(FileErrors, StatureOnlyScalesTheBuiltInModel) {
  const auto file = kStudies / "bad_stature_with_file.yaml";
  expectError(loadError(file), file.string(), lineOf(file, "stature:"), "manikin.stature",
              "expected no stature with a manikin file");
}

}  // namespace
}  // namespace narrowgap
