#include "core/tracking/flat_feedback.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vtt::tracking {
namespace {

TEST(FlatFeedback, RejectsGainsThatAreNotHurwitz) {
  FeedbackSettings s;
  s.k0 = 0.0;
  EXPECT_THROW(FlatFeedback{s}, std::invalid_argument);
  s.k0 = -1.0;
  EXPECT_THROW(FlatFeedback{s}, std::invalid_argument);
  s.k0 = 1.0;
  s.k1 = -0.5;  // s^2 - 0.5 s + 1 has roots with positive real part
  EXPECT_THROW(FlatFeedback{s}, std::invalid_argument);
  s.k1 = 2.0;
  EXPECT_NO_THROW(FlatFeedback{s});
  s.min_speed = 0.0;
  EXPECT_THROW(FlatFeedback{s}, std::invalid_argument);
}

TEST(FlatFeedback, OnTheReferenceOmegaIsTheFeedforward) {
  const FlatFeedback fb(FeedbackSettings{});
  FlatState x;
  x.z = {1.0, 2.0};
  x.theta = 0.3;
  x.v = 0.5;
  FlatReference r;
  r.z = x.z;
  r.dz = {0.5 * std::cos(0.3), 0.5 * std::sin(0.3)};
  r.ddz = {0.1, -0.2};
  const auto w = fb.omega(x, r);
  EXPECT_NEAR(w[0], 0.1, 1e-12);
  EXPECT_NEAR(w[1], -0.2, 1e-12);
}

TEST(FlatFeedback, ControlRecoversTheFlatInverseOnACircle) {
  // On a circle of radius R at speed V: z'' is centripetal, v' = 0, u = V / R.
  FeedbackSettings s;
  s.max_turn_rate = 10.0;
  const FlatFeedback fb(s);
  const double radius = 2.0, speed = 0.6, theta = 0.7;
  FlatState x;
  x.theta = theta;
  x.v = speed;
  x.z = {0.0, 0.0};
  FlatReference r;
  r.z = x.z;
  r.dz = {speed * std::cos(theta), speed * std::sin(theta)};
  const double a = speed * speed / radius;  // towards the centre, to the left of the heading
  r.ddz = {-a * std::sin(theta), a * std::cos(theta)};
  const Control c = fb.control(x, r, 0.02);
  EXPECT_NEAR(c.v, speed, 1e-12);
  EXPECT_NEAR(c.u, speed / radius, 1e-12);
}

TEST(FlatFeedback, TurnRateDividesByTheCompensatorState) {
  // design.md: u = (omega2 cos(theta) - omega1 sin(theta)) / v with v the compensator state (the
  // speed in force when the command is computed), not the speed integrated over the next period.
  // A large tangential omega makes the two differ by a factor 1.5 here.
  FeedbackSettings s;
  s.max_turn_rate = 10.0;
  s.max_speed = 2.0;
  const FlatFeedback fb(s);
  const FlatState x{{0.0, 0.0}, 0.0, 0.5};
  // omega = (12.5, 0.3): v' = 12.5, lateral 0.3
  const FlatReference r{x.z, {0.5, 0.0}, {12.5, 0.3}};
  const double period = 0.02;
  const Control c = fb.control(x, r, period);
  EXPECT_NEAR(c.v, 0.5 + 12.5 * period, 1e-12);
  EXPECT_NEAR(c.u, 0.3 / 0.5, 1e-12);
}

TEST(FlatFeedback, DefinedAtZeroSpeedAndClamped) {
  FeedbackSettings s;
  s.min_speed = 0.05;
  s.max_speed = 0.8;
  s.max_turn_rate = 1.2;
  const FlatFeedback fb(s);
  FlatState x;  // at rest at the origin, heading 0
  FlatReference r;
  r.z = {0.0, 5.0};  // far to the left: a huge lateral demand
  const Control c = fb.control(x, r, 0.02);
  EXPECT_TRUE(std::isfinite(c.u));
  EXPECT_DOUBLE_EQ(c.u, 1.2);
  EXPECT_GE(c.v, 0.05);
  r.z = {100.0, 0.0};  // far ahead: speed saturates
  x.v = 0.79;
  EXPECT_DOUBLE_EQ(fb.control(x, r, 0.02).v, 0.8);
}

TEST(FlatFeedback, ErrorDecaysInClosedLoopOnAStraightLine) {
  // Reference: straight line y = 0 at 0.5 m/s. Start 0.1 m off to the side; integrate the
  // Dubins car (Euler, small step) under the law and check the lateral error decays.
  const FlatFeedback fb(FeedbackSettings{});
  FlatState x;
  x.z = {0.0, 0.1};
  x.v = 0.5;
  const double dt = 0.001;
  double t = 0.0;
  for (int k = 0; k < 8000; ++k, t += dt) {
    FlatReference r;
    r.z = {0.5 * t, 0.0};
    r.dz = {0.5, 0.0};
    const Control c = fb.control(x, r, dt);
    x.v = c.v;
    x.z[0] += dt * c.v * std::cos(x.theta);
    x.z[1] += dt * c.v * std::sin(x.theta);
    x.theta += dt * c.u;
  }
  EXPECT_LT(std::fabs(x.z[1]), 1e-3);
  EXPECT_NEAR(x.z[0], 0.5 * t, 1e-2);
}

}  // namespace
}  // namespace vtt::tracking
