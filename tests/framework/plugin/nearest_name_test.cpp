// The edit distance behind "did you mean".
#include <gtest/gtest.h>

#include "nearest_name.h"

namespace narrowgap::detail {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(editDistance("fcl", "fcl"), 0u);
  EXPECT_EQ(editDistance("fcll", "fcl"), 1u);
  EXPECT_EQ(editDistance("fl", "fcl"), 1u);
  EXPECT_EQ(editDistance("fxl", "fcl"), 1u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "ode"), 3u);
  EXPECT_EQ(editDistance("FCL", "fcl"), 0u);  // case does not count
}

TEST(EditDistance, IsSymmetric) {
  EXPECT_EQ(editDistance("gradient", "ceres"), editDistance("ceres", "gradient"));
}

TEST(NearestName, PicksTheClosestWithinTheBudget) {
  const std::vector<std::string> names = {"fcl", "ode"};
  EXPECT_EQ(nearestName("fcll", names), "fcl");
  EXPECT_EQ(nearestName("od", names), "ode");
  EXPECT_EQ(nearestName("bullet-physics", names), std::nullopt);
  EXPECT_EQ(nearestName("x", {}), std::nullopt);
}

}  // namespace
}  // namespace narrowgap::detail
