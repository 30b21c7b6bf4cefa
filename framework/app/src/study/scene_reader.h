// The scene section of a study: the scene include and the obstacles.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "narrowgap/study/study.h"
#include "source_node.h"

namespace narrowgap::study_detail {

// Replaces `scene: {file: x.yaml}` in the study tree by the scene file's
// content (its nodes keep the scene file as origin) and returns the scene
// file, or an empty path when the scene is inline. Records the include's own
// keys ("scene", "scene.file") in `locations`.
// The scene file is read under `limits` (file size, YAML depth and nodes).
std::filesystem::path includeSceneFile(SourceNode& root, const std::filesystem::path& study_file,
                                       const InputLimits& limits, std::map<std::string, SourceLocation>* locations);

// Reads the obstacles of the scene node into study->scene and study->mesh_sources,
// held to study->limits (number of obstacles, extent, mesh files).
void readScene(const SourceNode& scene, bool from_file, const std::filesystem::path& study_file, Study* study);

}  // namespace narrowgap::study_detail
