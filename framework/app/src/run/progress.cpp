#include "narrowgap/run/progress.h"

#include <algorithm>
#include <sstream>

namespace narrowgap {

ProgressBar::ProgressBar(std::ostream* out, bool terminal, std::string label)
    : out_(out), terminal_(terminal), label_(std::move(label)) {}

void ProgressBar::update(int done, int total, const std::string& detail) {
  if (!out_ || total <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done = std::clamp(done, 0, total);
  std::ostringstream line;
  line << label_ << ' ';
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total;
    line << '[' << std::string(filled, '#') << std::string(kWidth - filled, '-') << "] ";
  }
  line << done << '/' << total;
  if (!detail.empty()) line << ' ' << detail;
  std::string text = line.str();
  if (terminal_) {
    const std::size_t width = text.size();
    if (width < last_width_) text += std::string(last_width_ - width, ' ');  // wipe a longer previous line
    last_width_ = width;
    *out_ << '\r' << text << (done == total ? "\n" : "") << std::flush;
    return;
  }
  const int quarter = done * 4 / total;
  if (quarter != last_quarter_) {
    last_quarter_ = quarter;
    *out_ << text << '\n' << std::flush;
  }
}

}  // namespace narrowgap
