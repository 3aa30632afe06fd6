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

TEST(DubinsPlant, BangBangDisturbanceIsAppliedAtTheBounds) {
  // Straight ahead at 1 m/s: between two observations (the plant reports every grid point and
  // every switch, so none straddles one) the heading turns at exactly e and the robot covers the
  // chord of an arc of length (1 + d) dt. Each observed piece must show |e| = du and |d| = dv:
  // a plant that applied no disturbance, or one inside the bounds, fails here.
  const double dv = 0.02, du = 0.02, period = 0.01;
  DisturbanceSource d({dv, du}, DisturbanceMode::kBangBang, 3, period);
  DubinsPlant p(Eigen::Vector3d(0, 0, 0), std::move(d));
  ASSERT_TRUE(p.submit({1.0, 0.0, 0.0, 5.0}));
  double t_prev = 0.0;
  Eigen::Vector3d x_prev = p.state();
  int pieces = 0, turning_left = 0, speeding = 0;
  p.advance_to(1.0, [&](double t, const Eigen::Vector3d& x) {
    const double dt = t - t_prev;
    if (dt > 1e-4) {  // skip slivers at coinciding grid points and switches
      const double dtheta = x[2] - x_prev[2];
      const double e = dtheta / dt;
      const double arc = (x - x_prev).head<2>().norm() / DubinsCar::sinc(dtheta / 2);
      const double d_applied = arc / dt - 1.0;
      EXPECT_NEAR(std::fabs(e), du, 1e-9) << "at t = " << t;
      EXPECT_NEAR(std::fabs(d_applied), dv, 1e-9) << "at t = " << t;
      ++pieces;
      turning_left += e > 0;
      speeding += d_applied > 0;
    }
    t_prev = t;
    x_prev = x;
  });
  EXPECT_GE(pieces, 1000);  // the 1 ms grid
  // Both signs of both, so the disturbance switches (100 redraws of a random corner).
  EXPECT_GT(turning_left, pieces / 5);
  EXPECT_LT(turning_left, pieces * 4 / 5);
  EXPECT_GT(speeding, pieces / 5);
  EXPECT_LT(speeding, pieces * 4 / 5);
  // And the end state is not the undisturbed one: |theta| <= 0.02 with theta != 0.
  EXPECT_LE(std::fabs(p.state()[2]), du * 1.0 + 1e-12);
  EXPECT_GT((p.state() - DubinsCar::flow<double>(Eigen::Vector3d::Zero(), 1.0, 0.0, 1.0)).norm(),
            1e-6);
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
