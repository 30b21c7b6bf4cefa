// STL, ASCII and binary.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string_view>

#include "mesh_text.h"

namespace narrowgap::mesh_detail {

namespace {

RawMesh readBinaryStl(const ReadContext& c, std::uint64_t count) {
  RawMesh out;
  if (count > c.limits.triangles) {
    fail(c, 0, "expected " + triangleLimitText(c) + ", got a binary STL of " + std::to_string(count));
  }
  out.vertices_mm.reserve(3 * count);
  out.corners.reserve(3 * count);
  FileBytes bytes(c);
  unsigned char header[84];
  bytes.read(header, sizeof(header), "the 84-byte binary STL header");
  unsigned char facet[50];
  for (std::uint64_t t = 0; t < count; ++t) {
    bytes.read(facet, sizeof(facet), "facet " + std::to_string(t) + " of " + std::to_string(count));
    for (int k = 0; k < 3; ++k) {
      const unsigned char* v = facet + 12 + 12 * k;
      const auto index = static_cast<std::uint32_t>(out.vertices_mm.size());
      addVertex(c, 0, littleF32(v), littleF32(v + 4), littleF32(v + 8), &out);
      out.corners.push_back(index);
    }
  }
  return out;
}

RawMesh readAsciiStl(const ReadContext& c) {
  RawMesh out;
  FileBytes bytes(c);
  std::string line;
  std::vector<std::uint32_t> loop;
  bool in_loop = false;
  int loop_line = 0;
  while (bytes.line(&line)) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    const std::string_view word = t[0];
    const int n = bytes.lineNumber();
    if (word == "vertex") {
      double x = 0.0, y = 0.0, z = 0.0;
      if (t.size() != 4 || !parseDouble(t[1], &x) || !parseDouble(t[2], &y) || !parseDouble(t[3], &z)) {
        fail(c, n, "expected vertex X Y Z, got \"" + line + "\"");
      }
      if (!in_loop) fail(c, n, "expected vertex inside outer loop ... endloop, got one outside");
      if (out.vertices_mm.size() >= vertexLimit(c)) fail(c, n, "expected " + triangleLimitText(c) + ", got more");
      loop.push_back(static_cast<std::uint32_t>(out.vertices_mm.size()));
      addVertex(c, n, x, y, z, &out);
    } else if (word == "outer") {
      if (in_loop) fail(c, n, "expected endloop before another outer loop, got \"" + line + "\"");
      in_loop = true;
      loop_line = n;
      loop.clear();
    } else if (word == "endloop") {
      if (!in_loop) fail(c, n, "expected endloop after outer loop, got one without");
      if (loop.size() < 3) {
        fail(c, n, "expected at least 3 vertices in a facet, got " + std::to_string(loop.size()));
      }
      addPolygon(c, n, loop, &out);
      in_loop = false;
    } else if (word == "solid" || word == "endsolid" || word == "facet" || word == "endfacet") {
      if (in_loop) fail(c, n, "expected endloop, got \"" + line + "\"");
    } else {
      fail(c, n,
           "expected an ASCII STL keyword (solid, facet, outer loop, vertex, endloop, endfacet, endsolid), got \"" +
               std::string(word) + "\"");
    }
  }
  if (in_loop) fail(c, loop_line, "expected endloop for this outer loop, got the end of the file");
  return out;
}

}  // namespace

RawMesh readStl(const ReadContext& c) {
  // Binary when the size matches the header's count (some binary headers
  // start with "solid" too); ASCII when it starts with "solid"; otherwise a
  // binary file whose count lies.
  std::ifstream in(c.file, std::ios::binary);
  std::array<unsigned char, 84> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  std::string_view start(reinterpret_cast<const char*>(head.data()), got);
  while (!start.empty() &&
         (start.front() == ' ' || start.front() == '\t' || start.front() == '\r' || start.front() == '\n')) {
    start.remove_prefix(1);
  }
  const bool solid = start.substr(0, 5) == "solid";
  if (got == head.size()) {
    const std::uint64_t count = littleU32(head.data() + 80);
    const std::uint64_t expected = 84 + 50 * count;
    if (c.size == expected || (!solid && c.size > expected)) return readBinaryStl(c, count);
    if (!solid) {
      fail(c, 0,
           "expected a binary STL of 84 + 50 x " + std::to_string(count) + " = " + std::to_string(expected) +
               " bytes (its header says " + std::to_string(count) + " triangles), got " + std::to_string(c.size) +
               " bytes");
    }
  } else if (!solid) {
    fail(c, 0,
         "expected an STL mesh (ASCII starting with \"solid\", or binary of at least 84 bytes), got " +
             std::to_string(c.size) + " bytes of neither");
  }
  return readAsciiStl(c);
}

}  // namespace narrowgap::mesh_detail
