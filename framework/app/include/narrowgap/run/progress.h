// Progress of long work (the wrist angle sweep, compare runs) on a stream,
// usually standard error: on a terminal a bar redrawn in place, otherwise a
// plain line at each quarter and at the end, so logs stay short.
#pragma once

#include <mutex>
#include <ostream>
#include <string>

namespace narrowgap {

class ProgressBar {
 public:
  // `out` null: silent. `terminal`: redraw one line with '\r'.
  ProgressBar(std::ostream* out, bool terminal, std::string label);

  // Safe to call from several threads; `done` of `total` steps, `detail` shown after the count.
  void update(int done, int total, const std::string& detail = "");

 private:
  std::ostream* out_;
  bool terminal_;
  std::string label_;
  int last_quarter_ = -1;
  std::size_t last_width_ = 0;
  std::mutex mutex_;
};

}  // namespace narrowgap
