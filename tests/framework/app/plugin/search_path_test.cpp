// The default search path: build tree, install tree, NARROWGAP_PLUGIN_PATH.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "plugin_test_support.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;

TEST(SearchPath, StartsWithTheBuildTreeAndListsEachFolderOnce) {
  test::ScopedEnv env("NARROWGAP_PLUGIN_PATH", std::nullopt);
  const auto folders = PluginRegistry::defaultSearchPath();
  ASSERT_FALSE(folders.empty());
  EXPECT_EQ(folders.front(), fs::weakly_canonical(NARROWGAP_TEST_BUILD_PLUGIN_DIR));
  // In the build tree, the folder next to the framework library is the same one.
  EXPECT_EQ(folders.size(), 1u);
}

TEST(SearchPath, AppendsNarrowgapPluginPathInOrderWithoutDuplicatesOrEmptyEntries) {
  test::TempDir a;
  test::TempDir b;
  const std::string value = a.path().string() + ":" + b.path().string() + "::" + a.path().string() + "/:";
  test::ScopedEnv env("NARROWGAP_PLUGIN_PATH", value);
  const auto folders = PluginRegistry::defaultSearchPath();
  ASSERT_GE(folders.size(), 2u);
  EXPECT_EQ(folders[folders.size() - 2], a.path());
  EXPECT_EQ(folders.back(), b.path());
  for (const auto& f : folders) EXPECT_EQ(std::count(folders.begin(), folders.end(), f), 1) << f;
}

TEST(SearchPath, DiscoverDefaultHonoursNarrowgapPluginPath) {
  {
    test::ScopedEnv env("NARROWGAP_PLUGIN_PATH", std::nullopt);
    EXPECT_EQ(PluginRegistry::discoverDefault().find(PluginKind::kPlanner, "dummy"), nullptr);
  }
  test::ScopedEnv env("NARROWGAP_PLUGIN_PATH", test::fixtureDir().string());
  const PluginRegistry registry = PluginRegistry::discoverDefault();
  const LoadedPlugin* p = registry.find(PluginKind::kPlanner, "dummy");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->file, test::fixtureFile("planner_dummy"));
}

}  // namespace
}  // namespace narrowgap
