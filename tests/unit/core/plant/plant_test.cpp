#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/model/dubins_car.hpp"
#include "core/plant/dubins_plant.hpp"
#include "core/plant/pose_sensor.hpp"

namespace vtt::plant {
namespace {

DisturbanceSource none() { return DisturbanceSource({0.0, 0.0}, DisturbanceMode::kNone, 1); }

TEST(DubinsPlant, FollowsTheClosedFormFlowWithoutDisturbance) {
  const Eigen::Vector3d x0(1.0, 2.0, 0.3);
  DubinsPlant p(x0, none());
  ASSERT_TRUE(p.submit({0.5, 0.4, 0.0, 10.0}));
  int observed = 0;
  p.advance_to(2.0, [&](double t, const Eigen::Vector3d& x) {
    ++observed;
    EXPECT_LT((x - DubinsCar::flow<double>(x0, 0.5, 0.4, t)).norm(), 1e-12);
  });
  EXPECT_GE(observed, 2000);
  EXPECT_LT((p.state() - DubinsCar::flow<double>(x0, 0.5, 0.4, 2.0)).norm(), 1e-12);
}

TEST(DubinsPlant, BrakesWhenTheCommandExpiresAndRejectsStaleCommands) {
  DubinsPlant p(Eigen::Vector3d(0, 0, 0), none());
  ASSERT_TRUE(p.submit({1.0, 0.0, 0.1, 0.2}));
  p.advance_to(0.05);
  EXPECT_EQ(p.state()[0], 0.0);  // braked before the start
  p.advance_to(1.0);
  EXPECT_NEAR(p.state()[0], 0.2, 1e-12);  // moved only during [0.1, 0.3)
  EXPECT_FALSE(p.command_in_force().has_value());
  EXPECT_FALSE(p.submit({1.0, 0.0, 0.5, 0.2}));  // its start is in the past
  EXPECT_FALSE(p.submit({1.0, 0.0, 2.0, 0.0}));  // no horizon
}

TEST(DubinsPlant, ALaterCommandSupersedesTheOneInForce) {
  DubinsPlant p(Eigen::Vector3d(0, 0, 0), none());
  ASSERT_TRUE(p.submit({1.0, 0.0, 0.0, 1.0}));
  ASSERT_TRUE(p.submit({0.5, 0.0, 0.2, 1.0}));
  p.advance_to(0.4);
  EXPECT_NEAR(p.state()[0], 0.2 + 0.1, 1e-12);
}

TEST(DubinsPlant, BangBangDisturbanceStaysAtTheBounds) {
  DisturbanceSource d({0.02, 0.02}, DisturbanceMode::kBangBang, 3, 0.01);
  DubinsPlant p(Eigen::Vector3d(0, 0, 0), std::move(d));
  ASSERT_TRUE(p.submit({1.0, 0.0, 0.0, 5.0}));
  p.advance_to(1.0);
  // Heading is the integral of e = +-0.02: |theta| <= 0.02 and the distance travelled in
  // [0.98, 1.02].
  EXPECT_LE(std::fabs(p.state()[2]), 0.02 + 1e-12);
  const double dist = p.state().head<2>().norm();
  EXPECT_GE(dist, 0.98 * std::cos(0.02) - 1e-12);
  EXPECT_LE(dist, 1.02 + 1e-12);
}

TEST(DisturbanceSource, AdversaryGetsTheCornerItPrefers) {
  DisturbanceSource d({0.1, 0.3}, DisturbanceMode::kAdversarial, 1, 0.1);
  d.set_adversary([](const Eigen::Vector3d& x) { return x[1]; });  // wants to go left
  const Disturbance c = d.draw(Eigen::Vector3d(0, 0, 0), 1.0, 0.0);
  EXPECT_DOUBLE_EQ(c.d, 0.1);
  EXPECT_DOUBLE_EQ(c.e, 0.3);
  DisturbanceSource no_adv({0.1, 0.3}, DisturbanceMode::kAdversarial, 1, 0.1);
  EXPECT_THROW(no_adv.draw(Eigen::Vector3d::Zero(), 1.0, 0.0), std::logic_error);
}

TEST(PoseSensor, EnclosesTheTruthWithoutCentringOnIt) {
  PoseSensor s({0.02, 0.02, 0.01}, 5);
  double max_offset = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Vector3d truth(std::sin(k) * 3.0, std::cos(k) * 7.0, 0.001 * k);
    const StateBox b = s.measure(truth);
    ASSERT_TRUE(contains(b, truth));
    EXPECT_LE(b(0).width(), 0.04 + 1e-12);  // a few ulps of outward rounding
    EXPECT_LE(b(2).width(), 0.02 + 1e-12);
    max_offset = std::max(max_offset, std::fabs(b(0).mid() - truth[0]));
  }
  EXPECT_GT(max_offset, 0.015);  // offsets fill the bounds
  EXPECT_THROW(PoseSensor({0.0, 0.02, 0.01}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::plant
