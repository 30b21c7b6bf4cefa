// What `narrowgap run` adds to the result folder for people: report.html and
// result.glb, for a planned study and for one with no plan; the page's
// embedded data is result.json itself.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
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

Folder runStudyFile(const fs::path& file, const std::string& tag, const std::vector<std::string>& extra = {}) {
  static const PluginRegistry registry = PluginRegistry::discoverDefault();
  RunSettings settings;
  settings.output_dir = fs::path(NARROWGAP_BINARY_DIR) / "test-out" / "report" / tag;
  settings.quiet = true;
  settings.force = true;
  auto overrides = kReduced;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return {settings.output_dir, runStudy(loadStudy(file, overrides), registry, settings)};
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// A binary STL: a flat plate of side x side mm in z = 0, n x n cells of two triangles.
void writePlateStl(const fs::path& file, int n, float side) {
  std::ofstream out(file, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const auto count = static_cast<std::uint32_t>(2 * n * n);
  out.write(reinterpret_cast<const char*>(&count), 4);
  const auto put = [&out](const std::array<float, 12>& v) {
    out.write(reinterpret_cast<const char*>(v.data()), 48);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  };
  const float h = side / static_cast<float>(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x0 = h * i, y0 = h * j, x1 = x0 + h, y1 = y0 + h;
      put({0, 0, 1, x0, y0, 0, x1, y0, 0, x1, y1, 0});
      put({0, 0, 1, x0, y0, 0, x1, y1, 0, x0, y1, 0});
    }
  }
}

// engine_bay_pipes with one more obstacle: a plate of 80,000 triangles behind
// the bulkhead, out of the hand's way.
fs::path bigSceneStudy() {
  const fs::path dir = fs::path(NARROWGAP_BINARY_DIR) / "test-out" / "report" / "big_scene_input";
  fs::create_directories(dir);
  writePlateStl(dir / "plate.stl", 200, 1000.0f);
  std::string scene = readFile(kSource / "configs" / "scenes" / "engine_bay_pipes.yaml");
  const std::string mesh = "file: meshes/radiator_condenser.stl";
  const std::size_t at = scene.find(mesh);
  EXPECT_NE(at, std::string::npos);
  scene.replace(at, mesh.size(),
                "file: " + (kSource / "configs" / "scenes" / "meshes" / "radiator_condenser.stl").string());
  scene += "  - name: far_plate\n    shape: mesh\n    file: plate.stl\n    pose: {position: [1600, -500, 100]}\n";
  writeText(dir / "scene.yaml", scene);
  std::string study = readFile(kSource / "configs" / "studies" / "engine_bay_pipes.yaml");
  const std::string include = "scene: {file: ../scenes/engine_bay_pipes.yaml}";
  const std::size_t from = study.find(include);
  EXPECT_NE(from, std::string::npos);
  study.replace(from, include.size(), "scene: {file: scene.yaml}");
  writeText(dir / "study.yaml", study);
  return dir / "study.yaml";
}

json withoutTimesAndDrawing(json result) {
  result.erase("timing");
  result.erase("report_scene");
  return result;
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

// The report and the glTF draw a big scene within output.scene_triangles, at
// full resolution around the gap; the plan is the one drawn in full.
TEST(ReportOutput, ABigSceneIsDrawnWithinItsBudget) {
  const fs::path study = bigSceneStudy();
  const Folder full = runStudyFile(study, "big_scene_full", {"output.scene_triangles=0"});
  const Folder small = runStudyFile(study, "big_scene_small", {"output.scene_triangles=8000"});
  ASSERT_EQ(full.outcome.status, small.outcome.status) << small.outcome.reason;
  const json full_result = json::parse(readFile(full.dir / "result.json"));
  const json small_result = json::parse(readFile(small.dir / "result.json"));
  EXPECT_EQ(withoutTimesAndDrawing(full_result), withoutTimesAndDrawing(small_result)) << "drawing changed the plan";

  const json& drawn_full = full_result["report_scene"];
  const json& drawn_small = small_result["report_scene"];
  EXPECT_GT(drawn_full["scene_triangles"].get<std::size_t>(), 80000u);
  EXPECT_EQ(drawn_full["drawn_triangles"], drawn_full["scene_triangles"]);
  EXPECT_EQ(drawn_full["cell"].get<double>(), 0.0);
  EXPECT_EQ(drawn_small["scene_triangles"], drawn_full["scene_triangles"]);
  EXPECT_LE(drawn_small["drawn_triangles"].get<std::size_t>(), 8000u);
  EXPECT_GT(drawn_small["cell"].get<double>(), 0.0);
  EXPECT_EQ(drawn_small["full_resolution_radius"].get<double>(), 150.0);

  // The page's obstacles hold what result.json says was drawn.
  const auto drawnInPage = [](const json& data) {
    std::size_t triangles = 0;
    for (const json& o : data["viewer"]["obstacles"]) triangles += o["indices"].size() / 3;
    return triangles;
  };
  const std::string html = readFile(small.dir / "report.html");
  expectSelfContainedPage(html);
  EXPECT_LE(drawnInPage(embeddedData(html)), drawn_small["drawn_triangles"].get<std::size_t>());
  EXPECT_GT(drawnInPage(embeddedData(readFile(full.dir / "report.html"))), 80000u);
  // 72,000 triangles fewer: at least 50 bytes each in either file.
  EXPECT_LT(fs::file_size(small.dir / "report.html") + std::uintmax_t{72000} * 50,
            fs::file_size(full.dir / "report.html"));
  EXPECT_LT(fs::file_size(small.dir / "result.glb") + std::uintmax_t{72000} * 50,
            fs::file_size(full.dir / "result.glb"));
  for (const auto& e : test::validateGlb(readFile(small.dir / "result.glb"))) ADD_FAILURE() << e;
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
