#include "narrowgap/report/gltf_writer.h"

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/report/tessellation.h"
#include "narrowgap/scene/rpy.h"

namespace narrowgap {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kLineStrip = 3;

enum Material { kObstacle, kBody, kHand, kPath, kGap };

json materials() {
  const auto pbr = [](const char* name, std::array<double, 4> rgba, double roughness) {
    return json{
        {"name", name},
        {"pbrMetallicRoughness", {{"baseColorFactor", rgba}, {"metallicFactor", 0.0}, {"roughnessFactor", roughness}}}};
  };
  json gap = pbr("gap_region", {0.15, 0.8, 0.3, 0.35}, 1.0);
  gap["alphaMode"] = "BLEND";
  gap["doubleSided"] = true;
  json obstacle = pbr("obstacle", {0.62, 0.64, 0.68, 1.0}, 0.7);
  obstacle["doubleSided"] = true;  // meshes are surfaces, seen from inside too
  return json::array({obstacle, pbr("manikin", {0.86, 0.66, 0.52, 1.0}, 0.8), pbr("hand", {0.95, 0.5, 0.25, 1.0}, 0.8),
                      pbr("sphere_path", {0.1, 0.45, 1.0, 1.0}, 1.0), gap});
}

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// x, y, z, w, as glTF orders a quaternion.
Eigen::Vector4d quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return {q.x(), q.y(), q.z(), q.w()};
}

json trs(const Eigen::Isometry3d& X) {
  const Eigen::Vector4d q = quaternion(X.linear());
  return {{"translation", vec3(X.translation())}, {"rotation", json::array({q[0], q[1], q[2], q[3]})}};
}

// The document under construction: JSON and the one binary buffer.
class GlbBuilder {
 public:
  GlbBuilder() {
    doc_ = {{"asset", {{"version", "2.0"}, {"generator", "narrowgap"}}},
            {"scene", 0},
            {"scenes", json::array()},
            {"nodes", json::array()},
            {"meshes", json::array()},
            {"materials", materials()},
            {"accessors", json::array()},
            {"bufferViews", json::array()}};
  }

  json& doc() { return doc_; }

  // A bufferView over `bytes` bytes appended at a 4-byte boundary.
  int addView(const void* data, std::size_t bytes, std::optional<int> target) {
    while (bin_.size() % 4) bin_.push_back('\0');
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (target) view["target"] = *target;
    bin_.append(static_cast<const char*>(data), bytes);
    doc_["bufferViews"].push_back(view);
    return static_cast<int>(doc_["bufferViews"].size()) - 1;
  }

  // A float accessor of `width` components per element (1 SCALAR, 3 VEC3, 4 VEC4).
  int addFloats(const std::vector<float>& values, int width, std::optional<int> target, bool bounds) {
    static const char* kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const std::size_t count = values.size() / width;
    json accessor = {{"bufferView", addView(values.data(), values.size() * sizeof(float), target)},
                     {"componentType", kFloat},
                     {"count", count},
                     {"type", kTypes[width]}};
    if (bounds) {
      std::vector<float> lo(width, std::numeric_limits<float>::max()), hi(width, std::numeric_limits<float>::lowest());
      for (std::size_t i = 0; i < values.size(); ++i) {
        lo[i % width] = std::min(lo[i % width], values[i]);
        hi[i % width] = std::max(hi[i % width], values[i]);
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    doc_["accessors"].push_back(accessor);
    return static_cast<int>(doc_["accessors"].size()) - 1;
  }

  int addIndices(const std::vector<std::uint32_t>& indices) {
    json accessor = {{"bufferView", addView(indices.data(), indices.size() * 4, kElementArrayBuffer)},
                     {"componentType", kUnsignedInt},
                     {"count", indices.size()},
                     {"type", "SCALAR"}};
    doc_["accessors"].push_back(accessor);
    return static_cast<int>(doc_["accessors"].size()) - 1;
  }

  // A mesh of one triangle primitive; -1 when the surface is empty.
  int addMesh(const std::string& name, const SurfaceMesh& surface, Material material) {
    if (surface.indices.empty()) return -1;
    std::vector<float> positions, normals;
    for (std::size_t i = 0; i < surface.positions_mm.size(); ++i) {
      positions.insert(positions.end(), surface.positions_mm[i].data(), surface.positions_mm[i].data() + 3);
      normals.insert(normals.end(), surface.normals[i].data(), surface.normals[i].data() + 3);
    }
    json primitive = {{"attributes",
                       {{"POSITION", addFloats(positions, 3, kArrayBuffer, true)},
                        {"NORMAL", addFloats(normals, 3, kArrayBuffer, false)}}},
                      {"indices", addIndices(surface.indices)},
                      {"material", material}};
    doc_["meshes"].push_back({{"name", name}, {"primitives", json::array({primitive})}});
    return static_cast<int>(doc_["meshes"].size()) - 1;
  }

  int addLineStrip(const std::string& name, const std::vector<Eigen::Vector3d>& points, Material material) {
    std::vector<float> positions;
    for (const auto& p : points) positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
    json primitive = {{"attributes", {{"POSITION", addFloats(positions, 3, kArrayBuffer, true)}}},
                      {"mode", kLineStrip},
                      {"material", material}};
    doc_["meshes"].push_back({{"name", name}, {"primitives", json::array({primitive})}});
    return static_cast<int>(doc_["meshes"].size()) - 1;
  }

  int addNode(json node) {
    doc_["nodes"].push_back(std::move(node));
    return static_cast<int>(doc_["nodes"].size()) - 1;
  }

  void addChild(int parent, int child) { doc_["nodes"][parent]["children"].push_back(child); }

  // The GLB container: header, JSON chunk (space padded), BIN chunk (zero padded).
  std::string finish() {
    while (bin_.size() % 4) bin_.push_back('\0');
    doc_["buffers"] = json::array({{{"byteLength", bin_.size()}}});
    std::string text = doc_.dump();
    while (text.size() % 4) text.push_back(' ');
    std::string out;
    const auto put = [&out](std::uint32_t v) {
      char b[4];
      std::memcpy(b, &v, 4);  // GLB is little endian, as every platform this builds on
      out.append(b, 4);
    };
    put(0x46546C67u);  // "glTF"
    put(2);
    put(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin_.size()));
    put(static_cast<std::uint32_t>(text.size()));
    put(0x4E4F534Au);  // "JSON"
    out += text;
    put(static_cast<std::uint32_t>(bin_.size()));
    put(0x004E4942u);  // "BIN\0"
    out += bin_;
    return out;
  }

 private:
  json doc_;
  std::string bin_;
};

bool isHandShape(const ManikinModel& model, int shape) {
  for (const HandInfo* hand : {&model.right_hand, &model.left_hand}) {
    for (int s : hand->hand_shapes)
      if (s == shape) return true;
  }
  return false;
}

// The pose of each link in its parent link's frame (the world for the root), per configuration.
std::vector<std::vector<Eigen::Isometry3d>> localPoses(const ManikinModel& model,
                                                       const std::vector<Eigen::VectorXd>& motion) {
  KinematicsData data(model);
  std::vector<std::vector<Eigen::Isometry3d>> out(model.links.size());
  for (const Eigen::VectorXd& q : motion) {
    forwardKinematics(model, data, q);
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      const int parent = model.links[i].parent;
      out[i].push_back(parent < 0 ? data.X_WL[i] : data.X_WL[parent].inverse() * data.X_WL[i]);
    }
  }
  return out;
}

void addAnimation(GlbBuilder& b, const std::vector<int>& link_nodes,
                  const std::vector<std::vector<Eigen::Isometry3d>>& poses, double dt) {
  const std::size_t keys = poses.front().size();
  std::vector<float> times;
  for (std::size_t k = 0; k < keys; ++k) times.push_back(static_cast<float>(k * dt));
  const int input = b.addFloats(times, 1, std::nullopt, true);
  json samplers = json::array(), channels = json::array();
  for (std::size_t i = 0; i < link_nodes.size(); ++i) {
    std::vector<float> translations, rotations;
    Eigen::Vector4d previous = Eigen::Vector4d::Zero();
    for (const Eigen::Isometry3d& X : poses[i]) {
      for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(X.translation()[c]));
      Eigen::Vector4d q = quaternion(X.linear());
      if (q.dot(previous) < 0.0) q = -q;  // the short way between keys
      previous = q;
      for (int c = 0; c < 4; ++c) rotations.push_back(static_cast<float>(q[c]));
    }
    const int sampler = static_cast<int>(samplers.size());
    samplers.push_back(
        {{"input", input}, {"output", b.addFloats(translations, 3, std::nullopt, false)}, {"interpolation", "LINEAR"}});
    samplers.push_back(
        {{"input", input}, {"output", b.addFloats(rotations, 4, std::nullopt, false)}, {"interpolation", "LINEAR"}});
    channels.push_back({{"sampler", sampler}, {"target", {{"node", link_nodes[i]}, {"path", "translation"}}}});
    channels.push_back({{"sampler", sampler + 1}, {"target", {{"node", link_nodes[i]}, {"path", "rotation"}}}});
  }
  b.doc()["animations"] = json::array({{{"name", "motion"}, {"samplers", samplers}, {"channels", channels}}});
}

}  // namespace

std::string glbFile(const GltfContent& content) {
  if (!content.scene || !content.model) throw std::invalid_argument("glbFile: scene and model are required");
  if (content.motion.empty()) throw std::invalid_argument("glbFile: the motion has no configuration");
  const ManikinModel& model = *content.model;
  for (const auto& q : content.motion) {
    if (q.size() != model.dof()) throw std::invalid_argument("glbFile: a configuration has the wrong size");
  }
  GlbBuilder b;
  // mm, z up -> m, y up: a quarter turn about x, and 1/1000.
  const int root = b.addNode({{"name", "narrowgap_world_mm_z_up"},
                              {"rotation", {-0.70710678118654752, 0.0, 0.0, 0.70710678118654752}},
                              {"scale", {0.001, 0.001, 0.001}},
                              {"children", json::array()}});
  b.doc()["scenes"].push_back({{"name", "narrowgap"}, {"nodes", json::array({root})}});

  for (const Obstacle& o : content.scene->obstacles) {
    json node = trs(o.X_WO);
    node["name"] = o.name;
    const int mesh = b.addMesh(o.name, tessellate(o.shape, kObstacleSegments), kObstacle);
    if (mesh >= 0) node["mesh"] = mesh;
    b.addChild(root, b.addNode(node));
  }

  const auto poses = localPoses(model, content.motion);
  std::vector<int> link_nodes;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    json node = trs(poses[i].front());
    node["name"] = model.links[i].name;
    link_nodes.push_back(b.addNode(node));
    const int parent = model.links[i].parent;
    b.addChild(parent < 0 ? root : link_nodes[parent], link_nodes.back());
  }
  for (std::size_t s = 0; s < model.body.shapes.size(); ++s) {
    const BodyShape& shape = model.body.shapes[s];
    const std::string name = shape.link_name + "_" + shapeTypeName(shape.shape.type) + std::to_string(s);
    json node = trs(shape.X_LS);
    node["name"] = name;
    const int mesh =
        b.addMesh(name, tessellate(shape.shape, 20), isHandShape(model, static_cast<int>(s)) ? kHand : kBody);
    if (mesh >= 0) node["mesh"] = mesh;
    b.addChild(link_nodes[shape.link], b.addNode(node));
  }

  if (content.path_W.size() >= 2) {
    b.addChild(root,
               b.addNode({{"name", "sphere_path"}, {"mesh", b.addLineStrip("sphere_path", content.path_W, kPath)}}));
  }
  if (content.gap) {
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear() = rotationFromRpyDeg(content.gap->rpy_deg);
    X_WG.translation() = content.gap->center_mm;
    json node = trs(X_WG);
    node["name"] = "gap_region";
    node["mesh"] = b.addMesh("gap_region", tessellate(Shape::box(content.gap->size_mm)), kGap);
    b.addChild(root, b.addNode(node));
  }
  if (content.motion.size() > 1) addAnimation(b, link_nodes, poses, content.seconds_per_configuration);
  return b.finish();
}

}  // namespace narrowgap
