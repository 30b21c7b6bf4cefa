// Strict typed reads from a yaml-cpp tree for the manikin file loader. Every
// failure throws InputError "file:line: key: expected ..., got ...": yaml-cpp
// 0.7 reports neither key nor line for a missing key, so presence and types
// are checked here before any conversion.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace narrowgap::manikin_detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  // 1-based line of a node, 0 when it has none.
  static int line(const YAML::Node& node);
  // The key node of `child` in `map`, to report a whole entry at its key's
  // line (a block map or list is marked at its first item); the map if absent.
  static YAML::Node keyOf(const YAML::Node& map, const std::string& child);
  // A short description of what a node holds, for "got ...".
  static std::string describe(const YAML::Node& node);

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const;
  [[noreturn]] void failAtLine(int line, const std::string& key, const std::string& message) const;

  // `node` must be a map whose keys are all in `known`.
  void expectMap(const YAML::Node& node, const std::string& key, const std::vector<std::string>& known) const;
  // A child of a map that must be there; reported at the map's line when missing.
  YAML::Node require(const YAML::Node& map, const std::string& map_key, const std::string& child,
                     const std::string& expected) const;
  void expectSequence(const YAML::Node& node, const std::string& key, const std::string& expected) const;

  std::string string(const YAML::Node& node, const std::string& key) const;
  std::string choice(const YAML::Node& node, const std::string& key, const std::vector<std::string>& choices) const;
  // Every number of a manikin file is within +-kMaxMagnitude (1 km in mm; a
  // coordinate past it is a typo, and its square would lose all precision).
  static constexpr double kMaxMagnitude = 1e6;
  double number(const YAML::Node& node, const std::string& key) const;
  // A number with lo <= v (lo < v when lo_open) and v <= hi.
  double number(const YAML::Node& node, const std::string& key, double lo, double hi, bool lo_open,
                const std::string& expected) const;
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key, const std::string& what) const;
  Eigen::Vector2d vector2(const YAML::Node& node, const std::string& key, const std::string& what) const;

 private:
  std::string file_;
};

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c".
std::string childKey(const std::string& parent, const std::string& child);
std::string indexKey(const std::string& parent, std::size_t index);  // "links[3]"
// Shortest text that reads back close to v (12 significant digits).
std::string formatNumber(double v);

}  // namespace narrowgap::manikin_detail
