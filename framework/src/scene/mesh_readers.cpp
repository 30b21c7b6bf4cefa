#include "mesh_readers.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string_view>

#include "narrowgap/error.h"

namespace narrowgap::mesh_detail {

namespace {

constexpr std::size_t kMaxLineBytes = 1 << 16;    // a text line of any format
constexpr std::size_t kMaxHeaderLines = 10'000;   // a PLY header
constexpr std::uint64_t kMaxPolygonCorners = 1 << 16;  // one OBJ or PLY face

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

[[noreturn]] void fail(const ReadContext& c, int line, const std::string& message) {
  throw InputError(c.name, line, "", message);
}

// The file through a bounded buffer, with the offset read so far.
class FileBytes {
 public:
  explicit FileBytes(const ReadContext& c) : c_(c), in_(c.file, std::ios::binary), buffer_(1 << 20) {
    if (!in_) fail(c_, 0, "expected a readable mesh file, got one that cannot be opened");
  }

  std::uint64_t offset() const { return offset_; }
  std::uint64_t remaining() const { return offset_ < c_.size ? c_.size - offset_ : 0; }

  bool get(char* ch) {
    if (pos_ == end_ && !fill()) return false;
    *ch = buffer_[pos_++];
    ++offset_;
    return true;
  }

  // Exactly n bytes, or "expected ..., got the end of the file inside WHAT".
  void read(void* dst, std::size_t n, const std::string& what) {
    auto* out = static_cast<char*>(dst);
    while (n > 0) {
      if (pos_ == end_ && !fill()) {
        fail(c_, 0, "expected " + what + ", got the end of the file (at byte " + std::to_string(offset_) + ")");
      }
      const std::size_t take = std::min(n, end_ - pos_);
      std::memcpy(out, buffer_.data() + pos_, take);
      pos_ += take;
      offset_ += take;
      out += take;
      n -= take;
    }
  }

  // The next line without its end (\n, \r\n); false at the end of the file.
  bool line(std::string* out) {
    out->clear();
    ++line_;
    char ch = 0;
    bool any = false;
    while (get(&ch)) {
      any = true;
      if (ch == '\n') break;
      if (out->size() >= kMaxLineBytes) {
        fail(c_, line_, "expected lines of at most " + std::to_string(kMaxLineBytes) + " bytes, got a longer one");
      }
      out->push_back(ch);
    }
    if (!out->empty() && out->back() == '\r') out->pop_back();
    return any;
  }
  int lineNumber() const { return line_; }

 private:
  bool fill() {
    if (in_.bad() || in_.eof()) return false;
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    pos_ = 0;
    end_ = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) fail(c_, 0, "expected a readable mesh file, got a read error");
    return end_ > 0;
  }

  const ReadContext& c_;
  std::ifstream in_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t offset_ = 0;
  int line_ = 0;
};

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

// Vertices a file may hold: three per allowed triangle.
std::uint64_t vertexLimit(const ReadContext& c) { return 3 * c.limits.triangles; }

// Appends a polygon's triangles (a fan from its first corner); polygons of
// fewer than three corners (points, lines) add none.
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

// ---------------------------------------------------------------- STL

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

// ---------------------------------------------------------------- PLY

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool plyType(std::string_view name, PlyType* type) {
  static const std::pair<const char*, PlyType> kTypes[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [text, t] : kTypes) {
    if (name == text) {
      *type = t;
      return true;
    }
  }
  return false;
}

int plySize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

bool plyInteger(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::kUint8;
  PlyType type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int line = 0;
};

enum class PlyFormat { kAscii, kLittle, kBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
};

PlyHeader readPlyHeader(const ReadContext& c, FileBytes& bytes) {
  PlyHeader h;
  std::string line;
  if (!bytes.line(&line) || line != "ply") {
    fail(c, 1, "expected a PLY file starting with the line \"ply\", got \"" + line.substr(0, 40) + "\"");
  }
  bool format_seen = false;
  for (std::size_t n = 1;; ++n) {
    if (n > kMaxHeaderLines) {
      fail(c, bytes.lineNumber(), "expected end_header within " + std::to_string(kMaxHeaderLines) + " lines, got none");
    }
    if (!bytes.line(&line)) {
      fail(c, bytes.lineNumber(), "expected end_header to end the PLY header, got the end of the file");
    }
    const auto t = tokens(line);
    const int at = bytes.lineNumber();
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0") fail(c, at, "expected format FORMAT 1.0, got \"" + line + "\"");
      if (t[1] == "ascii") {
        h.format = PlyFormat::kAscii;
      } else if (t[1] == "binary_little_endian") {
        h.format = PlyFormat::kLittle;
      } else if (t[1] == "binary_big_endian") {
        h.format = PlyFormat::kBig;
      } else {
        fail(c, at, "expected format ascii, binary_little_endian or binary_big_endian, got \"" + std::string(t[1]) +
                        "\"");
      }
      format_seen = true;
    } else if (t[0] == "element") {
      std::int64_t count = 0;
      if (t.size() != 3 || !parseInteger(t[2], &count) || count < 0) {
        fail(c, at, "expected element NAME COUNT, got \"" + line + "\"");
      }
      h.elements.push_back({std::string(t[1]), static_cast<std::uint64_t>(count), {}, at});
    } else if (t[0] == "property") {
      if (h.elements.empty()) fail(c, at, "expected a property after an element, got one before any");
      PlyProperty p;
      bool ok = false;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        p.name = t[4];
        ok = plyType(t[2], &p.count_type) && plyType(t[3], &p.type) && plyInteger(p.count_type);
      } else if (t.size() == 3) {
        p.name = t[2];
        ok = plyType(t[1], &p.type);
      }
      if (!ok) fail(c, at, "expected property TYPE NAME or property list COUNT_TYPE TYPE NAME, got \"" + line + "\"");
      h.elements.back().properties.push_back(p);
    } else {
      fail(c, at, "expected a PLY header line (format, element, property, comment, end_header), got \"" +
                      line.substr(0, 40) + "\"");
    }
  }
  if (!format_seen) fail(c, bytes.lineNumber(), "expected a format line in the PLY header, got none");
  return h;
}

// Values of a PLY body, ASCII tokens or binary numbers.
class PlyValues {
 public:
  PlyValues(const ReadContext& c, FileBytes& bytes, PlyFormat format) : c_(c), bytes_(bytes), format_(format) {}

  double next(PlyType type, const std::string& what) {
    if (format_ == PlyFormat::kAscii) return nextToken(what);
    unsigned char b[8];
    const int n = plySize(type);
    bytes_.read(b, static_cast<std::size_t>(n), what);
    if (format_ == PlyFormat::kBig) std::reverse(b, b + n);
    switch (type) {
      case PlyType::kInt8:
        return static_cast<std::int8_t>(b[0]);
      case PlyType::kUint8:
        return b[0];
      case PlyType::kInt16:
        return static_cast<std::int16_t>(b[0] | b[1] << 8);
      case PlyType::kUint16:
        return static_cast<std::uint16_t>(b[0] | b[1] << 8);
      case PlyType::kInt32:
        return static_cast<std::int32_t>(littleU32(b));
      case PlyType::kUint32:
        return littleU32(b);
      case PlyType::kFloat32:
        return littleF32(b);
      case PlyType::kFloat64: {
        double d = 0.0;
        std::memcpy(&d, b, 8);  // the host is little-endian (x86-64, arm64)
        return d;
      }
    }
    return 0.0;
  }

  int line() const { return format_ == PlyFormat::kAscii ? bytes_.lineNumber() : 0; }

 private:
  double nextToken(const std::string& what) {
    while (index_ >= tokens_.size()) {
      if (!bytes_.line(&line_)) fail(c_, bytes_.lineNumber(), "expected " + what + ", got the end of the file");
      tokens_ = tokens(line_);
      index_ = 0;
    }
    double v = 0.0;
    if (!parseDouble(tokens_[index_], &v)) {
      fail(c_, bytes_.lineNumber(), "expected a number for " + what + ", got \"" + std::string(tokens_[index_]) + "\"");
    }
    ++index_;
    return v;
  }

  const ReadContext& c_;
  FileBytes& bytes_;
  PlyFormat format_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  std::size_t index_ = 0;
};

// The least bytes one element takes in the body: binary, its fixed
// properties and list counts; ASCII, a digit and a separator per property.
std::uint64_t minElementBytes(const PlyElement& e, PlyFormat format) {
  std::uint64_t bytes = 0;
  for (const auto& p : e.properties) {
    bytes += format == PlyFormat::kAscii ? 2 : static_cast<std::uint64_t>(plySize(p.list ? p.count_type : p.type));
  }
  return bytes;
}

RawMesh plyMesh(const ReadContext& c) {
  FileBytes bytes(c);
  const PlyHeader h = readPlyHeader(c, bytes);

  const PlyElement* vertex = nullptr;
  for (const auto& e : h.elements) {
    if (e.name == "vertex" && vertex == nullptr) vertex = &e;
  }
  if (vertex == nullptr) fail(c, 0, "expected a PLY vertex element, got none");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < vertex->properties.size(); ++i) {
    const auto& p = vertex->properties[i];
    for (int k = 0; k < 3; ++k) {
      if (!p.list && p.name == std::string(1, static_cast<char>('x' + k))) xyz[k] = static_cast<int>(i);
    }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
    fail(c, vertex->line, "expected vertex properties x, y and z, got " + std::string(xyz[0] < 0 ? "no x" : xyz[1] < 0 ? "no y" : "no z"));
  }
  if (vertex->count > vertexLimit(c)) {
    fail(c, vertex->line,
         "expected at most " + std::to_string(vertexLimit(c)) + " vertices (3 x limits.mesh_triangles), got " +
             std::to_string(vertex->count));
  }
  // Every count against the bytes left after the header.
  std::uint64_t least = 0;
  for (const auto& e : h.elements) {
    const std::uint64_t per = minElementBytes(e, h.format);
    if (per == 0) continue;
    const std::uint64_t left = bytes.remaining() >= least ? bytes.remaining() - least : 0;
    if (e.count > (left + 1) / per) {
      fail(c, e.line,
           "expected a count the file can hold (" + std::to_string(left) + " bytes left for " + e.name +
               " elements of at least " + std::to_string(per) + " bytes), got " + e.name + " " +
               std::to_string(e.count));
    }
    least += e.count * per;
  }

  RawMesh out;
  out.vertices_mm.reserve(vertex->count);
  PlyValues values(c, bytes, h.format);
  std::vector<std::uint32_t> polygon;
  for (const auto& e : h.elements) {
    if (e.properties.empty()) continue;  // nothing to read, whatever the count
    const bool is_vertex = &e == vertex;
    const bool is_face = e.name == "face";
    for (std::uint64_t i = 0; i < e.count; ++i) {
      double p[3] = {0.0, 0.0, 0.0};
      polygon.clear();
      const int line = values.line() + 1;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        const std::string what = e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
        if (!prop.list) {
          const double v = values.next(prop.type, what);
          for (int a = 0; a < 3; ++a) {
            if (is_vertex && static_cast<int>(k) == xyz[a]) p[a] = v;
          }
          continue;
        }
        const double n = values.next(prop.count_type, what);
        if (!(n >= 0.0) || n > static_cast<double>(kMaxPolygonCorners) || n != std::floor(n)) {
          fail(c, values.line(),
               "expected a list length in [0, " + std::to_string(kMaxPolygonCorners) + "] in " + what + ", got " +
                   formatNumber(n));
        }
        const bool indices = is_face && (prop.name == "vertex_indices" || prop.name == "vertex_index");
        for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(n); ++j) {
          const double v = values.next(prop.type, what);
          if (!indices) continue;
          if (!(v >= 0.0) || v >= static_cast<double>(vertex->count) || v != std::floor(v)) {
            fail(c, values.line(),
                 "expected vertex indices below " + std::to_string(vertex->count) + ", got " + formatNumber(v) +
                     " in " + what);
          }
          polygon.push_back(static_cast<std::uint32_t>(v));
        }
      }
      if (is_vertex) addVertex(c, line, p[0], p[1], p[2], &out);
      if (is_face) addPolygon(c, line, polygon, &out);
    }
  }
  return out;
}

// ---------------------------------------------------------------- OBJ

bool ignoredObjStatement(std::string_view word) {
  static const char* kIgnored[] = {"vt",      "vn",    "vp",      "o",        "g",         "s",         "usemtl",
                                   "mtllib",  "l",     "p",       "cstype",   "deg",       "bmat",      "step",
                                   "curv",    "curv2", "surf",    "parm",     "trim",      "hole",      "scrv",
                                   "sp",      "end",   "con",     "mg",       "bevel",     "c_interp",  "d_interp",
                                   "lod",     "usemap", "maplib", "shadow_obj", "trace_obj", "ctech",   "stech"};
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
      if (t.size() < 4 || t.size() > 7 || !parseDouble(t[1], &x) || !parseDouble(t[2], &y) ||
          !parseDouble(t[3], &z)) {
        fail(c, n, "expected v X Y Z, got \"" + line.substr(0, 80) + "\"");
      }
      if (out.vertices_mm.size() >= vertexLimit(c)) {
        fail(c, n, "expected at most " + std::to_string(vertexLimit(c)) + " vertices (3 x limits.mesh_triangles), got more");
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
          fail(c, n, "expected vertex references (1-based, or negative from the last vertex), got \"" +
                         std::string(t[k]) + "\"");
        }
        // Negative: relative to the vertices read so far.
        corners.push_back(index > 0 ? index - 1 : static_cast<std::int64_t>(out.vertices_mm.size()) + index);
        if (corners.back() < 0) {
          fail(c, n, "expected a relative vertex reference within the " + std::to_string(out.vertices_mm.size()) +
                         " vertices read so far, got " + std::string(t[k]));
        }
      }
    } else if (!ignoredObjStatement(t[0])) {
      fail(c, n, "expected an OBJ statement (v, f, vt, vn, o, g, s, usemtl, mtllib, ...), got \"" +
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

RawMesh readStl(const ReadContext& c) {
  // Binary when the size matches the header's count (some binary headers
  // start with "solid" too); ASCII when it starts with "solid"; otherwise a
  // binary file whose count lies.
  std::ifstream in(c.file, std::ios::binary);
  std::array<unsigned char, 84> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  std::string_view start(reinterpret_cast<const char*>(head.data()), got);
  while (!start.empty() && (start.front() == ' ' || start.front() == '\t' || start.front() == '\r' ||
                            start.front() == '\n')) {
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

RawMesh readPly(const ReadContext& c) { return plyMesh(c); }

RawMesh readObj(const ReadContext& c) { return objMesh(c); }

}  // namespace narrowgap::mesh_detail
