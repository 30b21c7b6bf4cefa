#include "scene_reader.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "../messages/did_you_mean.h"
#include "narrowgap/error.h"
#include "narrowgap/scene/mesh_io.h"
#include "narrowgap/scene/rpy.h"
#include "node_reader.h"

namespace narrowgap::study_detail {

std::filesystem::path includeSceneFile(SourceNode& root, const std::filesystem::path& study_file,
                                       const InputLimits& limits, std::map<std::string, SourceLocation>* locations) {
  SourceNode* scene = root.find("scene");
  if (scene == nullptr || !scene->isMap()) return {};
  const SourceNode* file_node = scene->find("file");
  if (file_node == nullptr) return {};
  std::optional<SourceNode> floor;  // scene.floor beside scene.file: the study's word over the file's
  for (const auto& child : scene->children) {
    if (child.key == "floor") {
      floor = child;
    } else if (child.key != "file") {
      fail(child, "scene." + child.key,
           "expected either scene.file or an inline scene, got both (the scene file holds "
           "the obstacles)");
    }
  }
  const std::string written = readString(*file_node, "scene.file");
  const std::filesystem::path scene_file = resolvePath(*file_node, written, study_file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene_file, ec)) {
    fail(*file_node, "scene.file",
         "expected an existing scene file, got " + written + " (no such file: " + scene_file.string() + ")");
  }
  (*locations)["scene"] = scene->origin.where();
  (*locations)["scene.file"] = file_node->origin.where();

  SourceNode included = parseYamlFile(scene_file, scene_file.string(), limits);
  if (!included.isMap()) {
    fail(included, "scene",
         "expected a scene file with obstacles:, got " +
             (included.isNull() ? std::string("an empty file") : included.describe()));
  }
  if (const SourceNode* nested = included.find("file")) {
    fail(*nested, "scene.file", "expected obstacles in a scene file, got another include (scene files do not nest)");
  }
  included.key = "scene";
  if (floor) {
    std::erase_if(included.children, [](const SourceNode& c) { return c.key == "floor"; });
    included.children.push_back(std::move(*floor));
  }
  *scene = std::move(included);
  return scene_file;
}

namespace {

const std::vector<std::string> kShapes = {"box", "sphere", "cylinder", "capsule", "mesh"};
const std::vector<std::string> kObstacleKeys = {"name", "shape", "radius", "length", "size", "file", "scale", "pose"};

std::vector<std::string> keysOf(const std::string& shape) {
  if (shape == "box") return {"name", "shape", "size", "pose"};
  if (shape == "sphere") return {"name", "shape", "radius", "pose"};
  if (shape == "mesh") return {"name", "shape", "file", "scale", "pose"};
  return {"name", "shape", "radius", "length", "pose"};  // cylinder, capsule
}

// A mesh in m scaled to mm is 1000; past 1e6 a scale is a typo.
constexpr double kMaxScale = 1e6;

using MeshCache = std::map<std::pair<std::string, double>, std::shared_ptr<const TriangleMesh>>;

Shape readMeshShape(const MapReader& obstacle, const std::filesystem::path& study_file, const InputLimits& limits,
                    MeshCache* cache, MeshSource* source) {
  const SourceNode& file_node = obstacle.require("file", "a mesh file (STL, OBJ or PLY)");
  const std::string written = readString(file_node, obstacle.childKey("file"));
  double scale = 1.0;
  if (const SourceNode* s = obstacle.find("scale"))
    scale = readNumber(*s, obstacle.childKey("scale"), Bounds{0.0, kMaxScale, true, false});
  const std::filesystem::path file = resolvePath(file_node, written, study_file);
  std::shared_ptr<const TriangleMesh>& mesh = (*cache)[{file.string(), scale}];
  if (!mesh) {
    try {
      MeshLimits mesh_limits;
      mesh_limits.file_size_bytes = limits.mesh_file_size_bytes;
      mesh_limits.triangles = limits.mesh_triangles;
      mesh_limits.extent_mm = limits.extent_mm;
      mesh = loadMesh(file, scale, mesh_limits);
    } catch (const InputError& e) {
      fail(file_node, obstacle.childKey("file"), std::string(e.what()));
    }
  }
  *source = MeshSource{file, scale};
  return Shape::triangleMesh(mesh);
}

Shape readShape(const MapReader& obstacle, const std::string& shape, const std::filesystem::path& study_file,
                const InputLimits& limits, MeshCache* cache, MeshSource* source) {
  auto positive = [&](const std::string& key, const std::string& expected) {
    return readLength(obstacle.require(key, expected), obstacle.childKey(key), limits.extent_mm);
  };
  if (shape == "box") {
    const std::string what = "sizes [x, y, z] > 0 (full edge lengths, mm)";
    return Shape::box(readSizes3(obstacle.require("size", what), obstacle.childKey("size"), limits.extent_mm, what));
  }
  if (shape == "sphere") return Shape::sphere(positive("radius", "a radius > 0 (mm)"));
  if (shape == "cylinder") {
    return Shape::cylinder(positive("radius", "a radius > 0 (mm)"),
                           positive("length", "a length > 0 (mm, along local z)"));
  }
  if (shape == "capsule") {
    return Shape::capsule(positive("radius", "a radius > 0 (mm)"),
                          positive("length", "a length > 0 (mm, between the end-sphere centres, along local z)"));
  }
  return readMeshShape(obstacle, study_file, limits, cache, source);
}

Eigen::Isometry3d readPose(const SourceNode* node, const std::string& key, double extent_mm) {
  if (node == nullptr) return Eigen::Isometry3d::Identity();
  const MapReader pose(*node, key, {"position", "rpy"});
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (const SourceNode* p = pose.find("position")) position = readPoint3(*p, pose.childKey("position"), extent_mm);
  if (const SourceNode* r = pose.find("rpy")) {
    rpy = readAngles3(*r, pose.childKey("rpy"), "angles [roll, pitch, yaw] in degrees");
  }
  return poseFromPositionRpy(position, rpy);
}

}  // namespace

void readScene(const SourceNode& scene_node, bool from_file, const std::filesystem::path& study_file, Study* study) {
  const MapReader scene(scene_node, "scene",
                        from_file ? std::vector<std::string>{"obstacles", "description", "floor"}
                                  : std::vector<std::string>{"file", "obstacles", "floor"});
  if (const SourceNode* floor = scene.find("floor")) {
    study->floor = readBool(*floor, "scene.floor");
    study->locations["scene.floor"] = floor->origin.where();
  }
  const SourceNode& list = scene.require("obstacles", "a list of obstacles");
  if (!list.isSequence() && !list.isNull())
    fail(list, "scene.obstacles", "expected a list of obstacles, got " + list.describe());
  if (list.children.size() > static_cast<std::size_t>(study->limits.obstacles)) {
    fail(list, "scene.obstacles",
         "expected at most " + std::to_string(study->limits.obstacles) + " obstacles, got " +
             std::to_string(list.children.size()) + " " + limitNote("obstacles"));
  }

  MeshCache cache;
  std::map<std::string, std::string> name_key;  // name -> dotted key of the obstacle that has it
  for (std::size_t i = 0; i < list.children.size(); ++i) {
    const std::string key = "scene.obstacles." + std::to_string(i);
    const MapReader obstacle(list.children[i], key, kObstacleKeys);
    const SourceNode& shape_node = obstacle.require("shape", "one of " + detail::joinNames(kShapes));
    const std::string shape = readChoice(shape_node, obstacle.childKey("shape"), kShapes);
    const std::vector<std::string> allowed = keysOf(shape);
    for (const auto& child : list.children[i].children) {
      if (std::find(allowed.begin(), allowed.end(), child.key) == allowed.end()) {
        fail(child, obstacle.childKey(child.key),
             "not a key of a " + shape + " obstacle; expected only " + detail::joinNames(allowed));
      }
    }

    Obstacle out;
    out.name = "obstacle_" + std::to_string(i);
    const SourceNode* name_node = obstacle.find("name");
    if (name_node != nullptr) {
      out.name = readString(*name_node, obstacle.childKey("name"));
      if (out.name.empty()) fail(*name_node, obstacle.childKey("name"), "expected a non-empty name, got \"\"");
    }
    const SourceNode& name_at = name_node != nullptr ? *name_node : list.children[i];
    if (const auto it = name_key.find(out.name); it != name_key.end()) {
      fail(name_at, name_node != nullptr ? obstacle.childKey("name") : key,
           "expected a unique obstacle name, got \"" + out.name + "\", already the name of " + it->second + " (at " +
               study->locations[it->second].str() + ")");
    }
    name_key[out.name] = key;
    study->locations[key] = list.children[i].origin.where();

    MeshSource source;
    out.shape = readShape(obstacle, shape, study_file, study->limits, &cache, &source);
    out.X_WO = readPose(obstacle.find("pose"), obstacle.childKey("pose"), study->limits.extent_mm);
    if (shape == "mesh") study->mesh_sources[out.name] = source;
    study->scene.obstacles.push_back(std::move(out));
  }
}

}  // namespace narrowgap::study_detail
