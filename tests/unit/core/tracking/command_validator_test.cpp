// Soundness of the command check against the closed-form flow: samples from the start box, with
// disturbances (and, for interval commands, the commands) switching at random instants inside
// their bounds, must lie in the step enclosure at every grid time. Zero escapes.
#include "core/tracking/command_validator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace vtt::tracking {
namespace {

TubeBox everything() {
  TubeBox b;
  b.time = Interval(0.0, 1e9);
  b.state = entire_box<3>();
  b.flat = entire_box<4>();
  return b;
}

struct Case {
  Interval v, u;
  double horizon;
};

int escapes_for(const Case& c, std::uint64_t seed, int samples) {
  CommandValidator validator(ValidatorSettings{});
  const std::vector<TubeBox> all = {everything()};
  StateBox start;
  start << Interval(0.98, 1.02), Interval(1.98, 2.02), Interval(0.49, 0.51);
  SegmentCheck check;
  validator.check(start, 0.0, Segment{c.v, c.u, c.horizon, false}, all, check);
  EXPECT_TRUE(check.ok) << check.reason;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dv = 0.02, du = 0.02;
  int escapes = 0;
  for (int s = 0; s < samples; ++s) {
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i) {
      x[i] = start(i).lower() + unit(rng) * (start(i).upper() - start(i).lower());
    }
    double t = 0.0;
    while (t < c.horizon) {
      // A piece of random length (0.5 to 5 ms) with controls at a random corner of the bounds.
      const double len = std::min(0.0005 + 0.0045 * unit(rng), c.horizon - t);
      const double v =
          (unit(rng) < 0.5 ? c.v.lower() : c.v.upper()) * (1.0 + (unit(rng) < 0.5 ? -dv : dv));
      const double u = (unit(rng) < 0.5 ? c.u.lower() : c.u.upper()) + (unit(rng) < 0.5 ? -du : du);
      for (int g = 1; g <= 5; ++g) {
        const double tg = t + len * g / 5.0;
        const Eigen::Vector3d xg = DubinsCar::flow<double>(x, v, u, tg - t);
        bool inside = false;
        for (const TimedStateBox& b : check.steps) {
          inside = inside || (b.time.contains(tg) && contains(b.box, xg));
        }
        escapes += inside ? 0 : 1;
      }
      x = DubinsCar::flow<double>(x, v, u, len);
      t += len;
    }
    escapes += contains(check.end, x) ? 0 : 1;
  }
  return escapes;
}

TEST(CommandValidator, PointCommandWithSwitchingDisturbancesNeverEscapes) {
  EXPECT_EQ(escapes_for({Interval(0.6), Interval(-0.8), 0.1}, 1, 3000), 0);
  EXPECT_EQ(escapes_for({Interval(1.0), Interval(1.0), 0.1}, 2, 3000), 0);
}

TEST(CommandValidator, IntervalCommandsSwitchingAtRandomNeverEscape) {
  // The uncertain prefix: any of two commands or the brake, switching at unknown instants.
  EXPECT_EQ(escapes_for({Interval(0.0, 0.6), Interval(-0.5, 0.3), 0.04}, 3, 3000), 0);
}

TEST(CommandValidator, HeadingHeldByASwitchingTurnErrorNeverEscapes) {
  // The sharpest time-varying case for a straight command (u = 0): from a heading below zero the
  // turn-rate error first turns the robot to heading 0 (e = +du) and then chatters to hold it
  // there (e = 0), at the highest speed (d = +dv): x grows faster than under any constant
  // (d, e). (Measured: at this horizon the boxes are wide enough that even the constant-parameter
  // mode holds these samples; tests/unit/core/ode/integrator_inclusion_soundness_test.cpp has a
  // case that separates the two modes. This test guards the tracker's own settings.)
  CommandValidator validator(ValidatorSettings{});
  const std::vector<TubeBox> all = {everything()};
  StateBox start;
  start << Interval(-0.02, 0.02), Interval(-0.02, 0.02), Interval(-0.01, 0.01);
  const double v = 1.0, dv = 0.02, du = 0.02, horizon = 1.0;
  SegmentCheck check;
  validator.check(start, 0.0, Segment{Interval(v), Interval(0.0), horizon, false}, all, check);
  ASSERT_TRUE(check.ok) << check.reason;
  int escapes = 0;
  for (double th0 : {-0.01, -0.0075, -0.005, -0.0025}) {
    const double t_turn = -th0 / du;  // time to reach heading 0 at e = +du
    for (int k = 1; k <= 100; ++k) {
      const double t = horizon * k / 100.0;
      const double vs = v * (1 + dv);
      Eigen::Vector3d x =
          DubinsCar::flow<double>(Eigen::Vector3d(0.02, 0.0, th0), vs, du, std::min(t, t_turn));
      if (t > t_turn) x = DubinsCar::flow<double>(x, vs, 0.0, t - t_turn);  // heading held at 0
      bool inside = false;
      for (const TimedStateBox& b : check.steps) {
        inside = inside || (b.time.contains(t) && contains(b.box, x));
      }
      escapes += inside ? 0 : 1;
    }
  }
  EXPECT_EQ(escapes, 0);
}

TEST(CommandValidator, RejectsBadSettings) {
  ValidatorSettings s;
  s.speed_disturbance = -0.1;
  EXPECT_THROW(CommandValidator{s}, std::invalid_argument);
}

}  // namespace
}  // namespace vtt::tracking
