// `compare`'s OMPL benchmark log, read back by a parser of OMPL's log grammar
// (OMPL's doc/markdown/benchmark.md, "The benchmark logfile format"): the
// structure, counts and types a reader such as ompl_benchmark_statistics.py
// relies on, and the values of each run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include "benchmark_log.h"

namespace narrowgap {
namespace {

using ::testing::ElementsAre;

struct ParsedPlanner {
  std::string name;
  std::vector<std::string> common;
  std::vector<std::string> properties;         // "time REAL", ...
  std::vector<std::vector<std::string>> runs;  // one value per property; "" when missing
};

struct ParsedLog {
  std::string version_line, experiment, host, date;
  std::vector<std::string> setup, cpu;
  long seed = -1, runs_per_planner = -1;
  double time_limit = -1, memory_limit = -1, total_time = -1;
  std::vector<std::string> enums;
  std::vector<ParsedPlanner> planners;
};

// A strict reader: any line that does not follow the grammar fails the test.
class LogReader {
 public:
  explicit LogReader(const std::string& text) : in_(text) {}

  std::string line() {
    std::string l;
    if (!std::getline(in_, l)) ADD_FAILURE() << "the log ends early";
    return l;
  }
  // "<count><suffix>", e.g. "3 planners".
  long count(const std::string& suffix) {
    const std::string l = line();
    std::smatch m;
    if (!std::regex_match(l, m, std::regex("([0-9]+)" + suffix))) {
      ADD_FAILURE() << "expected '<n>" << suffix << "', got '" << l << "'";
      return 0;
    }
    return std::stol(m[1]);
  }
  double real(const std::string& suffix) {
    const std::string l = line();
    std::smatch m;
    if (!std::regex_match(l, m, std::regex("([-+0-9.eE]+|inf|nan)" + suffix))) {
      ADD_FAILURE() << "expected '<x>" << suffix << "', got '" << l << "'";
      return 0;
    }
    return std::stod(m[1]);
  }
  std::string after(const std::string& prefix) {
    const std::string l = line();
    if (l.rfind(prefix, 0) != 0) ADD_FAILURE() << "expected '" << prefix << "...', got '" << l << "'";
    return l.substr(std::min(prefix.size(), l.size()));
  }
  std::vector<std::string> block() {
    EXPECT_EQ(line(), "<<<|");
    std::vector<std::string> lines;
    for (std::string l = line(); l != "|>>>" && in_; l = line()) lines.push_back(l);
    return lines;
  }
  bool atEnd() {
    in_ >> std::ws;
    return in_.peek() == std::char_traits<char>::eof();
  }

 private:
  std::istringstream in_;
};

ParsedLog parse(const std::string& text) {
  LogReader r(text);
  ParsedLog log;
  log.version_line = r.line();
  log.experiment = r.after("Experiment ");
  for (long i = r.count(" experiment properties"); i > 0; --i) r.line();
  log.host = r.after("Running on ");
  log.date = r.after("Starting at ");
  log.setup = r.block();
  log.cpu = r.block();
  log.seed = r.count(" is the random seed");
  log.time_limit = r.real(" seconds per run");
  log.memory_limit = r.real(" MB per run");
  log.runs_per_planner = r.count(" runs per planner");
  log.total_time = r.real(" seconds spent to collect the data");
  for (long i = r.count(" enum type"); i > 0; --i) log.enums.push_back(r.line());
  for (long p = r.count(" planners"); p > 0; --p) {
    ParsedPlanner planner;
    planner.name = r.line();
    EXPECT_TRUE(std::regex_match(planner.name, std::regex("\\S+")))
        << "planner name with white space: " << planner.name;
    for (long i = r.count(" common properties"); i > 0; --i) {
      planner.common.push_back(r.line());
      EXPECT_TRUE(std::regex_match(planner.common.back(), std::regex(".+ = .*"))) << planner.common.back();
    }
    for (long i = r.count(" properties for each run"); i > 0; --i) {
      planner.properties.push_back(r.line());
      EXPECT_TRUE(std::regex_match(planner.properties.back(), std::regex(".+ (REAL|INTEGER|BOOLEAN|ENUM)")))
          << planner.properties.back();
    }
    for (long i = r.count(" runs"); i > 0; --i) {
      const std::string l = r.line();
      std::vector<std::string> values;
      for (std::size_t begin = 0; begin < l.size();) {
        const std::size_t end = l.find("; ", begin);
        if (end == std::string::npos) {
          ADD_FAILURE() << "run values must each end with '; ': '" << l << "'";
          break;
        }
        values.push_back(l.substr(begin, end - begin));
        begin = end + 2;
      }
      EXPECT_EQ(values.size(), planner.properties.size()) << l;
      planner.runs.push_back(values);
    }
    EXPECT_EQ(r.line(), ".");
    log.planners.push_back(planner);
  }
  EXPECT_TRUE(r.atEnd()) << "text after the last planner";
  return log;
}

std::map<std::string, std::string> byProperty(const ParsedPlanner& p, std::size_t run) {
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < p.properties.size() && i < p.runs.at(run).size(); ++i)
    out[p.properties[i]] = p.runs[run][i];
  return out;
}

TEST(OmplBenchmarkLog, FollowsOmplsGrammarWithEachStackAsAPlanner) {
  BenchmarkExperiment experiment;
  experiment.name = "engine bay pipes";
  experiment.host = "bench host";
  experiment.start_time = "2026-12-13T13:14:06";
  experiment.seed = 7;
  experiment.runs_per_stack = 2;
  experiment.total_time_s = 3.25;
  experiment.setup = "study engine_bay_pipes\n|>>>\nstacks fcl/ceres/ompl fcl/gradient/ompl";
  std::vector<StackRun> runs = {
      {"fcl/ceres/ompl", 7, "success", "", 1.5, 12.5, 1.25, 0.5, "fcl-ceres-ompl/seed7"},
      {"fcl/gradient/ompl",
       7,
       "no_plan",
       "no visible waypoint; at any angle\nsee the table",
       0.75,
       {},
       {},
       {},
       "fcl-gradient-ompl/seed7"},
      {"fcl/ceres/ompl", 8, "error", "plugin failed", 0.125, {}, {}, {}, "fcl-ceres-ompl/seed8"},
      {"fcl/gradient/ompl", 8, "success", "", 0.5, 20.0, 2.0, 1.0, "fcl-gradient-ompl/seed8"},
  };
  std::ostringstream out;
  writeOmplBenchmarkLog(out, experiment, {"fcl/ceres/ompl", "fcl/gradient/ompl"}, runs);
  const ParsedLog log = parse(out.str());

  EXPECT_THAT(log.version_line, ::testing::StartsWith("narrowgap version "));
  EXPECT_EQ(log.experiment, "engine_bay_pipes");
  EXPECT_EQ(log.host, "bench_host");
  EXPECT_EQ(log.date, "2026-12-13T13:14:06");
  EXPECT_EQ(log.setup.size(), 3u) << "a line equal to the end mark is kept, but escaped";
  EXPECT_FALSE(log.cpu.empty());
  EXPECT_EQ(log.seed, 7);
  EXPECT_EQ(log.runs_per_planner, 2);
  EXPECT_DOUBLE_EQ(log.total_time, 3.25);
  EXPECT_THAT(log.enums, ElementsAre("status|success|no_plan|error"));
  ASSERT_EQ(log.planners.size(), 2u);

  const ParsedPlanner& ceres = log.planners[0];
  EXPECT_EQ(ceres.name, "fcl/ceres/ompl");
  EXPECT_THAT(ceres.common,
              ElementsAre("collision plugin STRING = fcl", "ik plugin STRING = ceres", "planner plugin STRING = ompl"));
  EXPECT_THAT(ceres.properties, ElementsAre("time REAL", "solved BOOLEAN", "status ENUM", "seed INTEGER",
                                            "insertion depth REAL", "goal clearance REAL", "min clearance REAL"));
  ASSERT_EQ(ceres.runs.size(), 2u);
  auto first = byProperty(ceres, 0);
  EXPECT_EQ(first["time REAL"], "1.5");
  EXPECT_EQ(first["solved BOOLEAN"], "1");
  EXPECT_EQ(first["status ENUM"], "0");
  EXPECT_EQ(first["seed INTEGER"], "7");
  EXPECT_EQ(first["insertion depth REAL"], "12.5");
  EXPECT_EQ(first["goal clearance REAL"], "1.25");
  EXPECT_EQ(first["min clearance REAL"], "0.5");
  auto failed = byProperty(ceres, 1);
  EXPECT_EQ(failed["solved BOOLEAN"], "0");
  EXPECT_EQ(failed["status ENUM"], "2");
  EXPECT_EQ(failed["seed INTEGER"], "8");
  EXPECT_EQ(failed["insertion depth REAL"], "") << "a missing value is empty";

  const ParsedPlanner& gradient = log.planners[1];
  EXPECT_EQ(gradient.name, "fcl/gradient/ompl");
  ASSERT_EQ(gradient.runs.size(), 2u);
  EXPECT_EQ(byProperty(gradient, 0)["status ENUM"], "1");
  EXPECT_EQ(byProperty(gradient, 1)["insertion depth REAL"], "20");
}

TEST(OmplBenchmarkLog, AStackWithoutRunsStillHasItsBlock) {
  BenchmarkExperiment experiment;
  experiment.name = "s";
  experiment.runs_per_stack = 1;
  std::ostringstream out;
  writeOmplBenchmarkLog(out, experiment, {"a/b/c"}, {});
  const ParsedLog log = parse(out.str());
  ASSERT_EQ(log.planners.size(), 1u);
  EXPECT_TRUE(log.planners[0].runs.empty());
  EXPECT_NE(log.host, "") << "the host is read from the machine when not given";
}

}  // namespace
}  // namespace narrowgap
