#include "benchmark_log.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

namespace narrowgap {
namespace {

// The values of the run property "status ENUM", in this order.
constexpr std::array<const char*, 3> kStatuses = {"success", "no_plan", "error"};

// One line of text: OMPL's parser reads names and values up to the end of the
// line, and run values up to "; ".
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  std::replace(text.begin(), text.end(), ';', ',');
  return text;
}

// A planner or experiment name: no white space.
std::string word(std::string text) {
  text = oneLine(std::move(text));
  std::replace(text.begin(), text.end(), ' ', '_');
  std::replace(text.begin(), text.end(), '\t', '_');
  return text.empty() ? "NO_NAME" : text;
}

std::string real(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string real(const std::optional<double>& v) { return v ? real(*v) : std::string(); }

int statusIndex(const std::string& status) {
  const auto it = std::find(kStatuses.begin(), kStatuses.end(), status);
  return it == kStatuses.end() ? static_cast<int>(kStatuses.size()) - 1 : static_cast<int>(it - kStatuses.begin());
}

// A multi-line block: the text, with no line equal to the block's end mark.
void block(std::ostream& out, const std::string& text) {
  out << "<<<|\n";
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) out << (line == "|>>>" ? " |>>>" : line) << "\n";
  out << "|>>>\n";
}

}  // namespace

std::string hostName() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "UNKNOWN";
  return word(name.data());
}

std::string cpuDescription() {
  std::ifstream in("/proc/cpuinfo");
  std::string model;
  for (std::string line; model.empty() && std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto value = line.find_first_not_of(" \t", line.find(':') + 1);
      if (line.find(':') != std::string::npos && value != std::string::npos) model = line.substr(value);
    }
  }
  std::ostringstream s;
  s << (model.empty() ? "unknown CPU" : model) << "\n" << std::thread::hardware_concurrency() << " hardware threads";
  return s.str();
}

void writeOmplBenchmarkLog(std::ostream& out, const BenchmarkExperiment& experiment,
                           const std::vector<std::string>& stacks, const std::vector<StackRun>& runs) {
  out << "narrowgap version " << NARROWGAP_VERSION << "\n";
  out << "Experiment " << word(experiment.name) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << (experiment.host.empty() ? hostName() : word(experiment.host)) << "\n";
  out << "Starting at " << word(experiment.start_time) << "\n";
  block(out, experiment.setup);
  block(out, cpuDescription());
  out << experiment.seed << " is the random seed\n";
  out << "0 seconds per run\n";  // no time limit
  out << "0 MB per run\n";       // no memory limit
  out << experiment.runs_per_stack << " runs per planner\n";
  out << real(experiment.total_time_s) << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (const char* s : kStatuses) out << "|" << s;
  out << "\n";
  out << stacks.size() << " planners\n";

  static constexpr std::array<const char*, 7> kProperties = {
      "time REAL",           "solved BOOLEAN",    "status ENUM", "seed INTEGER", "insertion depth REAL",
      "goal clearance REAL", "min clearance REAL"};
  for (const std::string& stack : stacks) {
    std::vector<const StackRun*> mine;
    for (const StackRun& r : runs) {
      if (r.stack == stack) mine.push_back(&r);
    }
    const auto slash = stack.find('/');
    const auto second = slash == std::string::npos ? slash : stack.find('/', slash + 1);
    out << word(stack) << "\n";
    if (second == std::string::npos) {
      out << "0 common properties\n";
    } else {
      out << "3 common properties\n"
          << "collision plugin STRING = " << oneLine(stack.substr(0, slash)) << "\n"
          << "ik plugin STRING = " << oneLine(stack.substr(slash + 1, second - slash - 1)) << "\n"
          << "planner plugin STRING = " << oneLine(stack.substr(second + 1)) << "\n";
    }
    out << kProperties.size() << " properties for each run\n";
    for (const char* p : kProperties) out << p << "\n";
    out << mine.size() << " runs\n";
    for (const StackRun* r : mine) {
      out << real(r->time_s) << "; " << (r->status == "success" ? 1 : 0) << "; " << statusIndex(r->status) << "; "
          << r->seed << "; " << real(r->depth_mm) << "; " << real(r->goal_clearance_mm) << "; "
          << real(r->min_clearance_mm) << "; \n";
    }
    out << ".\n";
  }
}

}  // namespace narrowgap
