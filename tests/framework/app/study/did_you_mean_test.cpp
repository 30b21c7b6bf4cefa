// The one spelling helper behind every "did you mean" (study keys and values,
// plugin names).
#include <gtest/gtest.h>

#include "did_you_mean.h"

namespace narrowgap::detail {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(editDistance("fcl", "fcl"), 0);
  EXPECT_EQ(editDistance("fcll", "fcl"), 1);
  EXPECT_EQ(editDistance("fl", "fcl"), 1);
  EXPECT_EQ(editDistance("fxl", "fcl"), 1);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("", "ode"), 3);
  EXPECT_EQ(editDistance("FCL", "fcl"), 3);  // case counts here; closestMatch forgives it
}

TEST(EditDistance, IsSymmetric) { EXPECT_EQ(editDistance("gradient", "ceres"), editDistance("ceres", "gradient")); }

TEST(ClosestMatch, PicksTheClosestWithinTheBudget) {
  const std::vector<std::string> names = {"fcl", "ode"};
  EXPECT_EQ(closestMatch("fcll", names), "fcl");
  EXPECT_EQ(closestMatch("od", names), "ode");
  EXPECT_EQ(closestMatch("bullet-physics", names), "");
  EXPECT_EQ(closestMatch("x", {}), "");
}

TEST(ClosestMatch, ACaseOnlyDifferenceIsOneEditWhateverTheLength) {
  EXPECT_EQ(closestMatch("FCL", {"fcl", "ode"}), "fcl");
  EXPECT_EQ(closestMatch("Theta_Step", {"theta_step", "theta_min"}), "theta_step");
}

TEST(ClosestMatch, AllowsAThirdOfTheWordAndAtLeastTwoEdits) {
  EXPECT_EQ(closestMatch("thta_stp", {"theta_step"}), "theta_step");  // 2 edits, 8 letters
  EXPECT_EQ(closestMatch("tht_s", {"theta_step"}), "");               // 5 edits
  EXPECT_EQ(closestMatch("sigmaa", {"sigma", "seed"}), "sigma");
}

TEST(Suggestion, EndsAMessageWithTheMatchOrTheChoices) {
  EXPECT_EQ(suggestion("fcll", {"fcl", "ode"}), "; did you mean fcl?");
  EXPECT_EQ(suggestion("bullet", {"fcl", "ode"}), "; expected one of: fcl, ode");
  EXPECT_EQ(joinNames({"a", "b", "c"}), "a, b, c");
}

}  // namespace
}  // namespace narrowgap::detail
