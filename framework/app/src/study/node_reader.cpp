#include "node_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "../messages/did_you_mean.h"
#include "narrowgap/error.h"

namespace narrowgap::study_detail {

void fail(const SourceNode& node, const std::string& key, const std::string& message) {
  throw InputError(node.origin.source, node.origin.line, key, message);
}

std::string joinKey(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

std::string formatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

MapReader::MapReader(const SourceNode& node, std::string key, std::vector<std::string> known)
    : node_(node), key_(std::move(key)) {
  if (!node.isMap() && !node.isNull()) {
    fail(node, key_, "expected a map with keys " + detail::joinNames(known) + ", got " + node.describe());
  }
  for (const auto& child : node.children) {
    if (std::find(known.begin(), known.end(), child.key) == known.end()) {
      fail(child, joinKey(key_, child.key), "unknown key" + detail::suggestion(child.key, known));
    }
  }
}

const SourceNode& MapReader::require(const std::string& child, const std::string& expected) const {
  const SourceNode* found = find(child);
  if (found == nullptr) fail(node_, childKey(child), "missing required key; expected " + expected);
  return *found;
}

namespace {

// Plain scalars only: a quoted "5" is a string, not a number.
bool plainText(const SourceNode& node, std::string* text) {
  if (!node.isScalar() || node.quoted) return false;
  *text = node.scalar;
  if (!text->empty() && text->front() == '+') text->erase(0, 1);  // YAML allows +5
  return !text->empty();
}

}  // namespace

double readNumber(const SourceNode& node, const std::string& key) {
  std::string text;
  double value = 0.0;
  if (plainText(node, &text)) {
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(value)) return value;
  }
  fail(node, key, "expected a number, got " + node.describe());
}

std::int64_t readInteger(const SourceNode& node, const std::string& key) {
  std::string text;
  std::int64_t value = 0;
  if (plainText(node, &text)) {
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && ptr == text.data() + text.size()) return value;
    if (ec == std::errc::result_out_of_range) fail(node, key, "expected an integer of at most 18 digits, got " + text);
  }
  fail(node, key, "expected an integer, got " + node.describe());
}

std::string readString(const SourceNode& node, const std::string& key) {
  if (!node.isScalar()) fail(node, key, "expected a string, got " + node.describe());
  return node.scalar;
}

bool readBool(const SourceNode& node, const std::string& key) {
  if (node.isScalar()) {
    const std::string& v = node.scalar;
    if (v == "true" || v == "True" || v == "TRUE") return true;
    if (v == "false" || v == "False" || v == "FALSE") return false;
  }
  fail(node, key, "expected true or false, got " + node.describe());
}

std::string readChoice(const SourceNode& node, const std::string& key, const std::vector<std::string>& choices) {
  if (node.isScalar() && std::find(choices.begin(), choices.end(), node.scalar) != choices.end()) return node.scalar;
  std::string message = "expected one of " + detail::joinNames(choices) + ", got " + node.describe();
  if (node.isScalar()) {
    const std::string match = detail::closestMatch(node.scalar, choices);
    if (!match.empty()) message += "; did you mean " + match + "?";
  }
  fail(node, key, message);
}

namespace {

template <int N>
Eigen::Matrix<double, N, 1> readVector(const SourceNode& node, const std::string& key, const std::string& what) {
  if (!node.isSequence() || node.children.size() != N) fail(node, key, "expected " + what + ", got " + node.describe());
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = readNumber(node.children[i], joinKey(key, std::to_string(i)));
  return v;
}

}  // namespace

Eigen::Vector3d readVector3(const SourceNode& node, const std::string& key, const std::string& what) {
  return readVector<3>(node, key, what);
}

Eigen::Vector2d readVector2(const SourceNode& node, const std::string& key, const std::string& what) {
  return readVector<2>(node, key, what);
}

bool Bounds::contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }

std::string Bounds::describe(const std::string& noun) const {
  const bool has_lo = lo > -1e299;
  const bool has_hi = hi < 1e299;
  if (has_lo && has_hi) {
    return noun + " in " + (lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return noun + (lo_open ? " > " : " >= ") + formatNumber(lo);
  if (has_hi) return noun + (hi_open ? " < " : " <= ") + formatNumber(hi);
  return noun;
}

double readNumber(const SourceNode& node, const std::string& key, const Bounds& bounds) {
  const double value = readNumber(node, key);
  if (!bounds.contains(value)) fail(node, key, "expected " + bounds.describe("a number") + ", got " + node.scalar);
  return value;
}

std::int64_t readInteger(const SourceNode& node, const std::string& key, const Bounds& bounds) {
  const std::int64_t value = readInteger(node, key);
  if (!bounds.contains(static_cast<double>(value))) {
    fail(node, key, "expected " + bounds.describe("an integer") + ", got " + node.scalar);
  }
  return value;
}

Eigen::Vector3d readPositiveVector3(const SourceNode& node, const std::string& key, const std::string& what) {
  const Eigen::Vector3d v = readVector3(node, key, what);
  for (int i = 0; i < 3; ++i) {
    if (!(v[i] > 0.0))
      fail(node.children[i], joinKey(key, std::to_string(i)), "expected " + what + ", got " + node.children[i].scalar);
  }
  return v;
}

std::string limitNote(const std::string& limit_key) {
  return "(the limit limits." + limit_key + "; raise it with limits: {" + limit_key + ": N} or --set limits." +
         limit_key + "=N)";
}

std::int64_t readLimitedInteger(const SourceNode& node, const std::string& key, std::int64_t lo, std::int64_t limit,
                                const std::string& limit_key) {
  const std::int64_t value = readInteger(node, key);
  if (value < lo || value > limit) {
    fail(node, key,
         "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(limit) + "], got " + node.scalar +
             (value > limit ? " " + limitNote(limit_key) : std::string()));
  }
  return value;
}

double readCoordinate(const SourceNode& node, const std::string& key, double extent_mm) {
  const double value = readNumber(node, key);
  if (std::abs(value) > extent_mm) {
    fail(node, key,
         "expected a coordinate in [" + formatNumber(-extent_mm) + ", " + formatNumber(extent_mm) + "] mm, got " +
             node.scalar + " " + limitNote("extent"));
  }
  return value;
}

double readLength(const SourceNode& node, const std::string& key, double extent_mm, bool zero_allowed) {
  const double value = readNumber(node, key);
  if (zero_allowed ? value < 0.0 : !(value > 0.0)) {
    fail(node, key, std::string("expected a number ") + (zero_allowed ? ">= 0" : "> 0") + ", got " + node.scalar);
  }
  if (value > extent_mm) {
    fail(node, key,
         "expected a length of at most " + formatNumber(extent_mm) + " mm, got " + node.scalar + " " +
             limitNote("extent"));
  }
  return value;
}

namespace {

template <int N, typename Read>
Eigen::Matrix<double, N, 1> readEach(const SourceNode& node, const std::string& key, const std::string& what,
                                     const Read& read) {
  if (!node.isSequence() || node.children.size() != N) fail(node, key, "expected " + what + ", got " + node.describe());
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = read(node.children[i], joinKey(key, std::to_string(i)));
  return v;
}

}  // namespace

Eigen::Vector3d readPoint3(const SourceNode& node, const std::string& key, double extent_mm, const std::string& what) {
  return readEach<3>(node, key, what,
                     [&](const SourceNode& n, const std::string& k) { return readCoordinate(n, k, extent_mm); });
}

Eigen::Vector2d readPoint2(const SourceNode& node, const std::string& key, double extent_mm, const std::string& what) {
  return readEach<2>(node, key, what,
                     [&](const SourceNode& n, const std::string& k) { return readCoordinate(n, k, extent_mm); });
}

Eigen::Vector3d readSizes3(const SourceNode& node, const std::string& key, double extent_mm, const std::string& what) {
  return readEach<3>(node, key, what, [&](const SourceNode& n, const std::string& k) {
    const double v = readNumber(n, k);
    if (!(v > 0.0)) fail(n, k, "expected " + what + ", got " + n.scalar);
    return readLength(n, k, extent_mm);
  });
}

double readAngle(const SourceNode& node, const std::string& key) {
  return readNumber(node, key, Bounds::closed(-kMaxAngleDeg, kMaxAngleDeg));
}

Eigen::Vector3d readAngles3(const SourceNode& node, const std::string& key, const std::string& what) {
  return readEach<3>(node, key, what, [](const SourceNode& n, const std::string& k) { return readAngle(n, k); });
}

std::filesystem::path resolvePath(const SourceNode& node, const std::string& text,
                                  const std::filesystem::path& study_file) {
  const std::filesystem::path written(text);
  if (written.is_absolute()) return written.lexically_normal();
  const std::filesystem::path base =
      node.origin.fromOverride() ? study_file.parent_path() : std::filesystem::path(node.origin.source).parent_path();
  return (base / written).lexically_normal();
}

}  // namespace narrowgap::study_detail
