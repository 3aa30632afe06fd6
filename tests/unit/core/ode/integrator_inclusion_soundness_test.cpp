// Soundness of the validated integrator with time-varying parameters (a differential
// inclusion): the Dubins car whose disturbances (d, e) are redrawn at random switching times,
// as the simulated plant does, integrated exactly segment by segment with the closed-form flow
// in long double. Every sampled trajectory must stay in every step's enclosures. Zero escapes.
#include <gtest/gtest.h>

#include <algorithm>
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

struct InclusionCase {
  std::string name;
  Interval x, y, theta, v, u;
  double dv, du;
  double horizon;
  double mean_switch;  // mean time between disturbance redraws [s]
  IntegratorSettings settings{};
  int samples = 4000;
};

bool inside(const Interval& box, long double value) {
  const long double tol = 1e-17L * (1.0L + std::fabs(value));
  return box.lower() <= value + tol && value - tol <= box.upper();
}

/// A random piecewise-constant disturbance: mostly extreme values (bang-bang), some interior.
double draw(double bound, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(rng);
  if (r < 0.4) return bound;
  if (r < 0.8) return -bound;
  return bound * (2.0 * unit(rng) - 1.0);
}

double pick(const Interval& x, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(rng);
  if (r < 0.25) return x.lower();
  if (r < 0.5) return x.upper();
  return x.lower() + unit(rng) * (x.upper() - x.lower());
}

void check(const InclusionCase& c, long long& checks, long long& escapes, std::string& first) {
  DubinsCar car;
  IntegratorSettings s = c.settings;
  s.time_varying_parameters = {DubinsCar::kSpeedDisturbance, DubinsCar::kTurnDisturbance};
  ValidatedIntegrator integrator(car, s);
  IVector x0(3);
  x0 << c.x, c.y, c.theta;
  const IVector p = DubinsCar::parameter_box(c.v, c.u, c.dv, c.du);
  const IntegrationResult r = integrator.integrate(x0, p, 0.0, c.horizon);
  ASSERT_TRUE(r.ok()) << c.name << ": " << r.failure;

  std::mt19937_64 rng(0xd15c + std::hash<std::string>{}(c.name));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::exponential_distribution<double> gap(1.0 / c.mean_switch);
  for (int k = 0; k < c.samples; ++k) {
    // Query times: every step end and one random time per step, in increasing order.
    std::vector<std::pair<double, int>> queries;  // (time, step index * 2 + is_over)
    for (int i = 0; i < static_cast<int>(r.steps.size()); ++i) {
      const Interval& t = r.steps[i].time;
      queries.emplace_back(t.lower() + unit(rng) * (t.upper() - t.lower()), 2 * i + 1);
      queries.emplace_back(t.upper(), 2 * i);
    }
    std::sort(queries.begin(), queries.end());
    Vec3L state(pick(c.x, rng), pick(c.y, rng), pick(c.theta, rng));
    const long double v = pick(c.v, rng);
    const long double u = pick(c.u, rng);
    long double t = 0.0L;
    long double next_switch = gap(rng);
    long double d = draw(c.dv, rng), e = draw(c.du, rng);
    for (const auto& [tq, tag] : queries) {
      while (next_switch < tq) {  // advance to the switch, redraw
        state = DubinsCar::flow<long double>(state, v * (1 + d), u + e, next_switch - t);
        t = next_switch;
        next_switch += gap(rng);
        d = draw(c.dv, rng);
        e = draw(c.du, rng);
      }
      const Vec3L at = DubinsCar::flow<long double>(state, v * (1 + d), u + e, tq - t);
      const IntegrationStep& st = r.steps[tag / 2];
      const IVector& box = (tag % 2) ? st.over_step : st.at_end;
      for (int i = 0; i < 3; ++i) {
        ++checks;
        if (inside(box(i), at[i])) continue;
        ++escapes;
        if (first.empty()) {
          std::ostringstream os;
          os.precision(20);
          os << c.name << " sample " << k << " t " << tq << " comp " << i << " box " << box(i)
             << " misses " << at[i];
          first = os.str();
        }
      }
    }
  }
}

TEST(IntegratorInclusionSoundness, SwitchingDisturbancesStayInsideTheEnclosures) {
  std::vector<InclusionCase> cases;
  cases.push_back({"tracker_like", Interval(-0.02, 0.02), Interval(-0.02, 0.02),
                   Interval(-0.01, 0.01), Interval(0.5), Interval(0.3), 0.05, 0.05, 1.0, 0.01});
  cases.back().settings.fixed_step = 0.02;
  cases.push_back({"box_long", Interval(-0.1, 0.1), Interval(-0.1, 0.1), Interval(-0.05, 0.05),
                   Interval(1.0), Interval(0.1), 0.02, 0.01, 10.0, 0.2});
  cases.push_back({"straddling_u", Interval(-0.01, 0.01), Interval(-0.01, 0.01), Interval(1.0, 1.1),
                   Interval(0.9, 1.1), Interval(-0.05, 0.05), 0.1, 0.1, 5.0, 0.05});
  cases.push_back({"fast_switching", Interval(0.0), Interval(0.0), Interval(0.0), Interval(2.0),
                   Interval(-1.0), 0.1, 0.2, 3.0, 0.002});
  long long checks = 0, escapes = 0;
  std::string first;
  for (const InclusionCase& c : cases) check(c, checks, escapes, first);
  EXPECT_EQ(escapes, 0) << escapes << " escapes in " << checks << " checks; first: " << first;
  std::cout << checks << " containment checks, " << escapes << " escapes\n";
}

// A switching turn-rate error that keeps the heading near 0 (e = +du while theta < 0, then -du)
// drives x beyond every constant-disturbance trajectory: the constant-parameter enclosure is not
// valid for a plant that redraws its disturbance, the time-varying one is.
TEST(IntegratorInclusionSoundness, AdversarialSwitchingEscapesConstantModeOnly) {
  DubinsCar car;
  const double du = 0.05;
  IVector x0(3);
  x0 << Interval(0.0), Interval(0.0), Interval(-0.5);
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.0, du);
  IntegratorSettings s;
  ValidatedIntegrator constant(car, s);
  s.time_varying_parameters = {DubinsCar::kSpeedDisturbance, DubinsCar::kTurnDisturbance};
  ValidatedIntegrator varying(car, s);
  const IntegrationResult rc = constant.integrate(x0, p, 0, 10);
  const IntegrationResult rv = varying.integrate(x0, p, 0, 10);
  ASSERT_TRUE(rc.ok() && rv.ok());
  Vec3L st(0.0L, 0.0L, -0.5L);
  long double t = 0.0L;
  while (t < 10.0L) {  // switch exactly when theta crosses 0 (up to 1e-4 s)
    const long double e = st[2] < 0 ? du : -du;
    const long double h = std::min<long double>(1e-4L, 10.0L - t);
    st = DubinsCar::flow<long double>(st, 1.0L, 0.1L + e, h);
    t += h;
  }
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(inside(rv.final_box()(i), st[i])) << i;
  EXPECT_FALSE(inside(rc.final_box()(0), st[0]));  // x = 9.7401 > 9.7137
}

TEST(IntegratorInclusionSoundness, TimeVaryingModeIsWiderThanConstantButBounded) {
  DubinsCar car;
  IVector x0(3);
  x0 << Interval(0.0), Interval(0.0), Interval(0.0);
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.02, 0.01);
  IntegratorSettings s;
  ValidatedIntegrator constant(car, s);
  s.time_varying_parameters = {2, 3};
  ValidatedIntegrator varying(car, s);
  const IntegrationResult rc = constant.integrate(x0, p, 0, 5);
  const IntegrationResult rv = varying.integrate(x0, p, 0, 5);
  ASSERT_TRUE(rc.ok() && rv.ok());
  // theta: exactly u t +- du t either way; x: the drift bound is first order in the step.
  EXPECT_NEAR(rv.final_box()(2).width(), 2 * 0.01 * 5, 1e-3);
  EXPECT_GE(rv.final_box()(0).width(), rc.final_box()(0).width());
  EXPECT_LT(rv.final_box()(0).width(), 3.0 * rc.final_box()(0).width() + 0.1);
}

TEST(IntegratorInclusionSoundness, BadTimeVaryingIndexThrows) {
  DubinsCar car;
  IntegratorSettings s;
  s.time_varying_parameters = {4};
  EXPECT_THROW(ValidatedIntegrator(car, s), std::invalid_argument);
  s.time_varying_parameters = {2, 2};
  EXPECT_THROW(ValidatedIntegrator(car, s), std::invalid_argument);
}

}  // namespace
}  // namespace vtt
