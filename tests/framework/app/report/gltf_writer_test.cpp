// result.glb: checked with an independent validator of the glTF 2.0 rules,
// and read back to see that the animation puts the manikin's shapes where
// forward kinematics does.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <numbers>

#include "glb_validator.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/report/gltf_writer.h"
#include "narrowgap/report/tessellation.h"

namespace narrowgap {
namespace {

using nlohmann::json;
using test::validateGlb;

SceneGeometry testScene() {
  SceneGeometry scene;
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices_mm = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {0, 0, 100}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto at = [](double x, double y, double z) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(x, y, z);
    X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    return X;
  };
  scene.obstacles = {{"box", Shape::box({100, 200, 30}), at(600, 0, 900)},
                     {"ball", Shape::sphere(40), at(600, 300, 1000)},
                     {"pipe", Shape::cylinder(20, 500), at(700, 0, 950)},
                     {"rod", Shape::capsule(15, 300), at(650, -200, 1100)},
                     {"tetra", Shape::triangleMesh(mesh), at(800, 0, 800)}};
  return scene;
}

struct GltfWriter : ::testing::Test {
  std::shared_ptr<const ManikinModel> model = buildDefaultManikin(1755.0);
  SceneGeometry scene = testScene();
  GltfContent content;

  void SetUp() override {
    content.scene = &scene;
    content.model = model.get();
    const Eigen::VectorXd q0 = standingConfiguration(*model, {0, 0}, 0.0);
    const int elbow = model->jointIndex("JointRightElbow");
    const int shoulder = model->right_hand.shoulder_root;  // one joint per link: link index = q index
    ASSERT_GE(elbow, 0);
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd q = q0;
      q[elbow] = std::clamp(q0[elbow] + 0.2 * k, model->links[elbow].lower, model->links[elbow].upper);
      q[shoulder] = std::clamp(q0[shoulder] + 0.05 * k, model->links[shoulder].lower, model->links[shoulder].upper);
      q[0] += 10.0 * k;  // the root moves too
      content.motion.push_back(q);
    }
    content.path_W = {{300, -200, 1000}, {450, -100, 950}, {600, 0, 900}};
    content.gap = GapRegion{{600, 0, 900}, {50, 30, 18}, {0, 0, 20}};
  }
};

TEST_F(GltfWriter, WritesAValidGlb) {
  const std::string glb = glbFile(content);
  const auto errors = validateGlb(glb);
  for (const auto& e : errors) ADD_FAILURE() << e;
  std::vector<std::string> ignored;
  const json doc = test::parseGlb(glb, ignored).doc;
  // Every obstacle, every link and every body shape is a node; one animation with two channels a link.
  EXPECT_EQ(doc["nodes"].size(), 1 + scene.obstacles.size() + model->links.size() + model->body.shapes.size() + 2);
  ASSERT_EQ(doc["animations"].size(), 1u);
  EXPECT_EQ(doc["animations"][0]["channels"].size(), 2 * model->links.size());
  EXPECT_EQ(doc["scenes"][0]["nodes"].size(), 1u);
}

TEST_F(GltfWriter, AStillPoseHasNoAnimation) {
  content.motion.resize(1);
  content.gap.reset();
  content.path_W.clear();
  const std::string glb = glbFile(content);
  EXPECT_TRUE(validateGlb(glb).empty());
  std::vector<std::string> ignored;
  EXPECT_FALSE(test::parseGlb(glb, ignored).doc.contains("animations"));
}

TEST_F(GltfWriter, RejectsMissingInputs) {
  GltfContent empty = content;
  empty.motion.clear();
  EXPECT_THROW(glbFile(empty), std::invalid_argument);
  GltfContent wrong = content;
  wrong.motion.front().resize(3);
  EXPECT_THROW(glbFile(wrong), std::invalid_argument);
}

// The nodes' animated local poses, composed down the tree, give every shape
// the world pose forward kinematics gives it, at every key.
TEST_F(GltfWriter, AnimationReproducesForwardKinematics) {
  std::vector<std::string> errors;
  const test::GlbFile file = test::parseGlb(glbFile(content), errors);
  ASSERT_TRUE(errors.empty());
  const json& nodes = file.doc["nodes"];
  std::map<int, int> parent;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    for (const json& c : nodes[i].value("children", json::array())) parent[c.get<int>()] = i;
  std::map<std::pair<int, std::string>, std::vector<float>> keys;  // (node, path) -> values
  const json& animation = file.doc["animations"][0];
  for (const json& c : animation["channels"]) {
    const json& s = animation["samplers"][c["sampler"].get<int>()];
    keys[{c["target"]["node"].get<int>(), c["target"]["path"].get<std::string>()}] =
        test::accessorFloats(file, s["output"].get<int>());
  }
  const auto local = [&](int node, std::size_t k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const json& n = nodes[node];
    std::vector<double> t = n.value("translation", std::vector<double>{0, 0, 0});
    std::vector<double> r = n.value("rotation", std::vector<double>{0, 0, 0, 1});
    if (auto it = keys.find({node, "translation"}); it != keys.end())
      t.assign(it->second.begin() + 3 * k, it->second.begin() + 3 * k + 3);
    if (auto it = keys.find({node, "rotation"}); it != keys.end())
      r.assign(it->second.begin() + 4 * k, it->second.begin() + 4 * k + 4);
    X.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    X.linear() = Eigen::Quaterniond(r[3], r[0], r[1], r[2]).normalized().toRotationMatrix();
    return X;
  };
  KinematicsData data(*model);
  int checked = 0;
  for (std::size_t k = 0; k < content.motion.size(); ++k) {
    forwardKinematics(*model, data, content.motion[k]);
    updateShapes(*model, data);
    for (std::size_t s = 0; s < model->body.shapes.size(); ++s) {
      const int node = static_cast<int>(1 + scene.obstacles.size() + model->links.size() + s);
      Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
      for (int at = node; at != 0; at = parent.at(at)) X_WS = local(at, k) * X_WS;  // stop below the unit root
      EXPECT_LT((X_WS.translation() - data.X_WS[s].translation()).norm(), 0.05) << "shape " << s << " key " << k;
      EXPECT_LT((X_WS.linear() - data.X_WS[s].linear()).norm(), 1e-5) << "shape " << s << " key " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// The validator is not a rubber stamp: each broken file is caught.
TEST_F(GltfWriter, ValidatorCatchesBrokenFiles) {
  const std::string glb = glbFile(content);
  std::vector<std::string> errors;
  test::GlbFile file = test::parseGlb(glb, errors);
  ASSERT_TRUE(errors.empty());
  const auto rebuild = [](json doc, const std::string& bin) {
    std::string text = doc.dump();
    while (text.size() % 4) text.push_back(' ');
    std::string out(12, '\0');
    const auto put = [&out](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    put(static_cast<std::uint32_t>(text.size()));
    put(0x4E4F534Au);
    out += text;
    put(static_cast<std::uint32_t>(bin.size()));
    put(0x004E4942u);
    out += bin;
    const std::uint32_t header[3] = {0x46546C67u, 2, static_cast<std::uint32_t>(out.size())};
    std::memcpy(out.data(), header, 12);
    return out;
  };
  EXPECT_TRUE(validateGlb(rebuild(file.doc, file.bin)).empty());

  std::string truncated = glb.substr(0, glb.size() - 4);
  EXPECT_FALSE(validateGlb(truncated).empty());

  json doc = file.doc;
  doc["bufferViews"][0]["byteLength"] = file.bin.size() + 8;
  EXPECT_FALSE(validateGlb(rebuild(doc, file.bin)).empty()) << "view past the buffer";

  doc = file.doc;
  const int position = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
  doc["accessors"][position]["count"] = doc["accessors"][position]["count"].get<int>() + 1;
  EXPECT_FALSE(validateGlb(rebuild(doc, file.bin)).empty()) << "accessor past its view";

  doc = file.doc;
  doc["accessors"][position]["max"][1] = doc["accessors"][position]["max"][1].get<double>() + 1.0;
  EXPECT_FALSE(validateGlb(rebuild(doc, file.bin)).empty()) << "max not the data's";

  doc = file.doc;
  doc["accessors"][position].erase("min");
  EXPECT_FALSE(validateGlb(rebuild(doc, file.bin)).empty()) << "POSITION without min";

  doc = file.doc;
  const int last = static_cast<int>(doc["nodes"].size()) - 1;
  doc["nodes"][last]["children"] = json::array({1});  // node 1 gets a second parent
  EXPECT_FALSE(validateGlb(rebuild(doc, file.bin)).empty()) << "two parents";

  doc = file.doc;
  const int input = doc["animations"][0]["samplers"][0]["input"].get<int>();
  const json& view = doc["bufferViews"][doc["accessors"][input]["bufferView"].get<int>()];
  std::string bin = file.bin;
  const float late = 100.0f;
  std::memcpy(bin.data() + view["byteOffset"].get<std::size_t>(), &late, 4);  // first key after the second
  EXPECT_FALSE(validateGlb(rebuild(file.doc, bin)).empty()) << "times not increasing";
}

TEST(Tessellation, RoundShapesHaveOutwardUnitNormals) {
  for (const Shape& shape : {Shape::sphere(30), Shape::capsule(20, 100), Shape::cylinder(25, 80)}) {
    const SurfaceMesh m = tessellate(shape, 16);
    ASSERT_FALSE(m.indices.empty());
    EXPECT_EQ(m.indices.size() % 3, 0u);
    for (std::size_t i = 0; i < m.positions_mm.size(); ++i) {
      EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-5f);
    }
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const Eigen::Vector3f a = m.positions_mm[m.indices[t]], b = m.positions_mm[m.indices[t + 1]],
                            c = m.positions_mm[m.indices[t + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a);
      ASSERT_GT(n.norm(), 0.0f) << shapeTypeName(shape.type) << " has a degenerate triangle";
      EXPECT_GT(n.dot((a + b + c) / 3.0f), 0.0f)
          << shapeTypeName(shape.type) << " triangle " << t / 3 << " faces inward";
    }
  }
}

TEST(Tessellation, ShapesKeepTheirExtent) {
  const auto extent = [](const SurfaceMesh& m) {
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9f);
    for (const auto& p : m.positions_mm) hi = hi.cwiseMax(p.cwiseAbs());
    return hi;
  };
  EXPECT_TRUE(extent(tessellate(Shape::box({10, 20, 30}))).isApprox(Eigen::Vector3f(5, 10, 15)));
  EXPECT_NEAR(extent(tessellate(Shape::capsule(20, 100)))[2], 70.0f, 1e-4f);  // length between centres + radius
  EXPECT_NEAR(extent(tessellate(Shape::cylinder(20, 100)))[2], 50.0f, 1e-4f);
  EXPECT_NEAR(extent(tessellate(Shape::sphere(20)))[0], 20.0f, 1e-4f);
  EXPECT_EQ(tessellate(Shape::box({1, 1, 1})).indices.size(), 36u);
}

}  // namespace
}  // namespace narrowgap
