// OMPL's console output, routed: while a MessageCapture lives on a thread, the
// warnings and errors OMPL prints on that thread are kept for the plan's
// message instead. Informational output is dropped (OMPL's log level is set to
// warnings, process-wide, the first time a capture is made).
#pragma once

#include <string>
#include <vector>

namespace narrowgap::planner_ompl {

class MessageCapture {
 public:
  MessageCapture();
  ~MessageCapture();
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  const std::vector<std::string>& messages() const { return messages_; }
  // The messages joined by "; ", at most max_chars long.
  std::string summary(std::size_t max_chars = 400) const;

 private:
  std::vector<std::string> messages_;
  std::vector<std::string>* previous_;
};

}  // namespace narrowgap::planner_ompl
