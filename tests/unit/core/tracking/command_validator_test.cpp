// Soundness of the command check against the closed-form flow (long double): start states at
// every corner and on every face of the start box as well as inside it, with disturbances (and,
// for interval commands, the commands) switching at random instants, at their bounds and inside
// them, or held constant, must lie in the step enclosure at every grid time. Zero escapes.
#include "core/tracking/command_validator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../box_samples.hpp"
#include "core/tracking/tracker_settings.hpp"

namespace vtt::tracking {
namespace {

using Vec3L = Eigen::Matrix<long double, 3, 1>;

TubeBox everything() {
  TubeBox b;
  b.time = Interval(0.0, 1e9);
  b.state = entire_box<3>();
  b.flat = entire_box<4>();
  return b;
}

/// x at time t lies in the whole-step box of some step whose time contains t.
bool in_some_step(const SegmentCheck& check, long double t, const Vec3L& x, long pieces) {
  return std::ranges::any_of(check.steps, [&](const TimedStateBox& b) {
    return b.time.lower() <= t && t <= b.time.upper() && test::reference_in_box(b.box, x, pieces);
  });
}

struct Case {
  Interval v, u;
  double horizon;
};

int escapes_for(const Case& c, std::uint64_t seed, int samples) {
  CommandValidator validator(ValidatorSettings{});
  const double dv = validator.settings().disturbance.dv;
  const double du = validator.settings().disturbance.du;
  const std::vector<TubeBox> all = {everything()};
  StateBox start;
  start << Interval(0.98, 1.02), Interval(1.98, 2.02), Interval(0.49, 0.51);
  SegmentCheck check;
  validator.check(start, Segment::command(c.v, c.u, Interval(c.horizon)), all, check);
  EXPECT_TRUE(check.ok) << check.reason;
  EXPECT_GE(samples, 4 * test::boundary_samples(3));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int escapes = 0;
  for (int s = 0; s < samples; ++s) {
    // The corners and faces four times (disturbances at the bounds, inside, mixed, and held at
    // the bounds over the whole horizon), then interior points under the four patterns in turn.
    const test::RunPlan plan = test::run_plan(s, 3, 4);
    Vec3L x = test::box_sample<long double>(start, plan.sample, rng);
    const test::DisturbanceDraw how = test::draw_for_run(plan.pattern);
    const bool held = plan.pattern % 4 == 3;  // one draw for the whole horizon
    long double t = 0.0L, v = 0.0L, u = 0.0L;
    long pieces = 0;
    while (t < c.horizon) {
      // A piece of random length (0.5 to 5 ms); controls and disturbances redrawn at its start.
      const long double len = std::min<long double>(0.0005 + 0.0045 * unit(rng), c.horizon - t);
      if (!held || pieces == 0) {
        v = test::draw_in(c.v, how, rng) * (1.0L + test::draw_disturbance(dv, how, rng));
        u = test::draw_in(c.u, how, rng) + test::draw_disturbance(du, how, rng);
      }
      ++pieces;
      for (int g = 1; g <= 5; ++g) {
        const long double tg = t + len * g / 5.0L;
        escapes +=
            in_some_step(check, tg, DubinsCar::flow<long double>(x, v, u, tg - t), pieces) ? 0 : 1;
      }
      x = DubinsCar::flow<long double>(x, v, u, len);
      t += len;
    }
    escapes += test::reference_in_box(check.end, x, pieces) ? 0 : 1;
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

bool declares_every_parameter_time_varying(const IntegratorSettings& s) {
  const std::vector<int>& tv = s.time_varying_parameters;
  return std::ranges::all_of(
      std::vector<int>{DubinsCar::kSpeed, DubinsCar::kTurnRate, DubinsCar::kSpeedDisturbance,
                       DubinsCar::kTurnDisturbance},
      [&](int p) { return std::ranges::find(tv, p) != tv.end(); });
}

TEST(CommandValidator, TrackerSettingsDeclareEveryParameterTimeVarying) {
  // The plant redraws (d, e) at any instant and an interval command stands for commands that
  // switch at unknown instants: the validated check must treat all four as time-varying.
  EXPECT_TRUE(
      declares_every_parameter_time_varying(ValidatorSettings::default_integrator_settings()));
  EXPECT_TRUE(declares_every_parameter_time_varying(ValidatorSettings{}.integrator));
  EXPECT_TRUE(declares_every_parameter_time_varying(TrackerSettings{}.validator.integrator));
}

/// Escapes of the sharpest switching disturbance for x from every corner, face and some interior
/// points of a small start box, under a gentle left turn from heading theta0 < 0 at full speed
/// (d = +dv): the turn-rate error speeds the turn up (e = +du) until the heading crosses 0 and
/// slows it down (e = -du) after, so the robot runs along the x axis longer than under any
/// constant (d, e). Checked at 400 instants of a 2 s horizon.
int switching_turn_error_escapes(const ValidatorSettings& settings) {
  CommandValidator validator(settings);
  const std::vector<TubeBox> all = {everything()};
  const double v = 1.0, u = 0.1, theta0 = -0.1, horizon = 2.0;
  const double dv = settings.disturbance.dv, du = settings.disturbance.du;
  StateBox start;
  start << Interval(-0.001, 0.001), Interval(-0.001, 0.001),
      Interval(theta0 - 0.0005, theta0 + 0.0005);
  SegmentCheck check;
  validator.check(start, Segment::command(Interval(v), Interval(u), Interval(horizon)), all, check);
  EXPECT_TRUE(check.ok) << check.reason;
  if (!check.ok) return -1;
  std::mt19937_64 rng(4);
  int escapes = 0;
  for (long s = 0; s < test::boundary_samples(3) + 20; ++s) {
    const Vec3L x0 = test::box_sample<long double>(start, s, rng);
    const long double vs = v * (1.0L + dv);
    const long double t_cross = -x0(2) / (u + du);  // heading 0 at e = +du
    const Vec3L x_cross = DubinsCar::flow<long double>(x0, vs, u + du, t_cross);
    for (int k = 1; k <= 400; ++k) {
      const long double t = horizon * k / 400.0L;
      const Vec3L x = t <= t_cross ? DubinsCar::flow<long double>(x0, vs, u + du, t)
                                   : DubinsCar::flow<long double>(x_cross, vs, u - du, t - t_cross);
      escapes += in_some_step(check, t, x, 2) ? 0 : 1;
    }
  }
  return escapes;
}

TEST(CommandValidator, SwitchingTurnErrorEscapesConstantParametersButNotTheTrackersCheck) {
  // Under the tracker's settings the switching trajectory stays inside; the same check with
  // constant parameters (the integrator's default) misses it (measured: x beyond the box by up
  // to 1.5e-4 m at the end). So the zero above is a property of the settings, not of the harness.
  const ValidatorSettings tracker;
  EXPECT_EQ(switching_turn_error_escapes(tracker), 0);
  ValidatorSettings constant = tracker;
  constant.integrator.time_varying_parameters.clear();
  EXPECT_GT(switching_turn_error_escapes(constant), 0);
}

TEST(CommandValidator, RejectsBadSettings) {
  ValidatorSettings s;
  s.disturbance.dv = -0.1;
  EXPECT_THROW(CommandValidator{s}, std::invalid_argument);
}

}  // namespace
}  // namespace vtt::tracking
