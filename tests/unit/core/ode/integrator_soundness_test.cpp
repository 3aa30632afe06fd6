// Soundness of the validated integrator on the Dubins car against its closed-form flow under
// constant applied controls (an independent reference: no code shared with the integrator),
// evaluated in long double. Monte Carlo samples (fixed seed) from the initial box and the
// parameter box, every corner of the combined 7-dimensional box included; for each sample and
// each step: the exact state at the step end must lie in at_end, and at a random time of the
// step in over_step. Zero escapes is the only passing result.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/model/dubins_car.hpp"
#include "core/ode/validated_integrator.hpp"

namespace vtt {
namespace {

using Vec3L = Eigen::Matrix<long double, 3, 1>;

struct Case {
  std::string name;
  Interval x, y, theta;
  Interval v, u;
  double dv = 0.0;
  double du = 0.0;
  double t0 = 0.0;
  double horizon = 10.0;
  IntegratorSettings settings{};
  int samples = 10000;
};

// Error bound of the long double reference (64-bit mantissa, ~10 operations on values up to
// ~100): far below the double ulps of the enclosures it is checked against.
long double reference_tolerance(long double value) { return 1e-17L * (1.0L + std::fabs(value)); }

bool inside(const Interval& box, long double value) {
  const long double tol = reference_tolerance(value);
  return static_cast<long double>(box.lower()) <= value + tol &&
         value - tol <= static_cast<long double>(box.upper());
}

double corner_or_random(const Interval& x, int corner_bit, bool use_corner, std::mt19937_64& rng) {
  if (use_corner) return corner_bit ? x.upper() : x.lower();
  std::uniform_real_distribution<double> d(x.lower(), x.upper());
  return x.is_point() ? x.lower() : d(rng);
}

struct Escapes {
  long long checks = 0;
  long long count = 0;
  std::string first;
};

void check_case(const Case& c, Escapes& esc, long long& samples_done) {
  DubinsCar car;
  ValidatedIntegrator integrator(car, c.settings);
  IVector x0(3);
  x0 << c.x, c.y, c.theta;
  const IVector p = DubinsCar::parameter_box(c.v, c.u, c.dv, c.du);
  const IntegrationResult r = integrator.integrate(x0, p, c.t0, c.t0 + c.horizon);
  ASSERT_TRUE(r.ok()) << c.name << ": " << r.failure;
  ASSERT_FALSE(r.steps.empty());
  ASSERT_EQ(r.steps.back().time.upper(), c.t0 + c.horizon);

  std::mt19937_64 rng(0x5eed + std::hash<std::string>{}(c.name));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Interval comps[7] = {
      c.x, c.y, c.theta, c.v, c.u, Interval(-c.dv, c.dv), Interval(-c.du, c.du)};
  for (int s = 0; s < c.samples; ++s) {
    const bool corner = s < 128;  // the 2^7 corners first
    double val[7];
    for (int k = 0; k < 7; ++k) val[k] = corner_or_random(comps[k], (s >> k) & 1, corner, rng);
    const Vec3L start(val[0], val[1], val[2]);
    const long double v = static_cast<long double>(val[3]) * (1.0L + val[5]);
    const long double u = static_cast<long double>(val[4]) + val[6];
    for (const IntegrationStep& st : r.steps) {
      const long double t_end = st.time.upper();
      const Vec3L at_end = DubinsCar::flow<long double>(start, v, u, t_end - c.t0);
      const double tr = st.time.lower() + unit(rng) * (st.time.upper() - st.time.lower());
      const Vec3L at_tr = DubinsCar::flow<long double>(start, v, u, tr - c.t0);
      for (int i = 0; i < 3; ++i) {
        esc.checks += 2;
        const bool ok_end = inside(st.at_end(i), at_end[i]);
        const bool ok_over = inside(st.over_step(i), at_tr[i]);
        if (ok_end && ok_over) continue;
        ++esc.count;
        if (esc.first.empty()) {
          std::ostringstream os;
          os.precision(20);
          os << c.name << " sample " << s << " component " << i << " step " << st.time << ": "
             << (ok_end ? "over_step " : "at_end ") << (ok_end ? st.over_step(i) : st.at_end(i))
             << " misses " << (ok_end ? at_tr[i] : at_end[i]);
          esc.first = os.str();
        }
      }
    }
    ++samples_done;
  }
}

std::vector<Case> cases() {
  std::vector<Case> cs;
  const Interval box_xy(-0.1, 0.1);
  const Interval box_th(-0.05, 0.05);
  cs.push_back({"box", box_xy, box_xy, box_th, Interval(1.0), Interval(0.1)});
  cs.push_back({"u_zero", box_xy, box_xy, box_th, Interval(1.0), Interval(0.0), 0, 0, 0, 12});
  cs.push_back({"u_1e-9", box_xy, box_xy, box_th, Interval(1.0), Interval(1e-9)});
  cs.push_back({"u_straddles_0_disturbed", box_xy, box_xy, box_th, Interval(0.8, 1.0),
                Interval(-0.01, 0.01), 0.05, 0.01});
  cs.push_back({"uitv", box_xy, box_xy, box_th, Interval(1.0), Interval(0.09, 0.11)});
  cs.push_back({"large_theta", box_xy, box_xy, Interval(-1.0, 1.0), Interval(1.0), Interval(0.3)});
  cs.push_back({"theta_full_turn", Interval(-0.01, 0.01), Interval(-0.01, 0.01),
                Interval(-3.2, 3.2), Interval(0.5), Interval(-0.2), 0, 0, 0, 5});
  cs.push_back({"point_long", Interval(0.0), Interval(0.0), Interval(0.0), Interval(1.0),
                Interval(0.1), 0, 0, 0, 25});
  cs.push_back({"fast_turning", Interval(1.0, 1.01), Interval(-2.0, -1.99), Interval(0.7, 0.71),
                Interval(5.0), Interval(2.0), 0.01, 0.02, 3.7, 10});
  Case fixed{"fixed_step_control_period",
             Interval(-0.02, 0.02),
             Interval(-0.02, 0.02),
             Interval(-0.01, 0.01),
             Interval(0.5, 0.6),
             Interval(-0.5, 0.5),
             0.05,
             0.05,
             1.25,
             1.0};
  fixed.settings.fixed_step = 0.05;
  cs.push_back(fixed);
  Case low{"low_orders", box_xy, box_xy, box_th, Interval(1.0), Interval(0.1), 0.01, 0.01, 0, 5};
  low.settings.taylor_order = 3;
  low.settings.tm_order = 1;
  low.settings.max_step = 0.2;
  low.settings.tolerance = 1e-5;  // order 3 with the default 1e-12 would need ~1e4 steps
  cs.push_back(low);
  Case few_vars{"remainder_variables", box_xy, box_xy, box_th, Interval(0.9, 1.1),
                Interval(0.05, 0.15),  0.02,   0.01,   0,      10};
  few_vars.settings.max_tm_variables = 2;  // the other five uncertain components as remainders
  cs.push_back(few_vars);
  return cs;
}

TEST(IntegratorSoundness, MonteCarloAgainstClosedFormFlowHasZeroEscapes) {
  Escapes esc;
  long long samples = 0;
  for (const Case& c : cases()) check_case(c, esc, samples);
  EXPECT_GE(samples, 100000);
  EXPECT_EQ(esc.count, 0) << esc.count << " escapes in " << esc.checks
                          << " checks; first: " << esc.first;
  std::cout << samples << " samples, " << esc.checks << " containment checks, " << esc.count
            << " escapes\n";
}

}  // namespace
}  // namespace vtt
