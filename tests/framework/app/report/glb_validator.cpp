#include "glb_validator.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>

namespace narrowgap::test {
namespace {

using nlohmann::json;

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

int components(const std::string& type) {
  static const std::map<std::string, int> n = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                               {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  const auto it = n.find(type);
  return it == n.end() ? 0 : it->second;
}

int componentBytes(int type) {
  switch (type) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

struct Checker {
  const GlbFile& f;
  std::vector<std::string>& errors;
  void fail(const std::string& what) { errors.push_back(what); }

  void bufferViews() {
    const json& buffers = f.doc.value("buffers", json::array());
    if (buffers.size() != 1) return fail("expected one buffer, got " + std::to_string(buffers.size()));
    const std::size_t length = buffers[0].value("byteLength", 0);
    if (length > f.bin.size()) fail("buffer byteLength " + std::to_string(length) + " exceeds the BIN chunk");
    if (f.bin.size() > length + 3) fail("BIN chunk longer than the buffer plus padding");
    int i = 0;
    for (const json& v : f.doc.value("bufferViews", json::array())) {
      const std::size_t offset = v.value("byteOffset", 0), bytes = v.value("byteLength", 0);
      const std::string name = "bufferView " + std::to_string(i++);
      if (v.value("buffer", -1) != 0) fail(name + ": no such buffer");
      if (bytes == 0) fail(name + ": byteLength 0");
      if (offset + bytes > length) fail(name + ": range ends past the buffer");
      if (offset % 4) fail(name + ": byteOffset not 4-byte aligned");
    }
  }

  void accessors() {
    const json& views = f.doc.value("bufferViews", json::array());
    int i = 0;
    for (const json& a : f.doc.value("accessors", json::array())) {
      const std::string name = "accessor " + std::to_string(i++);
      const int view = a.value("bufferView", -1);
      if (view < 0 || view >= static_cast<int>(views.size())) {
        fail(name + ": no such bufferView");
        continue;
      }
      const int width = components(a.value("type", "")), size = componentBytes(a.value("componentType", 0));
      if (!width || !size) {
        fail(name + ": bad type or componentType");
        continue;
      }
      const std::size_t count = a.value("count", 0);
      if (count == 0) fail(name + ": count 0");
      const std::size_t element = static_cast<std::size_t>(width) * size;
      const std::size_t stride = views[view].value("byteStride", element);
      const std::size_t offset = a.value("byteOffset", 0);
      if (offset % size) fail(name + ": byteOffset not a multiple of the component size");
      if (count > 0 && offset + (count - 1) * stride + element > views[view].value("byteLength", 0u)) {
        fail(name + ": byteOffset + count * stride exceeds its bufferView");
      }
      if (a.contains("min") != a.contains("max")) fail(name + ": min without max or max without min");
    }
  }

  void boundsOf(int accessor, const std::string& where) {
    const json& a = f.doc["accessors"][accessor];
    if (!a.contains("min") || !a.contains("max")) return fail(where + ": POSITION accessor without min/max");
    const std::vector<float> v = accessorFloats(f, accessor);
    const int width = components(a.value("type", ""));
    if (a.value("type", "") != "VEC3" || a.value("componentType", 0) != 5126)
      return fail(where + ": POSITION not float VEC3");
    if (a["min"].size() != 3 || a["max"].size() != 3) return fail(where + ": min/max not of 3 components");
    for (int c = 0; c < width; ++c) {
      float lo = INFINITY, hi = -INFINITY;
      for (std::size_t k = c; k < v.size(); k += width) {
        lo = std::min(lo, v[k]);
        hi = std::max(hi, v[k]);
      }
      if (a["min"][c].get<float>() != lo || a["max"][c].get<float>() != hi) {
        fail(where + ": POSITION min/max do not match the data, component " + std::to_string(c));
      }
    }
  }

  void meshes() {
    const int accessors = static_cast<int>(f.doc.value("accessors", json::array()).size());
    int m = 0;
    for (const json& mesh : f.doc.value("meshes", json::array())) {
      const std::string name = "mesh " + std::to_string(m++);
      if (mesh.value("primitives", json::array()).empty()) fail(name + ": no primitives");
      for (const json& p : mesh.value("primitives", json::array())) {
        const json& attributes = p.value("attributes", json::object());
        if (!attributes.contains("POSITION")) {
          fail(name + ": primitive without POSITION");
          continue;
        }
        std::size_t vertices = 0;
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
          const int acc = it.value().get<int>();
          if (acc < 0 || acc >= accessors) {
            fail(name + ": attribute " + it.key() + " names no accessor");
            continue;
          }
          const std::size_t count = f.doc["accessors"][acc].value("count", 0);
          if (vertices && count != vertices) fail(name + ": attributes of different counts");
          vertices = count;
        }
        if (p.contains("indices")) {
          const int acc = p["indices"].get<int>();
          if (acc < 0 || acc >= accessors) {
            fail(name + ": indices name no accessor");
          } else {
            const json& a = f.doc["accessors"][acc];
            if (a.value("componentType", 0) != 5125 || a.value("type", "") != "SCALAR") {
              fail(name + ": indices not unsigned int scalars");
            } else {
              const auto& view = f.doc["bufferViews"][a.value("bufferView", 0)];
              const std::size_t base = view.value("byteOffset", 0u) + a.value("byteOffset", 0u);
              for (std::size_t k = 0; k < a.value("count", 0u); ++k) {
                if (u32(f.bin, base + 4 * k) >= vertices) {
                  fail(name + ": index past the last vertex");
                  break;
                }
              }
              if (p.value("mode", 4) == 4 && a.value("count", 0) % 3)
                fail(name + ": triangle indices not a multiple of 3");
            }
          }
        }
        const int acc = attributes["POSITION"].get<int>();
        if (acc >= 0 && acc < accessors) boundsOf(acc, name);
      }
    }
  }

  void nodes() {
    const json& nodes = f.doc.value("nodes", json::array());
    const int n = static_cast<int>(nodes.size());
    std::vector<int> parent(n, -1);
    for (int i = 0; i < n; ++i) {
      if (nodes[i].contains("children") && nodes[i]["children"].empty())
        fail("node " + std::to_string(i) + ": empty children");
      for (const json& c : nodes[i].value("children", json::array())) {
        const int child = c.get<int>();
        if (child < 0 || child >= n) {
          fail("node " + std::to_string(i) + ": child out of range");
        } else if (parent[child] >= 0) {
          fail("node " + std::to_string(child) + ": more than one parent");
        } else {
          parent[child] = i;
        }
      }
      if (nodes[i].contains("mesh") &&
          nodes[i]["mesh"].get<int>() >= static_cast<int>(f.doc.value("meshes", json::array()).size())) {
        fail("node " + std::to_string(i) + ": no such mesh");
      }
      if (nodes[i].contains("rotation")) {
        double norm = 0.0;
        for (const json& c : nodes[i]["rotation"]) norm += c.get<double>() * c.get<double>();
        if (std::abs(norm - 1.0) > 1e-5) fail("node " + std::to_string(i) + ": rotation not a unit quaternion");
      }
    }
    for (int i = 0; i < n; ++i) {  // walking up from any node must end at a root within n steps
      int steps = 0;
      for (int at = i; at >= 0 && steps <= n; at = parent[at]) ++steps;
      if (steps > n) return fail("node hierarchy has a cycle through node " + std::to_string(i));
    }
    for (const json& scene : f.doc.value("scenes", json::array())) {
      for (const json& r : scene.value("nodes", json::array())) {
        const int root = r.get<int>();
        if (root < 0 || root >= n || parent[root] >= 0)
          fail("scene root " + std::to_string(root) + " is not a root node");
      }
    }
  }

  void animations() {
    const int n = static_cast<int>(f.doc.value("nodes", json::array()).size());
    for (const json& animation : f.doc.value("animations", json::array())) {
      const json& samplers = animation.value("samplers", json::array());
      for (const json& s : samplers) {
        const std::vector<float> t = accessorFloats(f, s.value("input", -1));
        if (t.empty()) {
          fail("animation sampler without input times");
          continue;
        }
        for (std::size_t k = 1; k < t.size(); ++k) {
          if (!(t[k] > t[k - 1])) {
            fail("animation sampler input not strictly increasing");
            break;
          }
        }
        const json& in = f.doc["accessors"][s["input"].get<int>()];
        if (!in.contains("min") || !in.contains("max")) fail("animation sampler input without min/max");
        const std::size_t outputs = f.doc["accessors"][s.value("output", 0)].value("count", 0u);
        if (outputs != t.size()) fail("animation sampler output count differs from its input count");
      }
      for (const json& c : animation.value("channels", json::array())) {
        const int sampler = c.value("sampler", -1), node = c["target"].value("node", -1);
        if (sampler < 0 || sampler >= static_cast<int>(samplers.size())) fail("animation channel names no sampler");
        if (node < 0 || node >= n) fail("animation channel targets no node");
        const std::string path = c["target"].value("path", "");
        if (path == "rotation") {
          const std::vector<float> q = accessorFloats(f, samplers[sampler]["output"].get<int>());
          for (std::size_t k = 0; k + 3 < q.size(); k += 4) {
            const double norm = q[k] * q[k] + q[k + 1] * q[k + 1] + q[k + 2] * q[k + 2] + q[k + 3] * q[k + 3];
            if (std::abs(norm - 1.0) > 1e-4) {
              fail("animation rotation key not a unit quaternion");
              break;
            }
          }
        } else if (path != "translation" && path != "scale" && path != "weights") {
          fail("animation channel path '" + path + "'");
        }
      }
    }
  }
};

}  // namespace

GlbFile parseGlb(const std::string& bytes, std::vector<std::string>& errors) {
  GlbFile out;
  if (bytes.size() < 20) {
    errors.push_back("shorter than a GLB header and one chunk header");
    return out;
  }
  if (u32(bytes, 0) != 0x46546C67u) errors.push_back("magic is not glTF");
  if (u32(bytes, 4) != 2) errors.push_back("container version is not 2");
  if (u32(bytes, 8) != bytes.size())
    errors.push_back("header length " + std::to_string(u32(bytes, 8)) + " differs from the file size " +
                     std::to_string(bytes.size()));
  const std::size_t json_length = u32(bytes, 12);
  if (u32(bytes, 16) != 0x4E4F534Au) errors.push_back("first chunk is not JSON");
  if (json_length % 4) errors.push_back("JSON chunk length not a multiple of 4");
  if (20 + json_length > bytes.size()) {
    errors.push_back("JSON chunk runs past the end of the file");
    return out;
  }
  try {
    out.doc = json::parse(bytes.substr(20, json_length));
  } catch (const std::exception& e) {
    errors.push_back(std::string("JSON chunk does not parse: ") + e.what());
    return out;
  }
  const std::size_t bin_at = 20 + json_length;
  if (bin_at < bytes.size()) {
    if (bin_at + 8 > bytes.size()) {
      errors.push_back("BIN chunk header cut short");
      return out;
    }
    const std::size_t bin_length = u32(bytes, bin_at);
    if (u32(bytes, bin_at + 4) != 0x004E4942u) errors.push_back("second chunk is not BIN");
    if (bin_length % 4) errors.push_back("BIN chunk length not a multiple of 4");
    if (bin_at + 8 + bin_length != bytes.size()) errors.push_back("BIN chunk length does not end the file");
    out.bin = bytes.substr(bin_at + 8, std::min(bin_length, bytes.size() - bin_at - 8));
  }
  return out;
}

std::vector<float> accessorFloats(const GlbFile& file, int accessor) {
  const json& accessors = file.doc.value("accessors", json::array());
  if (accessor < 0 || accessor >= static_cast<int>(accessors.size())) return {};
  const json& a = accessors[accessor];
  if (a.value("componentType", 0) != 5126) return {};
  const json& view = file.doc["bufferViews"][a.value("bufferView", 0)];
  const int width = components(a.value("type", ""));
  const std::size_t stride = view.value("byteStride", static_cast<std::size_t>(width) * 4);
  const std::size_t base = view.value("byteOffset", 0u) + a.value("byteOffset", 0u);
  std::vector<float> out;
  for (std::size_t k = 0; k < a.value("count", 0u); ++k) {
    for (int c = 0; c < width; ++c) {
      const std::size_t at = base + k * stride + 4 * c;
      if (at + 4 > file.bin.size()) return {};
      float v = 0.0f;
      std::memcpy(&v, file.bin.data() + at, 4);
      out.push_back(v);
    }
  }
  return out;
}

std::vector<std::string> validateGlb(const std::string& bytes) {
  std::vector<std::string> errors;
  const GlbFile file = parseGlb(bytes, errors);
  if (!errors.empty() || file.doc.is_null()) return errors;
  if (file.doc["asset"].value("version", "") != "2.0") errors.push_back("asset.version is not 2.0");
  Checker check{file, errors};
  check.bufferViews();
  if (!errors.empty()) return errors;  // the rest reads through the views
  check.accessors();
  if (!errors.empty()) return errors;
  check.meshes();
  check.nodes();
  check.animations();
  return errors;
}

}  // namespace narrowgap::test
