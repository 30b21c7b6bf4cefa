// The fcl backend's cache of mesh trees (src/bvh_cache.h), through the
// plugin: a second world of the same mesh reads the file the first wrote and
// answers alike to the bit; a damaged, truncated or foreign file is built
// again and written over; off, nothing is written; an unwritable folder is no
// error; nothing but the backend's own files appears in the folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "backend_cases.h"
#include "narrowgap/conformance/collision_reference.h"

namespace narrowgap::collision_tests {
namespace {

namespace fs = std::filesystem;
const std::string kPlugin = NARROWGAP_FCL_PLUGIN_FILE;

// NARROWGAP_CACHE set to a fresh folder for one test, restored after.
class CacheFolder {
 public:
  explicit CacheFolder(const std::string& tag)
      : path_(fs::path(NARROWGAP_BINARY_DIR) / "test-out" / "fcl-cache" / (tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    const char* old = std::getenv("NARROWGAP_CACHE");
    if (old) old_ = old;
    had_ = old != nullptr;
    ::setenv("NARROWGAP_CACHE", path_.c_str(), 1);
  }
  ~CacheFolder() {
    if (had_) {
      ::setenv("NARROWGAP_CACHE", old_.c_str(), 1);
    } else {
      ::unsetenv("NARROWGAP_CACHE");
    }
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    std::error_code ec;
    if (!fs::exists(path_, ec)) return out;
    for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path());
    return out;
  }

 private:
  fs::path path_;
  std::string old_;
  bool had_ = false;
};

PluginOptions cacheEverything() {
  PluginOptions o;
  o.set("bvh_cache_min_triangles", "0");
  return o;
}

std::shared_ptr<SceneGeometry> meshScene() {
  // 12 x 25^2 = 7,500 triangles, and a second obstacle of the same mesh: one file.
  auto mesh = conformance::makeBoxMesh(Vector3d(200, 120, 80), 25);
  return sceneOf({{"block", Shape::triangleMesh(mesh), at(Vector3d::Zero())},
                  {"twin", Shape::triangleMesh(mesh), at(Vector3d(400, 0, 0))}});
}

// Signed distances of a sphere and a capsule at points in and around the meshes.
std::vector<double> answers(CollisionWorld& world) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-200, 600), yz(-120, 120);
  std::vector<double> out;
  for (int i = 0; i < 200; ++i) {
    const Vector3d p(x(rng), yz(rng), yz(rng));
    out.push_back(only(world, at(p)).distance_mm);
    out.push_back(world.sphereDistance(p, 5.0));
  }
  return out;
}

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FclBvhCache, ASecondWorldReadsTheFileAndAnswersAlike) {
  CacheFolder cache("reads");
  auto scene = meshScene();
  auto body = bodyOf({Shape::sphere(5.0)});
  const std::vector<double> built = answers(*makeWorld(kPlugin, scene, body, cacheEverything()));
  const auto files = cache.files();
  ASSERT_EQ(files.size(), 1u) << "one file for the one mesh both obstacles share";
  EXPECT_EQ(files[0].extension(), ".fcl-bvh");
  const auto written = fs::last_write_time(files[0]);
  const std::string bytes = bytesOf(files[0]);
  const std::vector<double> read = answers(*makeWorld(kPlugin, scene, body, cacheEverything()));
  EXPECT_EQ(read, built);
  // A box body goes through FCL's own box-versus-mesh queries on the tree read back.
  auto box = bodyOf({Shape::box(Vector3d(30, 20, 10))});
  const std::vector<double> box_read = answers(*makeWorld(kPlugin, scene, box, cacheEverything()));
  PluginOptions off = cacheEverything();
  off.set("bvh_cache", "false");
  EXPECT_EQ(box_read, answers(*makeWorld(kPlugin, scene, box, off)));
  EXPECT_EQ(fs::last_write_time(files[0]), written) << "a valid file is read, not written again";
  EXPECT_EQ(bytesOf(files[0]), bytes);
  EXPECT_EQ(cache.files().size(), 1u) << "no temporary left";
}

TEST(FclBvhCache, ADamagedFileIsBuiltAgainAndWrittenOver) {
  CacheFolder cache("damaged");
  auto scene = meshScene();
  auto body = bodyOf({Shape::sphere(5.0)});
  const std::vector<double> built = answers(*makeWorld(kPlugin, scene, body, cacheEverything()));
  ASSERT_EQ(cache.files().size(), 1u);
  const fs::path file = cache.files()[0];
  const std::string good = bytesOf(file);
  const auto damage = [&](const std::string& what, const std::string& bytes) {
    SCOPED_TRACE(what);
    {
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out << bytes;
    }
    EXPECT_EQ(answers(*makeWorld(kPlugin, scene, body, cacheEverything())), built);
    EXPECT_EQ(bytesOf(file), good) << "not written over";
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  damage("a flipped byte", flipped);
  damage("truncated", good.substr(0, good.size() - 9));
  damage("empty", "");
  damage("longer", good + "x");
  std::string node = good;
  // A byte inside the last tree node: the checksum no longer matches.
  node[good.size() - std::size_t{8 + 4 * 7500 + 20}] = static_cast<char>(0x7F);
  damage("a node's bytes", node);
}

TEST(FclBvhCache, OffWritesNothing) {
  CacheFolder cache("off");
  auto scene = meshScene();
  auto body = bodyOf({Shape::sphere(5.0)});
  PluginOptions off = cacheEverything();
  off.set("bvh_cache", "false");
  const std::vector<double> reference = answers(*makeWorld(kPlugin, scene, body, off));
  EXPECT_TRUE(cache.files().empty());
  ::setenv("NARROWGAP_CACHE", "off", 1);
  EXPECT_EQ(answers(*makeWorld(kPlugin, scene, body, cacheEverything())), reference);
  EXPECT_FALSE(fs::exists(cache.path()));
  EXPECT_FALSE(fs::exists("off")) << "'off' is no folder";
}

TEST(FclBvhCache, SmallMeshesAreNotCachedByDefault) {
  CacheFolder cache("small");
  auto world = makeWorld(kPlugin, meshScene(), bodyOf({Shape::sphere(5.0)}));
  EXPECT_TRUE(cache.files().empty()) << "7,500 triangles are under the default 20,000";
}

TEST(FclBvhCache, AFolderThatCannotBeWrittenIsNoError) {
  CacheFolder cache("unwritable");
  fs::create_directories(cache.path().parent_path());
  { std::ofstream(cache.path()) << "a file where the folder would be"; }
  auto scene = meshScene();
  auto body = bodyOf({Shape::sphere(5.0)});
  std::unique_ptr<CollisionWorld> world;
  ASSERT_NO_THROW(world = makeWorld(kPlugin, scene, body, cacheEverything()));
  EXPECT_GT(only(*world, at(Vector3d(0, 0, 100))).distance_mm, 0.0);
  EXPECT_EQ(bytesOf(cache.path()), "a file where the folder would be");
  fs::remove(cache.path());
}

}  // namespace
}  // namespace narrowgap::collision_tests
