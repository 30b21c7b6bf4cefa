// The pages' assembly (data kept as data, no template marker left), the
// viewer's data against forward kinematics, and the progress bar's two modes;
// no plugin needed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/report/html_report.h"
#include "narrowgap/report/tessellation.h"
#include "narrowgap/report/viewer_data.h"
#include "narrowgap/run/progress.h"

namespace narrowgap {
namespace {

using nlohmann::json;

json embeddedData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"narrowgap-data\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return nullptr;
  const std::size_t begin = from + open.size();
  return json::parse(html.substr(begin, html.find("</script>", begin) - begin));
}

TEST(ReportHtml, DataThatLooksLikeMarkupStaysData) {
  const json result = {{"study", "a</script><script>alert(1)</script>"}, {"status", "success"}};
  const std::string html = reportHtml(result, json{{"motions", json::array()}});
  EXPECT_EQ(html.find("</script><script>alert"), std::string::npos);
  EXPECT_EQ(embeddedData(html)["result"], result);
  const json comparison = {{"study", "s"}, {"stacks", json::array()}, {"runs", json::array()}};
  const std::string page = comparisonHtml(comparison);
  EXPECT_EQ(embeddedData(page), comparison);
  EXPECT_EQ(page.find("<!--narrowgap:"), std::string::npos);
}

TEST(ProgressBar, RedrawsOneLineOnATerminal) {
  std::ostringstream out;
  ProgressBar bar(&out, true, "right hand, wrist angles");
  for (int k = 1; k <= 37; ++k) bar.update(k, 37);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 37);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "one newline, when done";
  EXPECT_NE(text.find("[" + std::string(30, '#') + "] 37/37"), std::string::npos) << text;
}

TEST(ProgressBar, PlainLinesOtherwise) {
  std::ostringstream out;
  ProgressBar bar(&out, false, "compare runs");
  for (int k = 1; k <= 37; ++k) bar.update(k, 37, "x");
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 5) << text;
  EXPECT_NE(text.find("compare runs 37/37 x\n"), std::string::npos) << text;
  std::ostringstream none;
  ProgressBar silent(nullptr, true, "quiet");
  silent.update(1, 2);  // writes nowhere, and does not crash
  ProgressBar empty(&none, false, "nothing to do");
  empty.update(0, 0);
  EXPECT_TRUE(none.str().empty());
}

TEST(ViewerData, PosesAreForwardKinematics) {
  const auto model = buildDefaultManikin(1755.0);
  SceneGeometry scene;
  scene.obstacles = {{"box", Shape::box({100, 100, 100}), Eigen::Isometry3d::Identity()}};
  ViewerContent content;
  content.model = model.get();
  content.scene = &scene;
  Eigen::VectorXd q = standingConfiguration(*model, {0, 0}, 0.0);
  Eigen::VectorXd q2 = q;
  q2[0] += 50.0;  // the root's first prismatic joint
  content.motions = {{"test", {q, q2}}};
  content.path_W = {{0, 0, 1000}, {100, 0, 1000}};
  content.gap = GapRegion{{100, 0, 1000}, {10, 20, 30}, {0, 0, 0}};
  const json v = viewerJson(content);
  ASSERT_EQ(v["shapes"].size(), model->body.shapes.size());
  ASSERT_EQ(v["obstacles"].size(), 1u);
  EXPECT_EQ(v["obstacles"][0]["positions"].size(), 72u) << "a box: 24 vertices";
  ASSERT_EQ(v["motions"][0]["poses"].size(), 2u);
  EXPECT_TRUE(v["motions"][0]["clearance"].empty()) << "no world, no clearance";
  KinematicsData data(*model);
  forwardKinematics(*model, data, q2);
  updateShapes(*model, data);
  const json& pose = v["motions"][0]["poses"][1];
  ASSERT_EQ(pose.size(), 7 * model->body.shapes.size());
  for (std::size_t s = 0; s < model->body.shapes.size(); ++s) {
    const Eigen::Vector3d p(pose[7 * s].get<double>(), pose[7 * s + 1].get<double>(), pose[7 * s + 2].get<double>());
    EXPECT_LT((p - data.X_WS[s].translation()).norm(), 0.02) << "shape " << s;
    const Eigen::Quaterniond r(pose[7 * s + 6].get<double>(), pose[7 * s + 3].get<double>(),
                               pose[7 * s + 4].get<double>(), pose[7 * s + 5].get<double>());
    EXPECT_LT((r.toRotationMatrix() - data.X_WS[s].linear()).norm(), 1e-4) << "shape " << s;
  }
  EXPECT_EQ(v["gap"]["size"], json::array({10.0, 20.0, 30.0}));
  content.motions.clear();
  EXPECT_THROW(viewerJson(content), std::invalid_argument);
}

// The page's viewer text (appendViewerJson, surfaces written as text, not
// built as a JSON document) holds the scene as tessellate() makes it: every
// obstacle's positions to the hundredth (hundredths written as integers:
// -0.05, 12.3, 400; 0.0049 reads 0), its indices, its placement, and a name
// that needs escaping; the body shapes the same way; text appended to what
// is there.
TEST(ViewerData, TextHoldsTheScenesSurfaces) {
  const auto model = buildDefaultManikin(1755.0);
  SceneGeometry scene;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-123.456, 0.004, 800.0);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices_mm = {{-0.05, 12.3, 400.0}, {-1234.567, 0.0049, -7.994}, {3.14159, -2.71828, 0.005}};
  mesh->triangles = {{0, 1, 2}};
  scene.obstacles = {{"box \"a\" </script> \u00e9", Shape::box({100.5, 37.25, 10}), X},
                     {"cylinder", Shape::cylinder(20.125, 300), Eigen::Isometry3d::Identity()},
                     {"mesh", Shape::triangleMesh(mesh), Eigen::Isometry3d::Identity()}};
  ViewerContent content;
  content.model = model.get();
  content.scene = &scene;
  const Eigen::VectorXd q = standingConfiguration(*model, {0, 0}, 0.0);
  content.motions = {{"test", {q}}};
  std::string text = "[1,";
  appendViewerJson(text, content);
  text += "]";
  const json read = json::parse(text).at(1);
  EXPECT_EQ(read, viewerJson(content));
  const auto expectSurface = [](const json& entry, const SurfaceMesh& m, const std::string& what) {
    ASSERT_EQ(entry["positions"].size(), 3 * m.positions_mm.size()) << what;
    for (std::size_t v = 0; v < m.positions_mm.size(); ++v) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(entry["positions"][3 * v + c].get<double>(), m.positions_mm[v][c], 0.005 + 1e-9)
            << what << " vertex " << v;
        EXPECT_NEAR(entry["positions"][3 * v + c].get<double>() * 100.0,
                    std::round(entry["positions"][3 * v + c].get<double>() * 100.0), 1e-6)
            << what << ": hundredths";
      }
    }
    EXPECT_EQ(entry["indices"].get<std::vector<std::uint32_t>>(), m.indices) << what;
  };
  ASSERT_EQ(read["obstacles"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Obstacle& o = scene.obstacles[i];
    const json& entry = read["obstacles"][i];
    EXPECT_EQ(entry["name"], o.name);
    EXPECT_EQ(entry["shape"], shapeTypeName(o.shape.type));
    for (int col = 0; col < 4; ++col) {
      for (int row = 0; row < 4; ++row)
        EXPECT_EQ(entry["matrix"][4 * col + row].get<double>(), o.X_WO.matrix()(row, col));
    }
    expectSurface(entry, tessellate(o.shape, kObstacleSegments), o.name);
  }
  EXPECT_EQ(read["obstacles"][2]["positions"][0], -0.05);
  EXPECT_EQ(read["obstacles"][2]["positions"][4], 0.0);
  ASSERT_EQ(read["shapes"].size(), model->body.shapes.size());
  for (std::size_t s = 0; s < model->body.shapes.size(); ++s) {
    expectSurface(read["shapes"][s], tessellate(model->body.shapes[s].shape, 20), model->body.shapes[s].link_name);
  }
}

}  // namespace
}  // namespace narrowgap
