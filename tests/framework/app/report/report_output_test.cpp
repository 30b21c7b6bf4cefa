// What `narrowgap run` adds to the result folder for people: report.html and
// result.glb, for a planned study and for one with no plan; the page's
// embedded data is result.json itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "glb_validator.h"
#include "narrowgap/report/html_report.h"
#include "narrowgap/report/viewer_data.h"
#include "narrowgap/run/study_runner.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = NARROWGAP_SOURCE_DIR;
const std::vector<std::string> kReduced = {"parameters.theta_step=15", "parameters.n1=4", "parameters.n2=40",
                                           "parameters.threads=2"};

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON of <script type="application/json" id="narrowgap-data">.
json embeddedData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"narrowgap-data\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return nullptr;
  const std::size_t begin = from + open.size();
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin, end - begin));
}

struct Folder {
  fs::path dir;
  RunOutcome outcome;
};

Folder runStudyFile(const fs::path& file, const std::string& tag) {
  static const PluginRegistry registry = PluginRegistry::discoverDefault();
  RunSettings settings;
  settings.output_dir = fs::path(NARROWGAP_BINARY_DIR) / "test-out" / "report" / tag;
  settings.quiet = true;
  return {settings.output_dir, runStudy(loadStudy(file, kReduced), registry, settings)};
}

std::size_t csvRows(const fs::path& file) {
  std::istringstream lines(readFile(file));
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);) ++n;
  return n - 1;  // the header
}

void expectSelfContainedPage(const std::string& html) {
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<!--narrowgap:"), std::string::npos) << "a template marker was left";
  for (const char* external : {"<script src", "<link ", "src=\"http", "href=\"http", "@import", "url(http"}) {
    EXPECT_EQ(html.find(external), std::string::npos) << "the page would load " << external;
  }
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos) << "three.js r111 is inlined";
  EXPECT_NE(html.find("THREE.OrbitControls"), std::string::npos);
}

TEST(ReportOutput, PlannedStudyHasReportAndGlb) {
  const Folder run = runStudyFile(kSource / "configs" / "studies" / "engine_bay_pipes.yaml", "engine_bay_pipes");
  ASSERT_EQ(run.outcome.status, RunStatus::kSuccess) << run.outcome.reason;
  const json result = json::parse(readFile(run.dir / "result.json"));
  const std::size_t configurations = csvRows(run.dir / "trajectory.csv");
  ASSERT_GT(configurations, 2u);

  const std::string html = readFile(run.dir / "report.html");
  expectSelfContainedPage(html);
  const json data = embeddedData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["result"], result) << "the page shows result.json as written";
  const json& viewer = data["viewer"];
  ASSERT_EQ(viewer["motions"].size(), result["alternatives"].size());
  EXPECT_EQ(viewer["motions"][0]["poses"].size(), configurations);
  EXPECT_EQ(viewer["motions"][0]["clearance"].size(), configurations);
  EXPECT_GT(viewer["obstacles"].size(), 5u);
  EXPECT_EQ(viewer["shapes"].size(), result["goal_geometry"].size()) << "one drawn shape per collision shape";
  EXPECT_FALSE(viewer["path"].empty());
  EXPECT_TRUE(viewer["gap"].is_object());
  // The reported motion's least clearance agrees with result.json's min_signed_distance (where within the cut-off).
  double least = 1e9;
  for (const json& v : viewer["motions"][0]["least_clearance"])
    if (v.is_number()) least = std::min(least, v.get<double>());
  if (result["min_signed_distance"].get<double>() < kViewerClearanceCutoffMm) {
    EXPECT_NEAR(least, result["min_signed_distance"].get<double>(), 0.5);
  }

  const std::string glb = readFile(run.dir / "result.glb");
  for (const auto& e : test::validateGlb(glb)) ADD_FAILURE() << e;
  std::vector<std::string> errors;
  const test::GlbFile file = test::parseGlb(glb, errors);
  ASSERT_TRUE(file.doc.contains("animations"));
  const int input = file.doc["animations"][0]["samplers"][0]["input"].get<int>();
  EXPECT_EQ(file.doc["accessors"][input]["count"].get<std::size_t>(), configurations) << "one key per configuration";
}

TEST(ReportOutput, NoPlanStillHasReportAndGlb) {
  const Folder run = runStudyFile(kSource / "tests" / "data" / "planner" / "narrow_slot.yaml", "narrow_slot");
  ASSERT_EQ(run.outcome.status, RunStatus::kNoPlan);
  const std::string html = readFile(run.dir / "report.html");
  expectSelfContainedPage(html);
  const json data = embeddedData(html);
  EXPECT_EQ(data["result"]["status"], "no_plan");
  // What there is: the unsuccessful alternatives, else the initial configuration standing still.
  const std::size_t alternatives = data["result"]["alternatives"].size();
  ASSERT_EQ(data["viewer"]["motions"].size(), std::max<std::size_t>(1, alternatives));
  if (alternatives == 0) {
    EXPECT_EQ(data["viewer"]["motions"][0]["poses"].size(), 1u);
  }
  for (const json& a : data["result"]["alternatives"]) EXPECT_FALSE(a["success"].get<bool>());
  const std::string glb = readFile(run.dir / "result.glb");
  for (const auto& e : test::validateGlb(glb)) ADD_FAILURE() << e;
  for (const auto& entry : fs::directory_iterator(run.dir.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".narrow_slot.partial"), std::string::npos)
        << "scratch folder left";
  }
}

}  // namespace
}  // namespace narrowgap
