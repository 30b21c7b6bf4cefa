// Wavefront OBJ: v and f statements; texture, normal and grouping statements ignored.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "mesh_text.h"

namespace narrowgap::mesh_detail {

namespace {

bool ignoredObjStatement(std::string_view word) {
  static const char* kIgnored[] = {"vt",     "vn",     "vp",     "o",          "g",         "s",        "usemtl",
                                   "mtllib", "l",      "p",      "cstype",     "deg",       "bmat",     "step",
                                   "curv",   "curv2",  "surf",   "parm",       "trim",      "hole",     "scrv",
                                   "sp",     "end",    "con",    "mg",         "bevel",     "c_interp", "d_interp",
                                   "lod",    "usemap", "maplib", "shadow_obj", "trace_obj", "ctech",    "stech"};
  for (const char* w : kIgnored) {
    if (word == w) return true;
  }
  return false;
}

RawMesh objMesh(const ReadContext& c) {
  RawMesh out;
  FileBytes bytes(c);
  std::string line;
  std::vector<std::uint32_t> polygon;
  struct Face {
    std::size_t first;  // into `corners`
    std::size_t count;
    int line;
  };
  // Faces may name vertices written after them: indices are checked once all are read.
  std::vector<std::int64_t> corners;
  std::vector<Face> faces;
  std::uint64_t triangles = 0;
  while (bytes.line(&line)) {
    const auto t = tokens(line);
    if (t.empty() || t[0].front() == '#') continue;
    const int n = bytes.lineNumber();
    if (t[0] == "v") {
      double x = 0.0, y = 0.0, z = 0.0;
      if (t.size() < 4 || t.size() > 7 || !parseDouble(t[1], &x) || !parseDouble(t[2], &y) || !parseDouble(t[3], &z)) {
        fail(c, n, "expected v X Y Z, got \"" + line.substr(0, 80) + "\"");
      }
      if (out.vertices_mm.size() >= vertexLimit(c)) {
        fail(c, n,
             "expected at most " + std::to_string(vertexLimit(c)) + " vertices (3 x limits.mesh_triangles), got more");
      }
      addVertex(c, n, x, y, z, &out);
    } else if (t[0] == "f") {
      if (t.size() < 4) continue;  // a point or a line: no triangle
      triangles += t.size() - 3;
      if (triangles > c.limits.triangles) fail(c, n, "expected " + triangleLimitText(c) + ", got more");
      faces.push_back({corners.size(), t.size() - 1, n});
      for (std::size_t k = 1; k < t.size(); ++k) {
        const std::string_view ref = t[k].substr(0, t[k].find('/'));
        std::int64_t index = 0;
        if (!parseInteger(ref, &index) || index == 0) {
          fail(c, n,
               "expected vertex references (1-based, or negative from the last vertex), got \"" + std::string(t[k]) +
                   "\"");
        }
        // Negative: relative to the vertices read so far.
        corners.push_back(index > 0 ? index - 1 : static_cast<std::int64_t>(out.vertices_mm.size()) + index);
        if (corners.back() < 0) {
          fail(c, n,
               "expected a relative vertex reference within the " + std::to_string(out.vertices_mm.size()) +
                   " vertices read so far, got " + std::string(t[k]));
        }
      }
    } else if (!ignoredObjStatement(t[0])) {
      fail(c, n,
           "expected an OBJ statement (v, f, vt, vn, o, g, s, usemtl, mtllib, ...), got \"" +
               std::string(t[0].substr(0, 40)) + "\"");
    }
  }
  const auto count = static_cast<std::int64_t>(out.vertices_mm.size());
  for (const Face& f : faces) {
    polygon.clear();
    for (std::size_t k = 0; k < f.count; ++k) {
      const std::int64_t index = corners[f.first + k];
      if (index >= count) {
        fail(c, f.line,
             "expected vertex indices below " + std::to_string(count) + ", got " + std::to_string(index) +
                 " (reference " + std::to_string(index + 1) + ")");
      }
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    addPolygon(c, f.line, polygon, &out);
  }
  return out;
}

}  // namespace

RawMesh readObj(const ReadContext& c) { return objMesh(c); }

}  // namespace narrowgap::mesh_detail
