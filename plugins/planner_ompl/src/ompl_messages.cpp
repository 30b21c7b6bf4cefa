#include "ompl_messages.h"

#include <ompl/util/Console.h>

#include <mutex>

namespace narrowgap::planner_ompl {
namespace {

thread_local std::vector<std::string>* t_sink = nullptr;

class RoutingHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (t_sink != nullptr && level >= ompl::msg::LOG_WARN) t_sink->push_back(text);
  }
};

void installHandlerOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    static RoutingHandler handler;  // lives as long as the process: the plugin is never unloaded
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

}  // namespace

MessageCapture::MessageCapture() : previous_(t_sink) {
  installHandlerOnce();
  t_sink = &messages_;
}

MessageCapture::~MessageCapture() { t_sink = previous_; }

std::string MessageCapture::summary(std::size_t max_chars) const {
  std::string out;
  for (const auto& m : messages_) {
    if (!out.empty()) out += "; ";
    out += m;
    if (out.size() > max_chars) {
      out.resize(max_chars);
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace narrowgap::planner_ompl
