// Where an input value was written: a file and a line, or the command-line
// override it came from. Kept structured from the reader to the message that
// prints it (InputError, OptionsError), never flattened into "file:line" and
// parsed back.
#pragma once

#include <ostream>
#include <string>

namespace narrowgap {

struct SourceLocation {
  // The file as named (relative to the current directory, or absolute), or
  // "--set KEY" for a value given on the command line; empty when unknown.
  std::string file;
  int line = 0;  // 1-based; 0 for the file as a whole, or none

  bool empty() const { return file.empty(); }
  // "file:line", "file", or "".
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
  bool operator==(const SourceLocation&) const = default;
};

inline std::ostream& operator<<(std::ostream& out, const SourceLocation& where) { return out << where.str(); }

}  // namespace narrowgap
