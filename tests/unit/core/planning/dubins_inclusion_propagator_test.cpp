// Soundness of the closed-form differential-inclusion enclosure against an independent
// reference: the exact Dubins flow (DubinsCar::flow, long double) under piecewise-constant
// disturbances redrawn every 5 ms (at the bounds, inside them, or mixed), from every corner and
// face of the start box and from inside it. Zero escapes is the only pass.
#include "core/planning/dubins_inclusion_propagator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../box_samples.hpp"
#include "core/model/dubins_car.hpp"

namespace vtt::planning {
namespace {

using Vec3L = Eigen::Matrix<long double, 3, 1>;

StateBox box_around(double x, double y, double th, double rx, double ry, double rth) {
  StateBox b;
  b << Interval(x - rx, x + rx), Interval(y - ry, y + ry), Interval(th - rth, th + rth);
  return b;
}

TEST(EncloseDubinsFlow, HoldsTheExactFlowAndTheDoubleNominal) {
  // Against the closed form in long double, over turn rates that make the chord form and the
  // closed form differ (straight, gentle, |u t / 2| above 1); the enclosure stays a few ulps wide.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-20, 20), th(-50, 50), u(-2, 2), t(0, 3);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d x0(pos(rng), pos(rng), th(rng));
    const Control c{0.2 + std::fabs(u(rng)) / 2, k % 10 == 0 ? 0.0 : u(rng)};
    const double dt = t(rng);
    const StateBox e = enclose_dubins_flow(x0, c, dt);
    const Vec3L exact = DubinsCar::flow<long double>(x0.cast<long double>(), c.v, c.u, dt);
    const Eigen::Vector3d nominal = dubins_nominal_flow(x0, c, dt);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(static_cast<long double>(e(i).lower()), exact(i)) << k << " " << i;
      EXPECT_GE(static_cast<long double>(e(i).upper()), exact(i)) << k << " " << i;
      EXPECT_LT(std::fabs(nominal(i) - e(i).mid()), 1e-12) << k << " " << i;
      EXPECT_LT(e(i).width(), 1e-12) << k << " " << i;
    }
  }
}

TEST(SincSmall, EnclosesSincOnAGrid) {
  for (int i = -1000; i <= 1000; ++i) {
    const double w = i / 1000.0;
    const long double exact = w == 0 ? 1.0L : std::sin(static_cast<long double>(w)) / w;
    const Interval s = sinc_small(Interval(w));
    EXPECT_LE(static_cast<long double>(s.lower()), exact) << w;
    EXPECT_GE(static_cast<long double>(s.upper()), exact) << w;
    EXPECT_LT(s.width(), 1e-3) << w;  // the w^6/5040 term: <= 2e-4 on |w| <= 1
  }
  const Interval range = sinc_small(Interval(-0.5, 1.0));
  EXPECT_LE(range.lower(), std::sin(1.0) / 1.0);
  EXPECT_GE(range.upper(), 1.0);
}

struct Case {
  double v, u, step;
  int steps;
};

// Simulates run `run` of the start box (test::run_plan: corners and faces under each disturbance
// pattern, then interior points) with (d, e) redrawn every `period` seconds; checks each step's
// boxes at 4 instants per piece and at the step ends. Returns the number of escapes.
int escapes_for(const DubinsInclusionPropagator& prop, const StateBox& start, Control c,
                double step, int steps, std::mt19937_64& rng, long run) {
  std::vector<StepEnclosure> enc;
  prop.propagate(start, c, step, steps, [&](const StepEnclosure& s) {
    enc.push_back(s);
    return true;
  });
  EXPECT_EQ(static_cast<int>(enc.size()), steps);
  const double period = 0.005, dv = 0.02, du = 0.02;
  const test::RunPlan plan = test::run_plan(run, 3, 3);
  const test::DisturbanceDraw how = test::draw_for_run(plan.pattern);
  Vec3L x = test::box_sample<long double>(start, plan.sample, rng);
  int escapes = 0;
  long pieces = 0;
  const int per_step = static_cast<int>(std::lround(step / period));
  for (int k = 0; k < steps; ++k) {
    for (int j = 0; j < per_step; ++j, ++pieces) {
      const long double v = c.v * (1.0L + test::draw_disturbance(dv, how, rng));
      const long double u = c.u + test::draw_disturbance(du, how, rng);
      for (int q = 1; q <= 4; ++q) {  // inside the piece too, not only at switches
        const Vec3L xq = DubinsCar::flow<long double>(x, v, u, period * q / 4.0L);
        if (!test::reference_in_box(enc[k].over_step, xq, pieces + 1)) ++escapes;
      }
      x = DubinsCar::flow<long double>(x, v, u, period);
    }
    if (!test::reference_in_box(enc[k].at_end, x, pieces)) ++escapes;
  }
  return escapes;
}

TEST(DubinsInclusionPropagator, MonteCarloNeverEscapes) {
  const DubinsInclusionPropagator prop({0.02, 0.02});
  std::mt19937_64 rng(42);
  const std::vector<Case> cases = {{1.0, 1.0, 0.25, 4}, {1.0, -1.0, 0.25, 4}, {0.6, 0.0, 0.25, 4},
                                   {0.2, 0.5, 0.5, 6},  {1.0, 0.3, 0.1, 10},  {0.6, -0.5, 0.25, 8}};
  int total = 0, runs = 0;
  for (const Case& cs : cases) {
    for (double th : {0.0, 1.3, 3.1, -2.4}) {
      const StateBox start = box_around(4.0, 5.0, th, 0.25, 0.25, 0.1);
      for (int r = 0; r < 200; ++r, ++runs) {  // 168 on the boundary, 32 inside
        total += escapes_for(prop, start, {cs.v, cs.u}, cs.step, cs.steps, rng, r);
      }
    }
  }
  EXPECT_EQ(total, 0) << "escapes over " << runs << " runs";
}

TEST(DubinsInclusionPropagator, MonteCarloCatchesAnUnderestimatedDisturbance) {
  // The same harness against an enclosure that ignores the disturbance must find escapes:
  // the zero above is a measurement, not a harness that cannot fail.
  const DubinsInclusionPropagator blind({0.0, 0.0});
  std::mt19937_64 rng(3);
  int total = 0;
  for (int r = 0; r < 200; ++r) {
    total +=
        escapes_for(blind, box_around(4, 5, 0.7, 0.01, 0.01, 0.005), {1.0, 0.5}, 0.25, 4, rng, r);
  }
  EXPECT_GT(total, 0);
}

TEST(DubinsInclusionPropagator, OverStepContainsStartAndEnd) {
  const DubinsInclusionPropagator prop({0.02, 0.02});
  const StateBox start = box_around(1, 1, 1.5, 0.25, 0.25, 0.15);
  StateBox prev = start;
  prop.propagate(start, {1.0, 0.5}, 0.25, 4, [&](const StepEnclosure& s) {
    EXPECT_TRUE(subset_of(prev, s.over_step));
    EXPECT_TRUE(subset_of(s.at_end, s.over_step));
    prev = s.at_end;
    return true;
  });
}

TEST(DubinsInclusionPropagator, GrowthIsModest) {
  // Over a 1 s edge at 1 m/s from a 0.5 x 0.5 x 0.3 box the end box grows by the heading spread
  // (about 0.3 m) and the disturbance terms (about 0.1 m), not more: keeps the planner useful.
  const DubinsInclusionPropagator prop({0.02, 0.02});
  StateBox end;
  prop.propagate(box_around(1, 1, 0.0, 0.25, 0.25, 0.15), {1.0, 0.0}, 0.25, 4,
                 [&](const StepEnclosure& s) {
                   end = s.at_end;
                   return true;
                 });
  EXPECT_LT(end(0).width(), 0.6);
  EXPECT_LT(end(1).width(), 0.5 + 0.35 + 0.1);
  EXPECT_LT(end(2).width(), 0.3 + 0.05);
}

TEST(DubinsInclusionPropagator, StopsWhenVisitorSaysSo) {
  const DubinsInclusionPropagator prop({0.02, 0.02});
  int visits = 0;
  const int done = prop.propagate(box_around(0, 0, 0, 0.1, 0.1, 0.1), {1, 0}, 0.25, 4,
                                  [&](const StepEnclosure&) { return ++visits < 2; });
  EXPECT_EQ(visits, 2);
  EXPECT_EQ(done, 1);
}

TEST(DubinsInclusionPropagator, RejectsMisuse) {
  const DubinsInclusionPropagator prop({0.02, 0.02});
  const StateBox b = box_around(0, 0, 0, 0.1, 0.1, 0.1);
  auto ok = [](const StepEnclosure&) { return true; };
  EXPECT_THROW(prop.propagate(b, {1, 0}, 0.0, 4, ok), std::invalid_argument);
  EXPECT_THROW(prop.propagate(b, {1, 0}, 0.25, 0, ok), std::invalid_argument);
  EXPECT_THROW(prop.propagate(b, {1, 10}, 0.25, 4, ok), std::invalid_argument);
  EXPECT_THROW(DubinsInclusionPropagator({-0.1, 0.0}), std::invalid_argument);
  StateBox unbounded = b;
  unbounded(0) = Interval::entire();
  EXPECT_EQ(prop.propagate(unbounded, {1, 0}, 0.25, 4, ok), 0);
}

}  // namespace
}  // namespace vtt::planning
