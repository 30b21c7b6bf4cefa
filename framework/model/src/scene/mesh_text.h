// Text and byte reading shared by the mesh readers (mesh_readers.h): a file
// read through a bounded buffer with bounded lines, number parsing, and the
// checks every vertex and polygon passes (finite, within the extent, within
// the triangle limit).
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "mesh_readers.h"

namespace narrowgap::mesh_detail {

inline constexpr std::size_t kMaxLineBytes = 1 << 16;         // a text line of any format
inline constexpr std::size_t kMaxHeaderLines = 10'000;        // a PLY header
inline constexpr std::uint64_t kMaxPolygonCorners = 1 << 16;  // one OBJ or PLY face

// "%.6g".
std::string formatNumber(double v);

// InputError naming the file and the line (0 when none).
[[noreturn]] void fail(const ReadContext& c, int line, const std::string& message);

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

// The words of a line, split at blanks.
std::vector<std::string_view> tokens(std::string_view line);
// The whole text as a number ("+" allowed); false otherwise.
bool parseDouble(std::string_view text, double* value);
bool parseInteger(std::string_view text, std::int64_t* value);

// Appends one vertex, scaled, checked finite and within the extent.
void addVertex(const ReadContext& c, int line, double x, double y, double z, RawMesh* out);
// "at most N triangles (limits.mesh_triangles)".
std::string triangleLimitText(const ReadContext& c);
// Vertices a file may hold: three per allowed triangle.
std::uint64_t vertexLimit(const ReadContext& c);
// Appends a polygon's triangles (a fan from its first corner); polygons of
// fewer than three corners (points, lines) add none.
void addPolygon(const ReadContext& c, int line, const std::vector<std::uint32_t>& corners, RawMesh* out);

// Little-endian numbers.
std::uint32_t littleU32(const unsigned char* b);
float littleF32(const unsigned char* b);

}  // namespace narrowgap::mesh_detail
