// Errors raised at the edges of the framework.
//
// InputError is bad input from the user (a study, scene, mesh or manikin file,
// a --set override, a plugin option): the command line prints what() and exits
// with status 2 before anything is planned or written. Its message has the
// form "file:line: key: expected ..., got ..." whenever a file and line exist.
#pragma once

#include <stdexcept>
#include <string>

#include "narrowgap/source_location.h"

namespace narrowgap {

class InputError : public std::runtime_error {
 public:
  // file may be empty (input from the command line); line is 1-based, 0 if unknown.
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}

  // At a place of an input file (or the --set override it came from).
  InputError(const SourceLocation& where, std::string key, const std::string& message)
      : InputError(where.file, where.line, std::move(key), message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

  static std::string format(const std::string& file, int line, const std::string& key, const std::string& message) {
    // Built with append: GCC 12 at -O3 warns falsely (-Wrestrict) on chained operator+.
    std::string out;
    if (!file.empty()) {
      out.append(file);
      if (line > 0) out.append(":").append(std::to_string(line));
      out.append(": ");
    }
    if (!key.empty()) out.append(key).append(": ");
    out.append(message);
    return out;
  }

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
};

}  // namespace narrowgap
