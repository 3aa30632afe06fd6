// sin, cos, tan and atan2 against MPFR. The adversarial inputs are intervals that start, end
// or lie at the doubles nearest to k pi / 2 (|k| up to 2e6, i.e. 1e6 pi) and their neighbours:
// an enclosure that located the extrema with a rounded pi would miss +-1 there.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/interval/interval.hpp"
#include "mpfr_oracle.hpp"

namespace vtt::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPoints = 6;
constexpr int kTrigTol = 8;            // 4-double libm widening, endpoint rounding, spurious +-1
constexpr double kTightUpTo = 1e7;     // beyond, a spurious extremum may cost more than ulps
constexpr double kReducible = 0x1p50;  // beyond, the library returns [-1, 1] by design

using IntervalFn = Interval (*)(const Interval&);
using LibmFn = double (*)(double);

// Integers k with a <= (k + shift) pi <= b, as [first, last], decided by MPFR. a / pi - shift
// is never within 2^-200 of an integer for a double a != 0 (pi is badly approximable at this
// scale), so the 256-bit rounding cannot move it across one.
std::pair<long, long> multiples_inside(double a, double b, double shift) {
  static thread_local Mp pi, q;
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  mpfr_set_d(q.get(), a, MPFR_RNDN);
  mpfr_div(q.get(), q.get(), pi.get(), MPFR_RNDN);
  mpfr_sub_d(q.get(), q.get(), shift, MPFR_RNDN);
  mpfr_ceil(q.get(), q.get());
  const long first = mpfr_get_si(q.get(), MPFR_RNDN);
  mpfr_set_d(q.get(), b, MPFR_RNDN);
  mpfr_div(q.get(), q.get(), pi.get(), MPFR_RNDN);
  mpfr_sub_d(q.get(), q.get(), shift, MPFR_RNDN);
  mpfr_floor(q.get(), q.get());
  return {first, mpfr_get_si(q.get(), MPFR_RNDN)};
}

TEST(TrigMpfr, PiConstantsBracketPi) {
  Mp pi, inv;
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  mpfr_ui_div(inv.get(), 1, pi.get(), MPFR_RNDN);
  // pi and 1 / pi are irrational: the 256-bit values decide strict comparisons with doubles.
  EXPECT_LT(mpfr_cmp_d(pi.get(), Interval::kPiHi), 0);
  EXPECT_GT(mpfr_cmp_d(pi.get(), Interval::kPiLo), 0);
  EXPECT_EQ(std::nextafter(Interval::kPiLo, 4.0), Interval::kPiHi);
  EXPECT_LT(mpfr_cmp_d(inv.get(), Interval::kInvPiHi), 0);
  EXPECT_GT(mpfr_cmp_d(inv.get(), Interval::kInvPiLo), 0);
  EXPECT_EQ(std::nextafter(Interval::kInvPiLo, 1.0), Interval::kInvPiHi);
  mpfr_div_2ui(pi.get(), pi.get(), 1, MPFR_RNDN);
  EXPECT_TRUE(Interval::half_pi().lower() < Interval::half_pi().upper());
  EXPECT_GT(mpfr_cmp_d(pi.get(), Interval::half_pi().lower()), 0);
  EXPECT_LT(mpfr_cmp_d(pi.get(), Interval::half_pi().upper()), 0);
  mpfr_mul_2ui(pi.get(), pi.get(), 2, MPFR_RNDN);
  EXPECT_GT(mpfr_cmp_d(pi.get(), Interval::two_pi().lower()), 0);
  EXPECT_LT(mpfr_cmp_d(pi.get(), Interval::two_pi().upper()), 0);
}

struct Trig {
  IntervalFn op;
  MpfrUnaryFn f;
  LibmFn libm;
  double shift;  // extrema at (k + shift) pi: sin 0.5, cos 0; +1 for even k, -1 for odd k
};

void check_trig(Tally& t, const Trig& c, Generator& g, const Interval& x) {
  static thread_local Exact e;
  const Interval r = c.op(x);
  for (int j = 0; j < kPoints; ++j) {
    const double p = g.point_in(x);
    eval(e, c.f, p);
    check_point(t, r, e, hex(x) + " at " + hex(p));
    t.max_libm_ulps = std::max(t.max_libm_ulps, ulp_error(c.libm(p), e));
  }
  if (!x.is_bounded() || x.mag() > kReducible) return;
  eval(e, c.f, x.lower());
  double lo = e.down(), hi = e.up();
  eval(e, c.f, x.upper());
  lo = std::min(lo, e.down());
  hi = std::max(hi, e.up());
  const auto [first, last] = multiples_inside(x.lower(), x.upper(), c.shift);
  if (last - first >= 1) {
    lo = -1.0;
    hi = 1.0;
  } else if (first == last) {
    (first % 2 != 0 ? lo : hi) = first % 2 != 0 ? -1.0 : 1.0;
  }
  check_range(t, r, lo, hi, x.mag() <= kTightUpTo ? kTrigTol : -1, hex(x));
}

void run_trig(Tally& t, const Trig& c) {
  Generator g(0x5eed2000U + std::hash<std::string>{}(t.name));
  for (long i = 0; i < scaled(20000); ++i) check_trig(t, c, g, g.interval());
  for (long i = 0; i < scaled(40000); ++i) check_trig(t, c, g, g.trig_adversarial());
  for (long i = 0; i < scaled(10000); ++i) check_trig(t, c, g, g.bounded_interval(10.0));
  for (long i = 0; i < scaled(5000); ++i) check_trig(t, c, g, g.bounded_interval(1e15));
}

TEST(TrigMpfr, Sin) {
  Tally t("sin");
  run_trig(t, {sin, mpfr_sin, std::sin, 0.5});
  EXPECT_TRUE(report(t));
  EXPECT_LE(t.max_libm_ulps, 1.0);
}

TEST(TrigMpfr, Cos) {
  Tally t("cos");
  run_trig(t, {cos, mpfr_cos, std::cos, 0.0});
  EXPECT_TRUE(report(t));
  EXPECT_LE(t.max_libm_ulps, 1.0);
}

TEST(TrigMpfr, ExtremaAtAdjacentDoubles) {
  // The doubles on both sides of k pi / 2: a two-double interval around an extremum must hold
  // +-1 exactly; around a zero it must hold 0.
  for (long k = -2000; k <= 2000; ++k) {
    const Interval x(Generator::near_half_pi_multiple(k, -1),
                     Generator::near_half_pi_multiple(k, 1));
    const long m = ((k % 4) + 4) % 4;  // k pi / 2 mod 2 pi
    const Interval s = sin(x), c = cos(x);
    EXPECT_TRUE(m != 1 || s.upper() == 1.0) << k;
    EXPECT_TRUE(m != 3 || s.lower() == -1.0) << k;
    EXPECT_TRUE(m != 0 || c.upper() == 1.0) << k;
    EXPECT_TRUE(m != 2 || c.lower() == -1.0) << k;
    EXPECT_TRUE(m % 2 != 0 || s.contains(0.0)) << k;
    EXPECT_TRUE(m % 2 != 1 || c.contains(0.0)) << k;
    EXPECT_TRUE(m % 2 != 1 || tan(x).is_entire()) << k;  // a pole inside
  }
  for (const long k : {1000001L, 1999999L, 2000000L, -2000000L}) {
    const Interval x(Generator::near_half_pi_multiple(k, -1),
                     Generator::near_half_pi_multiple(k, 1));
    EXPECT_TRUE(k % 2 == 0 ? cos(x).mag() == 1.0 : sin(x).mag() == 1.0) << k;
  }
}

TEST(TrigMpfr, Tan) {
  Tally t("tan");
  Generator g(0x5eed2100U);
  static thread_local Exact e;
  const auto check = [&](const Interval& x) {
    const Interval r = tan(x);
    for (int j = 0; j < kPoints; ++j) {
      const double p = g.point_in(x);
      eval(e, mpfr_tan, p);
      check_point(t, r, e, hex(x) + " at " + hex(p));
      t.max_libm_ulps = std::max(t.max_libm_ulps, ulp_error(std::tan(p), e));
    }
    if (!x.is_bounded() || x.mag() > kReducible) return;
    const auto [first, last] = multiples_inside(x.lower(), x.upper(), 0.5);
    if (first <= last) {
      check_range(t, r, -kInf, kInf, 0, hex(x));
      return;
    }
    eval(e, mpfr_tan, x.lower());
    const double lo = e.down();
    eval(e, mpfr_tan, x.upper());
    const double hi = e.up();
    // A bound within rounding of a pole may give entire: only possible when the exact range is
    // already huge (|tan| > 2^51 / |x| there); elsewhere the result must be tight.
    const bool near_pole = std::max(std::fabs(lo), std::fabs(hi)) > 0x1p49 / std::max(1.0, x.mag());
    check_range(t, r, lo, hi, x.mag() <= kTightUpTo && !near_pole ? kTrigTol : -1, hex(x));
  };
  for (long i = 0; i < scaled(20000); ++i) check(g.interval());
  for (long i = 0; i < scaled(30000); ++i) check(g.trig_adversarial());
  for (long i = 0; i < scaled(10000); ++i) check(g.bounded_interval(10.0));
  EXPECT_TRUE(report(t));
  EXPECT_LE(t.max_libm_ulps, 1.0);
}

// A random box for atan2, biased to the axes and the branch cut (y near 0, x < 0).
std::pair<Interval, Interval> atan2_box(Generator& g) {
  if (g.coin(0.5)) return {g.interval(), g.interval()};
  const double w = std::ldexp(1.0, static_cast<int>(g.integer(-60, 3)));
  Interval y;
  switch (g.integer(0, 4)) {
    case 0:
      y = Interval(-w, w);
      break;
    case 1:
      y = Interval(0.0, w);
      break;
    case 2:
      y = Interval(-w, 0.0);
      break;
    case 3:
      y = Interval(-w, -0.0);
      break;  // a negative-zero bound: still the real 0
    default:
      y = Interval(0.0);
      break;
  }
  const double a = g.uniform(0.0, 4.0), b = a + (g.coin(0.5) ? 0.0 : g.uniform(0.0, 4.0));
  Interval x;
  switch (g.integer(0, 2)) {
    case 0:
      x = Interval(-b, -a);
      break;
    case 1:
      x = Interval(a, b);
      break;
    default:
      x = Interval(-a, b);
      break;
  }
  return g.coin(0.5) ? std::pair{y, x} : std::pair{x, y};  // also boxes around the y axis
}

TEST(TrigMpfr, Atan2) {
  Tally t("atan2");
  Generator g(0x5eed2200U);
  Exact e;
  Mp my(64), mx(64);
  const auto eval2 = [&](double py, double px) {
    mpfr_set_d(my.get(), py == 0.0 ? 0.0 : py, MPFR_RNDN);  // the real 0: atan2(0, x<0) = pi
    mpfr_set_d(mx.get(), px == 0.0 ? 0.0 : px, MPFR_RNDN);
    e.ternary = mpfr_atan2(e.value.get(), my.get(), mx.get(), MPFR_RNDN);
  };
  for (long i = 0; i < scaled(60000); ++i) {
    const auto [y, x] = atan2_box(g);
    const Interval r = atan2(y, x);
    const std::string input = hex(y) + ", " + hex(x);
    for (int j = 0; j < kPoints; ++j) {
      const double py = g.point_in(y), px = g.point_in(x);
      if (py == 0.0 && px == 0.0) continue;  // undefined
      eval2(py, px);
      check_point(t, r, e, input + " at " + hex(py) + ", " + hex(px));
      const double libm = std::atan2(py == 0.0 ? 0.0 : py, px == 0.0 ? 0.0 : px);
      t.max_libm_ulps = std::max(t.max_libm_ulps, ulp_error(libm, e));
    }
    if (!x.is_bounded() || !y.is_bounded() || (y.contains(0.0) && x.contains(0.0))) continue;
    const bool cut = y.lower() < 0.0 && y.upper() >= 0.0 && x.lower() < 0.0;
    double lo = kInf, hi = -kInf;
    if (cut) {  // the closure of the range is [-pi, pi]
      e.ternary = mpfr_const_pi(e.value.get(), MPFR_RNDN);
      lo = -e.up();
      hi = e.up();
    } else {  // continuous on a convex box avoiding the origin: extrema at the corners
      for (const double cy : {y.lower(), y.upper()}) {
        for (const double cx : {x.lower(), x.upper()}) {
          eval2(cy, cx);
          lo = std::min(lo, e.down());
          hi = std::max(hi, e.up());
        }
      }
    }
    check_range(t, r, lo, hi, 6, input);
  }
  EXPECT_TRUE(report(t));
  EXPECT_LE(t.max_libm_ulps, 1.0);
}

}  // namespace
}  // namespace vtt::test
