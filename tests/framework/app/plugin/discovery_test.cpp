// Discovery: which fixture libraries are loaded and why the others are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plugin_test_support.h"

namespace narrowgap {
namespace {

using test::findRefused;
using test::fixtureFile;
using ::testing::HasSubstr;

std::string apiText(unsigned major, unsigned minor) { return std::to_string(major) + "." + std::to_string(minor); }

class DiscoveryTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.discover({test::fixtureDir(), test::shadowDir()}); }

  std::string reasonFor(const std::filesystem::path& file) const {
    const RefusedPlugin* r = findRefused(registry_, file);
    return r != nullptr ? r->reason : "<not refused: " + file.string() + ">";
  }

  PluginRegistry registry_;
};

TEST_F(DiscoveryTest, LoadsOneValidPluginPerKind) {
  for (PluginKind kind : {PluginKind::kCollision, PluginKind::kIk, PluginKind::kPlanner}) {
    const LoadedPlugin* p = registry_.find(kind, "dummy");
    ASSERT_NE(p, nullptr) << pluginKindName(kind);
    EXPECT_EQ(p->kind, kind);
    EXPECT_EQ(p->version, "1.0.0");
    EXPECT_THAT(p->summary, HasSubstr("test fixture"));
    EXPECT_NE(p->descriptor, nullptr);
  }
  EXPECT_EQ(registry_.find(PluginKind::kCollision, "dummy")->file, fixtureFile("collision_dummy"));
  EXPECT_EQ(registry_.plugins().size(), 3u);
  EXPECT_EQ(registry_.names(PluginKind::kIk), std::vector<std::string>{"dummy"});
}

TEST_F(DiscoveryTest, RefusesAnotherApiMajorBeforeReadingFurther) {
  const std::string host = apiText(NARROWGAP_API_VERSION_MAJOR, NARROWGAP_API_VERSION_MINOR);
  EXPECT_EQ(reasonFor(fixtureFile("collision_api_two")),
            "built against plugin API " + apiText(2, NARROWGAP_API_VERSION_MINOR) + ", this host speaks " + host);
}

TEST_F(DiscoveryTest, RefusesANewerMinor) {
  EXPECT_THAT(reasonFor(fixtureFile("collision_newer_minor")),
              HasSubstr("built against plugin API " + apiText(NARROWGAP_API_VERSION_MAJOR, 99) + ", newer than"));
}

TEST_F(DiscoveryTest, RefusesAnUnknownKind) {
  EXPECT_THAT(reasonFor(fixtureFile("collision_odd_kind")), HasSubstr("unknown kind 7"));
}

TEST_F(DiscoveryTest, RefusesADescriptorWithoutTheFactoryOfItsKind) {
  EXPECT_EQ(reasonFor(fixtureFile("collision_no_factory")),
            "collision plugin 'no_factory' has no create_collision factory");
}

TEST_F(DiscoveryTest, RefusesALibraryWithoutTheEntryPoint) {
  EXPECT_THAT(reasonFor(fixtureFile("collision_plain")),
              HasSubstr("no entry point " NARROWGAP_PLUGIN_ENTRY_POINT_NAME));
}

TEST_F(DiscoveryTest, RefusesALaterDuplicateAsShadowed) {
  const auto again = std::filesystem::weakly_canonical(test::shadowDir() / "libnarrowgap_collision_dummy.so");
  EXPECT_EQ(reasonFor(again), "collision plugin 'dummy' is shadowed by " + fixtureFile("collision_dummy").string());
  EXPECT_EQ(registry_.find(PluginKind::kCollision, "dummy")->version, "1.0.0");  // the first one wins
}

TEST_F(DiscoveryTest, RefusedPluginsAreNotListed) {
  for (const char* name : {"api_two", "newer_minor", "odd_kind", "no_factory"}) {
    for (const auto& p : registry_.plugins()) EXPECT_NE(p.name, name);
  }
}

TEST_F(DiscoveryTest, RefusesAFileWhoseNameAnnouncesAnotherPlugin) {
  EXPECT_EQ(reasonFor(fixtureFile("ik_mismatch")),
            "its file name announces ik plugin 'mismatch' but it holds collision plugin 'dummy'");
}

TEST(Discovery, RefusesATextFileNamedLikeAPluginBeforeDlopen) {
  test::TempDir dir;
  const auto file = test::writeNotALibrary(dir.path());
  PluginRegistry registry;
  registry.discover({dir.path()});
  ASSERT_EQ(registry.refused().size(), 1u);
  EXPECT_EQ(registry.refused()[0].file, file);
  EXPECT_THAT(registry.refused()[0].reason, HasSubstr("not an ELF shared library"));
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(Discovery, LooksOnlyAtFilesNamedByTheConvention) {
  test::TempDir dir;
  // Real libraries under other names: none may be loaded, or even listed.
  for (const char* name :
       {"libnarrowgap_test_dummy.so", "libnarrowgap_framework.so", "libother.so", "libnarrowgap_ik_.so",
        "libnarrowgap_ik_dummy.so.1", "narrowgap_ik_dummy.so", "libnarrowgap_ik_du mmy.so"}) {
    std::filesystem::copy_file(fixtureFile("ik_dummy"), dir.path() / name);
  }
  std::filesystem::copy_file(fixtureFile("ik_dummy"), dir.path() / "libnarrowgap_ik_dummy.so");
  PluginRegistry registry;
  registry.discover({dir.path()});
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0].file, dir.path() / "libnarrowgap_ik_dummy.so");
  EXPECT_TRUE(registry.refused().empty()) << registry.refused()[0].file << ": " << registry.refused()[0].reason;
}

TEST(Discovery, LoadOfAFileNotNamedByTheConventionIsRefused) {
  PluginRegistry registry;
  registry.load(fixtureFile("ik_dummy"));
  test::TempDir dir;
  std::filesystem::copy_file(fixtureFile("ik_dummy"), dir.path() / "libdummy.so");
  registry.load(dir.path() / "libdummy.so");
  EXPECT_EQ(registry.plugins().size(), 1u);
  ASSERT_EQ(registry.refused().size(), 1u);
  EXPECT_THAT(registry.refused()[0].reason, HasSubstr("not named libnarrowgap_<kind>_<name>.so"));
}

TEST(Discovery, LoadingTheSameFileTwiceOrThroughALinkKeepsOnePlugin) {
  test::TempDir dir;
  std::filesystem::create_symlink(fixtureFile("ik_dummy"), dir.path() / "libnarrowgap_ik_link.so");
  PluginRegistry registry;
  registry.load(fixtureFile("ik_dummy"));
  registry.load(fixtureFile("ik_dummy"));
  registry.discover({dir.path(), test::fixtureDir()});
  EXPECT_EQ(registry.names(PluginKind::kIk), std::vector<std::string>{"dummy"});
  for (const auto& r : registry.refused()) EXPECT_THAT(r.reason, ::testing::Not(HasSubstr("shadowed"))) << r.file;
}

TEST(Discovery, SkipsMissingFoldersAndFilesThatAreNotSo) {
  test::TempDir dir;
  std::ofstream(dir.path() / "README.txt") << "not a plugin";
  std::filesystem::create_directory(dir.path() / "libnarrowgap_ik_folder.so");
  PluginRegistry registry;
  registry.discover({dir.path() / "does-not-exist", dir.path()});
  EXPECT_TRUE(registry.plugins().empty());
  EXPECT_TRUE(registry.refused().empty());
}

TEST(Discovery, LoadOfAMissingFileIsRefusedNotThrown) {
  test::TempDir dir;
  PluginRegistry registry;
  EXPECT_NO_THROW(registry.load(dir.path() / "libnarrowgap_ik_missing.so"));
  ASSERT_EQ(registry.refused().size(), 1u);
  EXPECT_THAT(registry.refused()[0].reason, HasSubstr("cannot open: No such file"));
}

}  // namespace
}  // namespace narrowgap
