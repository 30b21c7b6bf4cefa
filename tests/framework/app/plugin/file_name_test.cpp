// The plugin file naming convention, libnarrowgap_<kind>_<name>.so.
#include <gtest/gtest.h>

#include "plugin_file_name.h"

namespace narrowgap::detail {
namespace {

TEST(PluginFileName, ReadsKindAndName) {
  const auto fcl = parsePluginFileName("libnarrowgap_collision_fcl.so");
  ASSERT_TRUE(fcl);
  EXPECT_EQ(fcl->kind, PluginKind::kCollision);
  EXPECT_EQ(fcl->name, "fcl");
  const auto grid = parsePluginFileName("libnarrowgap_planner_grid.so");
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->kind, PluginKind::kPlanner);
  EXPECT_EQ(grid->name, "grid");
  const auto ik = parsePluginFileName("libnarrowgap_ik_damped-least_squares2.so");
  ASSERT_TRUE(ik);
  EXPECT_EQ(ik->kind, PluginKind::kIk);
  EXPECT_EQ(ik->name, "damped-least_squares2");
}

TEST(PluginFileName, TheShippedPluginsFollowIt) {
  for (const char* file : {"libnarrowgap_collision_fcl.so", "libnarrowgap_collision_ode.so", "libnarrowgap_ik_ceres.so",
                           "libnarrowgap_ik_gradient.so", "libnarrowgap_planner_ompl.so"}) {
    EXPECT_TRUE(parsePluginFileName(file)) << file;
  }
}

TEST(PluginFileName, RefusesEverythingElse) {
  for (const char* file :
       {"libnarrowgap_framework.so", "libnarrowgap_collision_.so", "libnarrowgap_collision.so", "libnarrowgap_.so",
        "libnarrowgap_collision_fcl.so.0", "libnarrowgap_collision_fcl.so.bak", "narrowgap_collision_fcl.so",
        "libnarrowgap_Collision_fcl.so", "libnarrowgap_collision_f c l.so", "libnarrowgap_collision_fcl.dylib",
        "libnarrowgap_test_dummy_collision.so", "libc.so", "libnarrowgap_ik_a.b.so", ""}) {
    EXPECT_FALSE(parsePluginFileName(file)) << file;
  }
}

}  // namespace
}  // namespace narrowgap::detail
