// Cross-backend agreement: the fcl and ode plugin files, the default manikin
// in the engine bay of configs/studies/engine_bay_pipes.yaml, random joint
// configurations with the right hand near the gap. Signed distances of
// separated shapes agree within the ode backend's stated tolerance (1e-5 mm,
// the conformance parameter); overlapping shapes overlap in both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "narrowgap/conformance/collision_suite.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/kinematics.h"
#include "narrowgap/study/study.h"

namespace narrowgap {
namespace {

constexpr double kTolerance_mm = 1e-5;  // the ode conformance parameter

struct TwoBackends {
  Study study;
  std::shared_ptr<const ManikinModel> model;
  std::unique_ptr<CollisionWorld> fcl;
  std::unique_ptr<CollisionWorld> ode;
  Eigen::VectorXd q_standing;
  int hand_shape = -1;  // a shape of the right hand, moved to the gap
};

TwoBackends makeSetup() {
  TwoBackends s;
  s.study = loadStudy(std::filesystem::path(NARROWGAP_SOURCE_DIR) / "configs/studies/engine_bay_pipes.yaml");
  s.model = buildDefaultManikin(s.study.manikin.stature_mm.value_or(1755.0));
  auto scene = std::make_shared<SceneGeometry>(s.study.scene);
  const CollisionSetup setup{scene, std::shared_ptr<const BodyGeometry>(s.model, &s.model->body)};
  s.fcl = conformance::loadCollisionFactory(NARROWGAP_FCL_PLUGIN_FILE)(setup);
  s.ode = conformance::loadCollisionFactory(NARROWGAP_ODE_PLUGIN_FILE)(setup);
  s.q_standing = standingConfiguration(*s.model, Eigen::Vector2d::Zero(), 0.0);
  const auto& hand = s.model->hand(Side::kRight).hand_shapes;
  if (!hand.empty()) s.hand_shape = hand.back();
  return s;
}

// A random configuration near the standing one, translated so that the hand
// shape sits within `spread_mm` of the goal p_G.
std::vector<Eigen::Isometry3d> randomPosesNearGap(const TwoBackends& s, std::mt19937& rng, double spread_mm) {
  const ManikinModel& model = *s.model;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q = s.q_standing;
  const Eigen::VectorXd lo = model.lowerLimits();
  const Eigen::VectorXd hi = model.upperLimits();
  for (int i = 0; i < model.dof(); ++i) {
    if (model.links[i].type != JointType::kRevolute) continue;
    q[i] = std::clamp(q[i] + 0.4 * unit(rng), lo[i], hi[i]);
  }
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  updateShapes(model, data);
  const Eigen::Vector3d offset = s.study.task.goal_mm + spread_mm * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) -
                                 data.X_WS[s.hand_shape].translation();
  for (auto& X : data.X_WS) X.translation() += offset;
  return data.X_WS;
}

TEST(FclOdeAgreement, SignedDistancesSphereAndSegmentTestsAgreeNearTheGap) {
  TwoBackends s = makeSetup();
  ASSERT_GE(s.hand_shape, 0) << "the default manikin has no right hand shapes";
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int separated = 0;
  int overlapping = 0;
  int near_gap = 0;  // separated shapes within 20 mm of an obstacle
  double worst = 0.0;
  std::vector<ShapeDistance> a, b;
  for (int k = 0; k < 12; ++k) {
    const auto X = randomPosesNearGap(s, rng, k < 6 ? 15.0 : 80.0);
    s.fcl->setBodyPoses(X);
    s.ode->setBodyPoses(X);
    for (double limit : {std::numeric_limits<double>::infinity(), 20.0}) {
      DistanceQuery query;
      query.max_distance_mm = limit;
      s.fcl->bodyDistances(query, a);
      s.ode->bodyDistances(query, b);
      std::vector<const ShapeDistance*> by_shape(X.size(), nullptr);
      for (const auto& d : b) by_shape[d.shape] = &d;
      for (const auto& d : a) {
        const ShapeDistance* o = by_shape[d.shape];
        if (!o) {
          EXPECT_GT(d.distance_mm, limit - kTolerance_mm) << "pose " << k << " shape " << d.shape << " missing in ode";
          continue;
        }
        if (d.distance_mm > kTolerance_mm || o->distance_mm > kTolerance_mm) {
          EXPECT_NEAR(o->distance_mm, d.distance_mm, kTolerance_mm) << "pose " << k << " shape " << d.shape;
          worst = std::max(worst, std::abs(o->distance_mm - d.distance_mm));
          ++separated;
          if (d.distance_mm < 20.0) ++near_gap;
        } else {
          EXPECT_LE(o->distance_mm, kTolerance_mm) << "pose " << k << " shape " << d.shape << " overlaps in fcl only";
          ++overlapping;
        }
      }
      EXPECT_LE(b.size(), a.size() + 0) << "pose " << k << ": ode reports shapes fcl does not";
      const ShapeDistance ma = s.fcl->minBodyDistance(query);
      const ShapeDistance mb = s.ode->minBodyDistance(query);
      if (std::isfinite(ma.distance_mm) && ma.distance_mm > kTolerance_mm) {
        EXPECT_NEAR(mb.distance_mm, ma.distance_mm, kTolerance_mm) << "pose " << k;
      } else if (std::isfinite(ma.distance_mm)) {
        EXPECT_LE(mb.distance_mm, kTolerance_mm) << "pose " << k;
      } else {
        EXPECT_TRUE(std::isinf(mb.distance_mm)) << "pose " << k;
      }
    }
    // Sphere tests and segments around the gap.
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d p = s.study.task.goal_mm + 40.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      const Eigen::Vector3d q = p + 60.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      const double r = 5.0 + 5.0 * (1.0 + unit(rng));
      const double da = s.fcl->sphereDistance(p, r);
      const double db = s.ode->sphereDistance(p, r);
      if (da > kTolerance_mm || db > kTolerance_mm) {
        EXPECT_NEAR(db, da, kTolerance_mm) << "sphere at " << p.transpose();
      } else {
        EXPECT_LE(db, kTolerance_mm);
      }
      if (std::abs(da) > kTolerance_mm) {
        EXPECT_EQ(s.ode->sphereFree(p, r), s.fcl->sphereFree(p, r)) << p.transpose();
      }
      EXPECT_EQ(s.ode->segmentHits(p, q), s.fcl->segmentHits(p, q)) << p.transpose() << " to " << q.transpose();
    }
  }
  EXPECT_GT(separated, 200) << "too few separated shapes compared";
  EXPECT_GT(near_gap, 20) << "too few shapes near the obstacles: the poses are not near the gap";
  EXPECT_GT(overlapping + near_gap, 0);
  RecordProperty("max_difference_mm", std::to_string(worst));
  RecordProperty("separated", std::to_string(separated));
  RecordProperty("near_obstacles", std::to_string(near_gap));
  RecordProperty("overlapping", std::to_string(overlapping));
  std::printf("fcl vs ode: %d separated (%d within 20 mm), %d overlapping, max |difference| %.3g mm\n", separated,
              near_gap, overlapping, worst);
}

}  // namespace
}  // namespace narrowgap
