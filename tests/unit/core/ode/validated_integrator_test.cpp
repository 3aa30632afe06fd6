// Behaviour of the validated integrator beyond the Dubins Monte Carlo test: other models with
// known solutions (tape operations, wrapping effect), failures reported as results, misuse.
#include "core/ode/validated_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/model/dubins_car.hpp"

namespace vtt {
namespace {

/// x' = x^2 (blows up at t = 1 / x0).
class BlowUp final : public ModelBase<BlowUp> {
 public:
  int state_dimension() const override { return 1; }
  int parameter_dimension() const override { return 0; }
  std::string name() const override { return "blow_up"; }
  template <class S>
  void rhs_impl(std::span<const S> x, std::span<const S> /*p*/, std::span<S> dx) const {
    dx[0] = x[0] * x[0];
  }
};

/// x' = -p x (decay), exact x0 exp(-p t).
class Decay final : public ModelBase<Decay> {
 public:
  int state_dimension() const override { return 1; }
  int parameter_dimension() const override { return 1; }
  std::string name() const override { return "decay"; }
  template <class S>
  void rhs_impl(std::span<const S> x, std::span<const S> p, std::span<S> dx) const {
    dx[0] = -(p[0] * x[0]);
  }
};

/// Harmonic oscillator x' = y, y' = -x: rotation, the classic wrapping-effect test.
class Oscillator final : public ModelBase<Oscillator> {
 public:
  int state_dimension() const override { return 2; }
  int parameter_dimension() const override { return 0; }
  std::string name() const override { return "oscillator"; }
  template <class S>
  void rhs_impl(std::span<const S> x, std::span<const S> /*p*/, std::span<S> dx) const {
    dx[0] = x[1];
    dx[1] = x[0] * -1.0;
  }
};

IVector box1(const Interval& a) {
  IVector b(1);
  b << a;
  return b;
}

TEST(ValidatedIntegrator, DecayEnclosesExactSolutionAndStepsAreConsecutive) {
  Decay model;
  IntegratorSettings settings;
  settings.tm_order = 5;  // p * t spreads over +-0.8: the dependence on p needs a high order
  ValidatedIntegrator integrator(model, settings);
  const IntegrationResult r =
      integrator.integrate(box1(Interval(0.9, 1.1)), box1(Interval(0.4, 0.6)), 0.5, 8.5);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.steps.front().time.lower(), 0.5);
  EXPECT_EQ(r.steps.back().time.upper(), 8.5);
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    EXPECT_EQ(r.steps[i - 1].time.upper(), r.steps[i].time.lower());
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.9, 1.1), up(0.4, 0.6), unit(0.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    const long double x0 = s < 4 ? (s & 1 ? 1.1 : 0.9) : ux(rng);
    const long double p = s < 4 ? (s & 2 ? 0.6 : 0.4) : up(rng);
    for (const IntegrationStep& st : r.steps) {
      const long double te = st.time.upper() - 0.5;
      const long double exact = x0 * std::exp(-p * te);
      EXPECT_LE(st.at_end(0).lower(), exact + 1e-17L);
      EXPECT_GE(st.at_end(0).upper(), exact - 1e-17L);
      const long double tr = st.time.lower() - 0.5 + unit(rng) * st.time.width();
      const long double mid = x0 * std::exp(-p * tr);
      EXPECT_TRUE(st.over_step(0).lower() <= mid + 1e-17L &&
                  mid - 1e-17L <= st.over_step(0).upper());
    }
  }
  // Tightness: the exact hull at t = 8 is [0.9 e^-4.8, 1.1 e^-3.2]. The Taylor model keeps the
  // dependence on (x0, p); what is lost is the range bound of the cross terms x0 * p^k of a
  // strongly nonlinear flow (e^(+-0.8)) and the truncation at order 5, about 10 % (order 3:
  // about 100 %). A plain interval method loses far more.
  const double exact_width = 1.1 * std::exp(-3.2) - 0.9 * std::exp(-4.8);
  EXPECT_LT(r.final_box()(0).width(), exact_width * 1.15);
}

TEST(ValidatedIntegrator, OscillatorHasNoWrappingEffect) {
  Oscillator model;
  ValidatedIntegrator integrator(model);
  IVector x0(2);
  x0 << Interval(0.9, 1.1), Interval(-0.1, 0.1);
  const double t_end = 20.0;
  const IntegrationResult r = integrator.integrate(x0, IVector(0), 0.0, t_end);
  ASSERT_TRUE(r.ok()) << r.failure;
  // The exact set is the rotated square; its hull is at most 0.2 * sqrt(2) wide. A box method
  // without a wrapping remedy grows by about sqrt(2) per quarter turn.
  for (int i = 0; i < 2; ++i) EXPECT_LT(r.final_box()(i).width(), 0.2 * std::sqrt(2.0) + 1e-6);
  const double c = std::cos(t_end), s = std::sin(t_end);
  for (double a : {0.9, 1.0, 1.1}) {
    for (double b : {-0.1, 0.0, 0.1}) {
      EXPECT_TRUE(r.final_box()(0).contains(a * c + b * s));
      EXPECT_TRUE(r.final_box()(1).contains(-a * s + b * c));
    }
  }
}

TEST(ValidatedIntegrator, BlowUpIsReportedAsStepFailure) {
  BlowUp model;
  ValidatedIntegrator integrator(model);
  const IntegrationResult r = integrator.integrate(box1(Interval(1.0)), IVector(0), 0.0, 2.0);
  EXPECT_EQ(r.status, IntegrationStatus::kStepFailed);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(r.failed_at, 1.0);  // the solution 1 / (1 - t) does not exist at t = 1
  EXPECT_GT(r.failed_at, 0.9);
  EXPECT_GT(r.failed_step, 0.0);
  ASSERT_EQ(r.failed_box.size(), 1);
  EXPECT_TRUE(r.failed_box(0).is_bounded());
  EXPECT_NE(r.failure.find("t = "), std::string::npos) << r.failure;
  EXPECT_EQ(r.reached_time(), r.failed_at);
  // What was validated before the failure is still valid: x(t) = 1 / (1 - t).
  for (const IntegrationStep& st : r.steps) {
    EXPECT_TRUE(st.at_end(0).contains(1.0 / (1.0 - st.time.upper())));
  }
}

TEST(ValidatedIntegrator, TooLargeFixedStepWithTinyPicardBudgetFails) {
  BlowUp model;
  IntegratorSettings s;
  s.fixed_step = 1.5;
  s.min_step = 1.0;
  s.picard_iterations = 1;
  ValidatedIntegrator integrator(model, s);
  const IntegrationResult r = integrator.integrate(box1(Interval(1.0)), IVector(0), 0.0, 3.0);
  EXPECT_EQ(r.status, IntegrationStatus::kStepFailed);
  EXPECT_EQ(r.failed_at, 0.0);
  EXPECT_TRUE(r.steps.empty());
}

TEST(ValidatedIntegrator, AbsurdInputsAreInvalidInputResults) {
  DubinsCar car;
  ValidatedIntegrator integrator(car);
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.0, 0.0);
  IVector x0(3);
  x0 << Interval(0.0), Interval::entire(), Interval(0.0);
  EXPECT_EQ(integrator.integrate(x0, p, 0, 1).status, IntegrationStatus::kInvalidInput);
  x0 << Interval(0.0), Interval::empty(), Interval(0.0);
  const IntegrationResult r = integrator.integrate(x0, p, 0, 1);
  EXPECT_EQ(r.status, IntegrationStatus::kInvalidInput);
  EXPECT_FALSE(r.failure.empty());
}

TEST(ValidatedIntegrator, HugeThetaUncertaintyStaysSound) {
  DubinsCar car;
  ValidatedIntegrator integrator(car);
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.0, 0.0);
  IVector x0(3);
  x0 << Interval(0.0), Interval(0.0), Interval(-1e6, 1e6);
  const IntegrationResult r = integrator.integrate(x0, p, 0, 2);
  ASSERT_TRUE(r.ok()) << r.failure;
  // |position| <= v t whatever the heading.
  EXPECT_TRUE(r.final_box()(0).contains(2.0) && r.final_box()(0).contains(-2.0));
  EXPECT_LE(r.final_box()(0).upper(), 2.0 + 1e-6);
}

TEST(ValidatedIntegrator, MaxStepsIsReported) {
  DubinsCar car;
  IntegratorSettings s;
  s.fixed_step = 0.1;
  s.max_steps = 3;
  ValidatedIntegrator integrator(car, s);
  IVector x0 = IVector::Constant(3, Interval(0.0));
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.0, 0.0);
  const IntegrationResult r = integrator.integrate(x0, p, 0, 1);
  EXPECT_EQ(r.status, IntegrationStatus::kTooManySteps);
  EXPECT_EQ(r.steps.size(), 3u);
  EXPECT_DOUBLE_EQ(r.failed_at, 0.30000000000000004);
}

TEST(ValidatedIntegrator, FixedStepModeUsesTheGivenStep) {
  DubinsCar car;
  IntegratorSettings s;
  s.fixed_step = 0.25;
  ValidatedIntegrator integrator(car, s);
  IVector x0 = IVector::Constant(3, Interval(-0.01, 0.01));
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.01, 0.01);
  const IntegrationResult r = integrator.integrate(x0, p, 0, 1.1);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_EQ(r.steps.size(), 5u);  // 0.25 x 4 then the remaining 0.1
  EXPECT_EQ(r.steps[0].time, Interval(0.0, 0.25));
}

TEST(ValidatedIntegrator, EnclosureOverTimeIsSoundAndNeverEmpty) {
  DubinsCar car;
  IntegratorSettings s;
  s.max_step = 0.5;
  ValidatedIntegrator integrator(car, s);
  IVector x0 = IVector::Constant(3, Interval(-0.01, 0.01));
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.2), 0.0, 0.0);
  const IntegrationResult r = integrator.integrate(x0, p, 1.0, 3.0);
  ASSERT_TRUE(r.ok()) << r.failure;
  const IVector e = r.enclosure_over(Interval(1.2, 2.7));
  for (double t = 1.2; t <= 2.7; t += 0.01) {
    const Eigen::Vector3d x =
        DubinsCar::flow<double>(Eigen::Vector3d(0.01, -0.01, 0.01), 1.0, 0.2, t - 1.0);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(e(i).contains(x[i])) << t;
  }
  EXPECT_LT(e(0).width(), 2.05);  // whole steps [1, 3]: about 2 m travelled plus the box
  for (const Interval& outside : {Interval(0.5, 1.5), Interval(2.5, 3.5), Interval::empty()}) {
    const IVector all = r.enclosure_over(outside);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(all(i).is_entire());
  }
}

TEST(ValidatedIntegrator, MisuseThrows) {
  DubinsCar car;
  ValidatedIntegrator integrator(car);
  const IVector p = DubinsCar::parameter_box(Interval(1.0), Interval(0.1), 0.0, 0.0);
  EXPECT_THROW(integrator.integrate(IVector(2), p, 0, 1), std::invalid_argument);
  EXPECT_THROW(integrator.integrate(IVector::Zero(3), p, 1, 0), std::invalid_argument);
  IntegratorSettings bad;
  bad.min_step = -1.0;
  EXPECT_THROW(ValidatedIntegrator(car, bad), std::invalid_argument);
  bad = {};
  bad.tm_order = 0;
  EXPECT_THROW(ValidatedIntegrator(car, bad), std::invalid_argument);
}

}  // namespace
}  // namespace vtt
