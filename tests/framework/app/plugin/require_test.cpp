// require(): unknown names are bad input with the list and a suggestion.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "narrowgap/error.h"
#include "plugin_test_support.h"

namespace narrowgap {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

InputError requireError(const PluginRegistry& registry, PluginKind kind, const std::string& name,
                        const SourceLocation& where) {
  try {
    registry.require(kind, name, where);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "require(" << name << ") did not throw";
  return InputError("", 0, "", "");
}

class RequireTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.discover({test::fixtureDir()}); }
  PluginRegistry registry_;
};

TEST_F(RequireTest, ReturnsAKnownPlugin) { EXPECT_EQ(registry_.require(PluginKind::kIk, "dummy").name, "dummy"); }

TEST_F(RequireTest, UnknownNameNamesThePlaceTheListAndTheNearestName) {
  const InputError e = requireError(registry_, PluginKind::kCollision, "dumy", {"studies/gap.yaml", 14});
  EXPECT_EQ(e.file(), "studies/gap.yaml");
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.key(), "stack.collision.plugin");
  EXPECT_THAT(e.what(), HasSubstr("studies/gap.yaml:14: stack.collision.plugin: unknown collision plugin 'dumy'; "
                                  "available: dummy; did you mean dummy?"));
  // The fixture folder holds refused files too: say so, a likelier cause than a typo.
  EXPECT_THAT(e.what(), HasSubstr("refused; see `narrowgap plugins`"));
}

TEST_F(RequireTest, NoSuggestionForANameFarFromEveryPlugin) {
  const InputError e = requireError(registry_, PluginKind::kPlanner, "bit-star-informed", {});
  EXPECT_EQ(e.key(), "stack.planner.plugin");
  EXPECT_THAT(e.what(), HasSubstr("available: dummy"));
  EXPECT_THAT(e.what(), Not(HasSubstr("did you mean")));
}

TEST_F(RequireTest, AWhereWithoutLineIsAFile) {
  const InputError e = requireError(registry_, PluginKind::kIk, "x", {"study.yaml", 0});
  EXPECT_EQ(e.file(), "study.yaml");
  EXPECT_EQ(e.line(), 0);
}

TEST(Require, EmptyRegistrySaysNothingWasFound) {
  const PluginRegistry registry;
  const InputError e = requireError(registry, PluginKind::kCollision, "fcl", {});
  EXPECT_THAT(e.what(), HasSubstr("no collision plugins were found"));
}

}  // namespace
}  // namespace narrowgap
