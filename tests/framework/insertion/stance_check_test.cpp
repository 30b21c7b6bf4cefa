// The planner's own check of a motion's stance (trim_and_improve.h's
// checkStance, internal to the insertion library): the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "narrowgap/insertion/backends.h"
#include "narrowgap/insertion/insertion_planner.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "trim_and_improve.h"

namespace narrowgap::insertion_internal {
namespace {

// A motion that goes into the floor is not a success, and says which link,
// how deep and where: the whole manikin lowered by 200 mm at one
// configuration puts its shanks below the floor (its feet do not count).
TEST(StanceCheck, AMotionIntoTheFloorIsNoSuccess) {
  const auto model = buildDefaultManikin(1755.0);
  Motion m;
  const Eigen::VectorXd q = standingConfiguration(*model, {0, 0}, 0.0);
  Eigen::VectorXd low = q;
  low[2] -= 200.0;  // the root's vertical translation
  m.configurations = {q, low, q};
  m.collision_free = m.self_collision_free = m.inside_gap = true;
  Stance stance;
  checkStance(*model, stance, m);
  EXPECT_LT(m.floor_lowest_mm, -100.0);
  EXPECT_EQ(m.floor_index, 1);
  EXPECT_NE(m.floor_shape.find("Shank"), std::string::npos) << m.floor_shape;
  EXPECT_FALSE(m.above_floor());
  EXPECT_FALSE(m.success());
  stance.floor = false;
  checkStance(*model, stance, m);
  EXPECT_TRUE(std::isnan(m.floor_lowest_mm));
  EXPECT_TRUE(m.above_floor());
  m.configurations = {q};
  stance.floor = true;
  checkStance(*model, stance, m);
  EXPECT_GT(m.floor_lowest_mm, 0.0) << "standing, every link but the feet above the floor";
}

}  // namespace
}  // namespace narrowgap::insertion_internal
