// The output folder rules (output_folder.h) called directly, and stops asked
// for at a known point of a run or a compare (the stop is requested from the
// progress or log stream, so it lands in the middle of the work every time).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <streambuf>
#include <thread>

#include "narrowgap/interrupt.h"
#include "narrowgap/run/output_folder.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "narrowgap-out-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

json marker(const fs::path& dir) { return json::parse(readFile(dir / kResultMarkerName)); }

const OutputFiles kFirst = {{"result.json", "{\"status\": \"success\", \"stack\": {}}\n"}, {"report.html", "<html>"}};
const OutputFiles kSecond = {{"result.json", "{\"status\": \"no_plan\", \"stack\": {}}\n"}};

TEST(OutputFolder, NewFolderGetsTheFilesAndAMarkerListingThem) {
  TempDir tmp;
  const fs::path out = tmp.path() / "a" / "b";
  writeOutputFiles(out, OutputKind::kRun, kFirst, false);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "report.html", "result.json"}));
  const json m = marker(out);
  EXPECT_EQ(m.at("kind"), "run");
  EXPECT_EQ(m.at("narrowgap"), NARROWGAP_TEST_VERSION);
  EXPECT_TRUE(m.at("complete").get<bool>());
  EXPECT_EQ(m.at("files"), json({"result.json", "report.html"}));
  EXPECT_EQ(entries(tmp.path() / "a"), std::vector<std::string>{"b"}) << "no scratch left beside";
}

TEST(OutputFolder, AnEarlierResultIsReplacedAndItsOtherFilesRemoved) {
  TempDir tmp;
  const fs::path out = tmp.path() / "r";
  writeOutputFiles(out, OutputKind::kRun, kFirst, false);
  struct stat before {};
  ASSERT_EQ(stat(out.c_str(), &before), 0);
  writeOutputFiles(out, OutputKind::kRun, kSecond, false);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "result.json"}));
  EXPECT_EQ(readFile(out / "result.json"), kSecond[0].second);
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"r"});
  struct stat after {};
  ASSERT_EQ(stat(out.c_str(), &after), 0);
  EXPECT_NE(before.st_ino, after.st_ino) << "swapped in whole, not rewritten file by file";
}

TEST(OutputFolder, AFileTheUserPutInAResultFolderIsKept) {
  TempDir tmp;
  const fs::path out = tmp.path() / "r";
  writeOutputFiles(out, OutputKind::kRun, kFirst, false);
  writeFile(out / "my-notes.txt", "notes");
  writeOutputFiles(out, OutputKind::kRun, kSecond, false);  // narrowgap's folder: no --force needed
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "my-notes.txt", "result.json"}));
  EXPECT_EQ(readFile(out / "my-notes.txt"), "notes");
  EXPECT_EQ(marker(out).at("files"), json({"result.json"}));
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"r"});
}

TEST(OutputFolder, AForeignFolderIsRefusedAndForceWritesBesideItsFiles) {
  TempDir tmp;
  const fs::path out = tmp.path() / "mine";
  fs::create_directories(out);
  writeFile(out / "thesis.txt", "work");
  try {
    writeOutputFiles(out, OutputKind::kRun, kFirst, false);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(out.string() + ": holds files narrowgap did not write (thesis.txt)"));
    EXPECT_EQ(e.file(), out.string());
  }
  EXPECT_EQ(entries(out), std::vector<std::string>{"thesis.txt"});
  writeOutputFiles(out, OutputKind::kRun, kFirst, true);
  writeOutputFiles(out, OutputKind::kRun, kSecond, true);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "result.json", "thesis.txt"}));
  EXPECT_EQ(readFile(out / "thesis.txt"), "work");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"mine"});
}

TEST(OutputFolder, ForceNeverReplacesAForeignFileOfTheSameName) {
  TempDir tmp;
  const fs::path out = tmp.path() / "mine";
  fs::create_directories(out);
  writeFile(out / "report.html", "my page");
  EXPECT_THROW(writeOutputFiles(out, OutputKind::kRun, kFirst, true), OutputError);
  EXPECT_EQ(readFile(out / "report.html"), "my page");
  EXPECT_EQ(entries(out), std::vector<std::string>{"report.html"});
}

TEST(OutputFolder, TheKindsDoNotMix) {
  TempDir tmp;
  const fs::path out = tmp.path() / "r";
  writeOutputFiles(out, OutputKind::kRun, kFirst, false);
  EXPECT_THROW(openTableFolder(out, OutputKind::kCompare, false), OutputError);
  EXPECT_EQ(marker(out).at("kind"), "run");
}

TEST(OutputFolder, CompareFolderIsMarkedInProgressThenComplete) {
  TempDir tmp;
  const fs::path out = tmp.path() / "cmp";
  OutputFolder folder = openTableFolder(out, OutputKind::kCompare, false);
  EXPECT_FALSE(marker(out).at("complete").get<bool>());
  writeOutputFiles(out / "s" / "seed1", OutputKind::kRun, kFirst, false);
  finishTableFolder(folder, OutputKind::kCompare, {{"comparison.json", "{\"stacks\": [], \"runs\": []}"}}, {"s/seed1"});
  EXPECT_TRUE(marker(out).at("complete").get<bool>());
  EXPECT_EQ(marker(out).at("runs"), json({"s/seed1"}));
  // Opened again: the old table goes at once (it described other runs), the runs stay until replaced.
  folder = openTableFolder(out, OutputKind::kCompare, false);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "s"}));
  EXPECT_EQ(marker(out).at("runs"), json({"s/seed1"}));
  EXPECT_TRUE(fs::exists(out / "s" / "seed1" / "result.json"));
}

TEST(OutputFolder, InspectNamesWhatIsForeign) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "d" / "sub");
  writeFile(tmp.path() / "d" / "x", "");
  const OutputFolder f = inspectOutputFolder(tmp.path() / "d", OutputKind::kRun);
  EXPECT_TRUE(f.exists);
  EXPECT_FALSE(f.ours);
  EXPECT_EQ(f.foreign, (std::vector<std::string>{"sub", "x"}));
  EXPECT_TRUE(inspectOutputFolder(tmp.path() / "new", OutputKind::kRun).ours);
  EXPECT_THROW(inspectOutputFolder(tmp.path() / "d" / "x", OutputKind::kRun), OutputError);
  EXPECT_THROW(inspectOutputFolder("", OutputKind::kRun), OutputError);
}

TEST(Interrupt, RequestThrowAndClear) {
  clearInterrupt();
  EXPECT_FALSE(interruptRequested());
  EXPECT_NO_THROW(throwIfInterrupted("nothing"));
  requestInterrupt(SIGTERM);
  requestInterrupt(SIGINT);  // the first is kept
  EXPECT_TRUE(interruptRequested());
  EXPECT_EQ(interruptSignal(), SIGTERM);
  try {
    throwIfInterrupted("the test");
    ADD_FAILURE() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM during the test");
    EXPECT_EQ(interruptExitStatus(e.signalNumber()), 143);
  }
  clearInterrupt();
  EXPECT_FALSE(interruptRequested());
  EXPECT_EQ(interruptExitStatus(SIGINT), 130);
}

// The watchdog: a step that never checks (a plugin call that does not return)
// is cut off after the grace time, with the exit status of the signal; a
// result being written (a WriteGuard alive) is finished first.
TEST(InterruptDeathTest, TheWatchdogEndsAStepThatDoesNotStop) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        installInterruptHandlers(0.1);
        std::raise(SIGINT);
        for (;;) pause();
      },
      ::testing::ExitedWithCode(130), "interrupted by SIGINT; the step in progress did not stop within");
  EXPECT_EXIT(
      {
        installInterruptHandlers(0.1);
        std::raise(SIGTERM);
        for (;;) pause();
      },
      ::testing::ExitedWithCode(143), "SIGTERM");
}

TEST(InterruptDeathTest, TheWatchdogWaitsForAResultBeingWritten) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // The child runs this test again from its start: it names the file by its parent's pid.
  const auto fileOf = [](long pid) {
    return fs::temp_directory_path() / ("narrowgap-watchdog-" + std::to_string(pid));
  };
  const fs::path file = fileOf(getpid());
  fs::remove(file);
  EXPECT_EXIT(
      {
        const fs::path file = fileOf(getppid());
        installInterruptHandlers(0.05);
        {
          const WriteGuard writing;
          std::raise(SIGINT);
          std::this_thread::sleep_for(std::chrono::milliseconds(400));  // well past the grace time
          writeFile(file, "complete");
        }
        for (;;) pause();
      },
      ::testing::ExitedWithCode(130), "");
  EXPECT_EQ(readFile(file), "complete");
  fs::remove(file);
}

// A stream that asks for a stop the first time something is written to it.
class StopOnWrite : public std::streambuf {
 protected:
  int overflow(int c) override {
    requestInterrupt(SIGINT);
    return c;
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    requestInterrupt(SIGINT);
    return n;
  }
};

const fs::path kStudy = fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "studies" / "engine_bay_pipes.yaml";
const std::vector<std::string> kReduced = {"parameters.theta_step=15", "parameters.n1=4", "parameters.n2=40",
                                           "parameters.threads=2"};

const PluginRegistry& registry() {
  static const PluginRegistry r = PluginRegistry::discoverDefault();
  return r;
}

TEST(Interrupt, AStopInTheSearchWritesNothing) {
  TempDir tmp;
  const fs::path out = tmp.path() / "r";
  writeOutputFiles(out, OutputKind::kRun, kFirst, false);  // an earlier result, to be kept as it is
  StopOnWrite buffer;
  std::ostream progress(&buffer);
  RunSettings settings;
  settings.output_dir = out;
  settings.progress = &progress;  // the first progress line comes after the first quarter of the angles
  clearInterrupt();
  EXPECT_THROW(runStudy(loadStudy(kStudy, kReduced), registry(), settings), Interrupted);
  clearInterrupt();
  EXPECT_EQ(readFile(out / "result.json"), kFirst[0].second);
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"r"});
}

TEST(Interrupt, CompareKeepsTheFinishedRunsAndSaysWhich) {
  TempDir tmp;
  const fs::path out = tmp.path() / "cmp";
  StopOnWrite buffer;
  std::ostream log(&buffer);
  CompareSettings settings;
  settings.stacks = {"fcl/gradient/ompl"};
  settings.runs = 3;
  settings.output_dir = out;
  settings.log = &log;  // its first line says the first run is done
  clearInterrupt();
  try {
    compareStacks(loadStudy(kStudy, kReduced), registry(), settings);
    ADD_FAILURE() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_THAT(e.what(), HasSubstr("interrupted by SIGINT during compare, between runs; finished 1 of 3 runs "
                                    "(fcl/gradient/ompl seed 1 "));
    EXPECT_THAT(e.what(), HasSubstr("was not written"));
  }
  clearInterrupt();
  EXPECT_TRUE(fs::exists(out / "fcl-gradient-ompl" / "seed1" / "result.json"));
  EXPECT_FALSE(fs::exists(out / "fcl-gradient-ompl" / "seed2"));
  EXPECT_FALSE(fs::exists(out / "comparison.json"));
  EXPECT_FALSE(marker(out).at("complete").get<bool>());
}

}  // namespace
}  // namespace narrowgap
