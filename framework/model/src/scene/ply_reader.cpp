// PLY: ASCII, binary little- and big-endian; vertex x, y, z and face vertex_indices, other elements skipped.
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "mesh_text.h"

namespace narrowgap::mesh_detail {

namespace {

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
        fail(c, at,
             "expected format ascii, binary_little_endian or binary_big_endian, got \"" + std::string(t[1]) + "\"");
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
      fail(c, at,
           "expected a PLY header line (format, element, property, comment, end_header), got \"" + line.substr(0, 40) +
               "\"");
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

// The vertex element and which of its properties are x, y and z; refused
// when there is none, a coordinate is missing or it has too many vertices.
const PlyElement& vertexElement(const ReadContext& c, const PlyHeader& h, std::array<int, 3>& xyz) {
  const PlyElement* vertex = nullptr;
  for (const auto& e : h.elements) {
    if (e.name == "vertex" && vertex == nullptr) vertex = &e;
  }
  if (vertex == nullptr) fail(c, 0, "expected a PLY vertex element, got none");
  xyz = {-1, -1, -1};
  for (std::size_t i = 0; i < vertex->properties.size(); ++i) {
    const auto& p = vertex->properties[i];
    for (int k = 0; k < 3; ++k) {
      if (!p.list && p.name == std::string(1, static_cast<char>('x' + k))) xyz[k] = static_cast<int>(i);
    }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
    fail(c, vertex->line,
         "expected vertex properties x, y and z, got " + std::string(xyz[0] < 0   ? "no x"
                                                                     : xyz[1] < 0 ? "no y"
                                                                                  : "no z"));
  }
  if (vertex->count > vertexLimit(c)) {
    fail(c, vertex->line,
         "expected at most " + std::to_string(vertexLimit(c)) + " vertices (3 x limits.mesh_triangles), got " +
             std::to_string(vertex->count));
  }
  return *vertex;
}

// Every count against the bytes left after the header: a count the file
// cannot hold is refused before anything is reserved for it.
void checkCounts(const ReadContext& c, const PlyHeader& h, const FileBytes& bytes) {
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
}

// One list property's values; a face's vertex indices land in `polygon`.
void readList(const ReadContext& c, PlyValues& values, const PlyProperty& prop, bool indices,
              std::uint64_t vertex_count, const std::string& what, std::vector<std::uint32_t>& polygon) {
  const double n = values.next(prop.count_type, what);
  if (!(n >= 0.0) || n > static_cast<double>(kMaxPolygonCorners) || n != std::floor(n)) {
    fail(c, values.line(),
         "expected a list length in [0, " + std::to_string(kMaxPolygonCorners) + "] in " + what + ", got " +
             formatNumber(n));
  }
  for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(n); ++j) {
    const double v = values.next(prop.type, what);
    if (!indices) continue;
    if (!(v >= 0.0) || v >= static_cast<double>(vertex_count) || v != std::floor(v)) {
      fail(
          c, values.line(),
          "expected vertex indices below " + std::to_string(vertex_count) + ", got " + formatNumber(v) + " in " + what);
    }
    polygon.push_back(static_cast<std::uint32_t>(v));
  }
}

// Every instance of element `e`: the vertex element's x, y, z become
// vertices, the face element's index lists polygons; the rest is read past.
void readElement(const ReadContext& c, PlyValues& values, const PlyElement& e, const PlyElement& vertex,
                 const std::array<int, 3>& xyz, RawMesh& out) {
  const bool is_vertex = &e == &vertex;
  const bool is_face = e.name == "face";
  std::vector<std::uint32_t> polygon;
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
      const bool indices = is_face && (prop.name == "vertex_indices" || prop.name == "vertex_index");
      readList(c, values, prop, indices, vertex.count, what, polygon);
    }
    if (is_vertex) addVertex(c, line, p[0], p[1], p[2], &out);
    if (is_face) addPolygon(c, line, polygon, &out);
  }
}

RawMesh plyMesh(const ReadContext& c) {
  FileBytes bytes(c);
  const PlyHeader h = readPlyHeader(c, bytes);
  std::array<int, 3> xyz{};
  const PlyElement& vertex = vertexElement(c, h, xyz);
  checkCounts(c, h, bytes);

  RawMesh out;
  out.vertices_mm.reserve(vertex.count);
  PlyValues values(c, bytes, h.format);
  for (const auto& e : h.elements) {
    if (e.properties.empty()) continue;  // nothing to read, whatever the count
    readElement(c, values, e, vertex, xyz, out);
  }
  return out;
}

}  // namespace

RawMesh readPly(const ReadContext& c) { return plyMesh(c); }

}  // namespace narrowgap::mesh_detail
