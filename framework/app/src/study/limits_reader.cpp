#include "limits_reader.h"

#include <cmath>
#include <functional>

#include "node_reader.h"

namespace narrowgap::study_detail {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;
constexpr double kMaxFileMiB = 1024.0 * 1024.0;  // 1 TiB

// One key: how to read it from a node into the limits, and how to write it back.
struct LimitKey {
  const char* name;
  std::function<void(const SourceNode&, const std::string&, InputLimits*)> read;
  std::function<std::string(const InputLimits&)> text;
};

LimitKey integerKey(const char* name, int InputLimits::*field, double ceiling) {
  return {name,
          [field, ceiling](const SourceNode& n, const std::string& key, InputLimits* l) {
            l->*field = static_cast<int>(readInteger(n, key, Bounds::closed(1, ceiling)));
          },
          [field](const InputLimits& l) { return std::to_string(l.*field); }};
}

LimitKey countKey(const char* name, std::uint64_t InputLimits::*field, double ceiling) {
  return {name,
          [field, ceiling](const SourceNode& n, const std::string& key, InputLimits* l) {
            l->*field = static_cast<std::uint64_t>(readInteger(n, key, Bounds::closed(1, ceiling)));
          },
          [field](const InputLimits& l) { return std::to_string(l.*field); }};
}

LimitKey mibKey(const char* name, std::uint64_t InputLimits::*field) {
  return {name,
          [field](const SourceNode& n, const std::string& key, InputLimits* l) {
            const double mib = readNumber(n, key, Bounds{0.0, kMaxFileMiB, true, false});
            l->*field = static_cast<std::uint64_t>(std::llround(mib * kMiB));
          },
          [field](const InputLimits& l) { return formatNumber(static_cast<double>(l.*field) / kMiB); }};
}

const std::vector<LimitKey>& keys() {
  static const std::vector<LimitKey> all = {
      mibKey("file_size", &InputLimits::file_size_bytes),
      integerKey("yaml_depth", &InputLimits::yaml_depth, InputLimitCeilings::kYamlDepth),
      countKey("yaml_nodes", &InputLimits::yaml_nodes, static_cast<double>(InputLimitCeilings::kYamlNodes)),
      integerKey("obstacles", &InputLimits::obstacles, 1e8),
      mibKey("mesh_file_size", &InputLimits::mesh_file_size_bytes),
      countKey("mesh_triangles", &InputLimits::mesh_triangles, 5e8),
      {"extent",
       [](const SourceNode& n, const std::string& key, InputLimits* l) {
         l->extent_mm = readNumber(n, key, Bounds{0.0, InputLimitCeilings::kExtentMm, true, false});
       },
       [](const InputLimits& l) { return formatNumber(l.extent_mm); }},
      integerKey("n1", &InputLimits::n1, 1e6),
      integerKey("n2", &InputLimits::n2, 1e6),
      integerKey("insertion_steps", &InputLimits::insertion_steps, 1e6),
      integerKey("threads", &InputLimits::threads, 1e5),
      integerKey("top_n", &InputLimits::top_n, 1e5),
      integerKey("roll_angles", &InputLimits::roll_angles, 1e6),
  };
  return all;
}

}  // namespace

const std::vector<std::string>& limitKeys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& k : keys()) out.emplace_back(k.name);
    return out;
  }();
  return names;
}

void readLimits(const SourceNode& node, InputLimits* limits) {
  const MapReader m(node, "limits", limitKeys());
  for (const auto& k : keys()) {
    if (const SourceNode* n = m.find(k.name)) k.read(*n, m.childKey(k.name), limits);
  }
}

std::vector<std::pair<std::string, std::string>> limitValues(const InputLimits& limits) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys()) out.emplace_back(k.name, k.text(limits));
  return out;
}

}  // namespace narrowgap::study_detail
