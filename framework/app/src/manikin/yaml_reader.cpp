#include "yaml_reader.h"

#include <cmath>
#include <cstdio>

#include "narrowgap/error.h"

namespace narrowgap::manikin_detail {

std::string childKey(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

std::string indexKey(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string formatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buffer;
}

int YamlReader::line(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

YAML::Node YamlReader::keyOf(const YAML::Node& map, const std::string& child) {
  if (map.IsDefined() && map.IsMap()) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == child) return it->first;
    }
  }
  return map;
}

std::string YamlReader::describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  throw InputError(file_, line(at), key, message);
}

void YamlReader::failAtLine(int line, const std::string& key, const std::string& message) const {
  throw InputError(file_, line, key, message);
}

void YamlReader::expectMap(const YAML::Node& node, const std::string& key,
                           const std::vector<std::string>& known) const {
  if (!node.IsDefined() || !node.IsMap()) fail(node, key, "expected a map, got " + describe(node));
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : std::string();
    bool found = false;
    for (const auto& k : known) found = found || k == name;
    if (!found) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(it->first, childKey(key, name), "expected one of " + list + ", got unknown key '" + name + "'");
    }
  }
}

YAML::Node YamlReader::require(const YAML::Node& map, const std::string& map_key, const std::string& child,
                               const std::string& expected) const {
  const YAML::Node node = map[child];
  if (!node.IsDefined() || node.IsNull())
    fail(node.IsDefined() ? node : map, childKey(map_key, child), "expected " + expected + ", got nothing");
  return node;
}

void YamlReader::expectSequence(const YAML::Node& node, const std::string& key, const std::string& expected) const {
  if (!node.IsDefined() || !node.IsSequence()) fail(node, key, "expected " + expected + ", got " + describe(node));
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsDefined() || !node.IsScalar() || node.Scalar().empty())
    fail(node, key, "expected a name, got " + describe(node));
  return node.Scalar();
}

std::string YamlReader::choice(const YAML::Node& node, const std::string& key,
                               const std::vector<std::string>& choices) const {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : " or ") + c;
  if (node.IsDefined() && node.IsScalar()) {
    for (const auto& c : choices) {
      if (node.Scalar() == c) return c;
    }
  }
  fail(node, key, "expected " + list + ", got " + describe(node));
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (node.IsDefined() && node.IsScalar()) {
    try {
      const double v = node.as<double>();
      if (std::isfinite(v) && std::abs(v) <= kMaxMagnitude) return v;
      if (std::isfinite(v)) {
        fail(node, key,
             "expected a number in [-" + formatNumber(kMaxMagnitude) + ", " + formatNumber(kMaxMagnitude) +
                 "] (every number of a manikin file: mm, degrees, kg, weights), got " + node.Scalar());
      }
    } catch (const YAML::Exception&) {
    }
  }
  fail(node, key, "expected a number, got " + describe(node));
}

double YamlReader::number(const YAML::Node& node, const std::string& key, double lo, double hi, bool lo_open,
                          const std::string& expected) const {
  const double v = number(node, key);
  if (v < lo || (lo_open && v == lo) || v > hi) fail(node, key, "expected " + expected + ", got " + formatNumber(v));
  return v;
}

Eigen::Vector3d YamlReader::vector3(const YAML::Node& node, const std::string& key, const std::string& what) const {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != 3)
    fail(node, key, "expected " + what + ", got " + describe(node));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = number(node[i], indexKey(key, i));
  return v;
}

Eigen::Vector2d YamlReader::vector2(const YAML::Node& node, const std::string& key, const std::string& what) const {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != 2)
    fail(node, key, "expected " + what + ", got " + describe(node));
  return {number(node[0], indexKey(key, 0)), number(node[1], indexKey(key, 1))};
}

}  // namespace narrowgap::manikin_detail
