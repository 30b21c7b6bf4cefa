// Typed reads from a SourceNode tree. Every failure throws InputError at the
// node's origin ("file:line", or "--set KEY"), naming the node's dotted key
// and saying what was expected and what was got.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "source_node.h"

namespace narrowgap::study_detail {

[[noreturn]] void fail(const SourceNode& node, const std::string& key, const std::string& message);

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c".
std::string joinKey(const std::string& parent, const std::string& child);

// Shortest text that reads back as the same double ("0.1", "1e-05", "950").
std::string formatNumber(double value);

// A map whose keys must all be among `known` (a null node reads as an empty map).
class MapReader {
 public:
  MapReader(const SourceNode& node, std::string key, std::vector<std::string> known);

  const SourceNode& node() const { return node_; }
  const std::string& key() const { return key_; }
  std::string childKey(const std::string& child) const { return joinKey(key_, child); }

  const SourceNode* find(const std::string& child) const { return node_.find(child); }
  // A missing required key is reported at this map's line (its parent's line).
  const SourceNode& require(const std::string& child, const std::string& expected) const;

 private:
  const SourceNode& node_;
  std::string key_;
};

double readNumber(const SourceNode& node, const std::string& key);
std::int64_t readInteger(const SourceNode& node, const std::string& key);
std::string readString(const SourceNode& node, const std::string& key);
// true or false (YAML's true, True, TRUE, false, False, FALSE).
bool readBool(const SourceNode& node, const std::string& key);
std::string readChoice(const SourceNode& node, const std::string& key, const std::vector<std::string>& choices);
Eigen::Vector3d readVector3(const SourceNode& node, const std::string& key,
                            const std::string& what = "a point [x, y, z]");
Eigen::Vector2d readVector2(const SourceNode& node, const std::string& key, const std::string& what = "a point [x, y]");

// Bounds on a read value; a bound is open (strict) or closed.
struct Bounds {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;
  bool hi_open = false;

  static Bounds atLeast(double v) { return {v, 1e300, false, false}; }
  static Bounds above(double v) { return {v, 1e300, true, false}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }

  bool contains(double v) const;
  std::string describe(const std::string& noun) const;  // "a number > 0", "an integer in [1, 10]"
};

double readNumber(const SourceNode& node, const std::string& key, const Bounds& bounds);
std::int64_t readInteger(const SourceNode& node, const std::string& key, const Bounds& bounds);
Eigen::Vector3d readPositiveVector3(const SourceNode& node, const std::string& key, const std::string& what);

// Values held to a limit of InputLimits (narrowgap/study/limits.h); the
// message names the limit's key and how to raise it.
std::string limitNote(const std::string& limit_key);
std::int64_t readLimitedInteger(const SourceNode& node, const std::string& key, std::int64_t lo, std::int64_t limit,
                                const std::string& limit_key);
// A coordinate in [-extent, extent] mm (limits.extent).
double readCoordinate(const SourceNode& node, const std::string& key, double extent_mm);
// A length in (0, extent] mm, or [0, extent] when `zero_allowed`.
double readLength(const SourceNode& node, const std::string& key, double extent_mm, bool zero_allowed = false);
Eigen::Vector3d readPoint3(const SourceNode& node, const std::string& key, double extent_mm,
                           const std::string& what = "a point [x, y, z]");
Eigen::Vector2d readPoint2(const SourceNode& node, const std::string& key, double extent_mm,
                           const std::string& what = "a point [x, y]");
// Three lengths in (0, extent] mm.
Eigen::Vector3d readSizes3(const SourceNode& node, const std::string& key, double extent_mm, const std::string& what);
// Angles in degrees, in [-kMaxAngleDeg, kMaxAngleDeg].
constexpr double kMaxAngleDeg = 720.0;
double readAngle(const SourceNode& node, const std::string& key);
Eigen::Vector3d readAngles3(const SourceNode& node, const std::string& key, const std::string& what);

// A path written in a file is relative to that file's folder; one given with
// --set, to the study file's folder (as if written in the study). Absolute
// paths are kept. The result is lexically normalised, not made absolute.
std::filesystem::path resolvePath(const SourceNode& node, const std::string& text,
                                  const std::filesystem::path& study_file);

}  // namespace narrowgap::study_detail
