#include "narrowgap/insertion/path_resampling.h"

#include <gtest/gtest.h>

#include "narrowgap/insertion/gap_region.h"

namespace narrowgap {
namespace {

TEST(PathResampling, EqualArcLengthSpacingWithExactEnds) {
  const std::vector<Eigen::Vector3d> polyline = {{0, 0, 0}, {100, 0, 0}, {100, 55, 0}};
  const auto points = resampleByArcLength(polyline, 10.0);
  ASSERT_EQ(points.size(), 17u);  // 155 mm in 16 steps of 9.6875 mm
  EXPECT_TRUE(points.front().isApprox(polyline.front()));
  EXPECT_TRUE(points.back().isApprox(polyline.back()));
  const double step = 155.0 / 16.0;
  double along = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    along += step;
    // Each point lies on the polyline at arc length i * step.
    const Eigen::Vector3d expected =
        along <= 100.0 ? Eigen::Vector3d(along, 0, 0) : Eigen::Vector3d(100, along - 100.0, 0);
    EXPECT_NEAR((points[i] - expected).norm(), 0.0, 1e-9) << i;
  }
}

TEST(PathResampling, ShortAndDegeneratePaths) {
  EXPECT_EQ(resampleByArcLength({{1, 2, 3}}, 10.0).size(), 1u);
  const auto two = resampleByArcLength({{0, 0, 0}, {3, 0, 0}}, 10.0);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two.back().x(), 3.0);
  // Repeated vertices do not produce repeated or misplaced points.
  const auto dup = resampleByArcLength({{0, 0, 0}, {0, 0, 0}, {20, 0, 0}, {20, 0, 0}}, 5.0);
  ASSERT_EQ(dup.size(), 5u);
  for (std::size_t i = 0; i < dup.size(); ++i) EXPECT_NEAR(dup[i].x(), 5.0 * i, 1e-9);
}

TEST(PathResampling, SpacingIsNeverExceeded) {
  const std::vector<Eigen::Vector3d> polyline = {{0, 0, 0}, {33, 12, 5}, {40, 80, -20}, {-10, 90, 0}};
  for (double spacing : {1.0, 7.0, 10.0, 25.0}) {
    const auto points = resampleByArcLength(polyline, spacing);
    for (std::size_t i = 1; i < points.size(); ++i) EXPECT_LE((points[i] - points[i - 1]).norm(), spacing + 1e-9);
    EXPECT_NEAR(polylineLength(points), polylineLength(polyline), 0.5 * spacing);
  }
}

TEST(GapRegion, OrientedBoxContainment) {
  GapRegion gap;
  gap.center_mm = {600, 0, 950};
  gap.size_mm = {60, 200, 18};
  EXPECT_TRUE(gapContains(gap, {600, 0, 950}));
  EXPECT_TRUE(gapContains(gap, {629, 99, 958}));
  EXPECT_FALSE(gapContains(gap, {600, 0, 960}));
  EXPECT_FALSE(gapContains(gap, {631, 0, 950}));
  gap.rpy_deg = {0, 0, 90};  // the 60 mm side now runs along y
  EXPECT_TRUE(gapContains(gap, {600, 29, 950}));
  EXPECT_FALSE(gapContains(gap, {600, 31, 950}));
  EXPECT_TRUE(gapContains(gap, {690, 0, 950}));
}

TEST(GapRegion, RpyIsFixedAxesXYZ) {
  // roll 90 then yaw 90 about fixed axes: x -> x -> y, y -> z -> z.
  const Eigen::Matrix3d R = rotationFromRpyDeg({90, 0, 90});
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

}  // namespace
}  // namespace narrowgap
