#include "mesh_text.h"

#include <charconv>
#include <cstdio>

#include "narrowgap/error.h"

namespace narrowgap::mesh_detail {

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

[[noreturn]] void fail(const ReadContext& c, int line, const std::string& message) {
  throw InputError(c.name, line, "", message);
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f')) ++i;
    const std::size_t start = i;
    while (i < line.size() && !(line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f')) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool parseDouble(std::string_view text, double* value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool parseInteger(std::string_view text, std::int64_t* value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// Appends one vertex, scaled, checked finite and within the extent.
void addVertex(const ReadContext& c, int line, double x, double y, double z, RawMesh* out) {
  const Eigen::Vector3d p(c.scale * x, c.scale * y, c.scale * z);
  const std::size_t index = out->vertices_mm.size();
  if (!p.allFinite()) {
    fail(c, line,
         "expected finite vertex coordinates, got [" + formatNumber(x) + ", " + formatNumber(y) + ", " +
             formatNumber(z) + "] at vertex " + std::to_string(index));
  }
  if (p.cwiseAbs().maxCoeff() > c.limits.extent_mm) {
    fail(c, line,
         "expected vertex coordinates (times the scale) in [" + formatNumber(-c.limits.extent_mm) + ", " +
             formatNumber(c.limits.extent_mm) + "] mm (limits.extent), got [" + formatNumber(p.x()) + ", " +
             formatNumber(p.y()) + ", " + formatNumber(p.z()) + "] at vertex " + std::to_string(index));
  }
  out->vertices_mm.push_back(p);
}

std::string triangleLimitText(const ReadContext& c) {
  return "at most " + std::to_string(c.limits.triangles) + " triangles (limits.mesh_triangles)";
}

std::uint64_t vertexLimit(const ReadContext& c) { return 3 * c.limits.triangles; }

void addPolygon(const ReadContext& c, int line, const std::vector<std::uint32_t>& corners, RawMesh* out) {
  if (corners.size() < 3) return;
  const std::uint64_t triangles = out->corners.size() / 3 + (corners.size() - 2);
  if (triangles > c.limits.triangles) fail(c, line, "expected " + triangleLimitText(c) + ", got more");
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
    out->corners.push_back(corners[0]);
    out->corners.push_back(corners[k]);
    out->corners.push_back(corners[k + 1]);
  }
}

std::uint32_t littleU32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float littleF32(const unsigned char* b) {
  const std::uint32_t bits = littleU32(b);
  float f = 0.0f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace narrowgap::mesh_detail
