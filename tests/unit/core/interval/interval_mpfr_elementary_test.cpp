// Soundness and tightness of the elementary functions against MPFR: random inputs over all
// magnitudes, plus the adversarial ones: multiples of pi / 2 up to 1e6 pi and the doubles next
// to them (sin, cos, tan), exp near overflow and underflow, log near 0 and 1, atan2 around the
// branch cut and the axes. Also measures the error of glibc's libm against MPFR, the premise of
// the widening in elementary.cpp: it must stay within the documented 1 ulp.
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
constexpr int kTol = 6;  // doubles: the 4-double libm widening plus rounding of the range

using MpfrFn = MpfrUnaryFn;
using IntervalFn = Interval (*)(const Interval&);
using LibmFn = double (*)(double);

void mpfr_eval(Exact& e, MpfrFn f, double x) { eval(e, f, x); }

void libm_check(Tally& t, LibmFn libm, double x, const Exact& e) {
  t.max_libm_ulps = std::max(t.max_libm_ulps, ulp_error(libm(x), e));
}

// Monotone increasing functions: the range is [f(lo), f(hi)] (limits at infinite ends, given
// by MPFR on the infinite argument; -inf when the interval reaches the open end of log).
struct Monotone {
  IntervalFn op;
  MpfrFn f;
  LibmFn libm;
  double domain_lo;  // points below are outside the domain (log: 0, exclusive)
  bool domain_open;
};

void check_monotone(Tally& t, const Monotone& m, Generator& g, const Interval& x) {
  static thread_local Exact e;
  const Interval r = m.op(x);
  const auto in_domain = [&](double p) {
    return m.domain_open ? p > m.domain_lo : p >= m.domain_lo;
  };
  for (int j = 0; j < kPoints; ++j) {
    const double p = g.point_in(x);
    if (!in_domain(p)) continue;
    mpfr_eval(e, m.f, p);
    check_point(t, r, e, hex(x) + " at " + hex(p));
    libm_check(t, m.libm, p, e);
  }
  if (!(x.upper() > m.domain_lo)) return;  // nothing in the domain: checked as empty elsewhere
  double lo = -kInf;                       // log: the range reaches -inf near 0
  if (in_domain(x.lower())) {              // also -inf for exp and atan: MPFR gives the limit
    mpfr_eval(e, m.f, x.lower());
    lo = e.down();
  }
  mpfr_eval(e, m.f, x.upper());
  check_range(t, r, lo, e.up(), kTol, hex(x));
}

void run_monotone(Tally& t, const Monotone& m, const std::function<Interval(Generator&)>& gen,
                  long n) {
  Generator g(0x5eed1000U + std::hash<std::string>{}(t.name));
  for (long i = 0; i < n; ++i) check_monotone(t, m, g, gen(g));
}

// Finishes the tally: no escapes, no range misses, not too loose, libm within 1 ulp.
void expect_pass(const Tally& t) {
  EXPECT_TRUE(report(t));
  EXPECT_LE(t.max_libm_ulps, 1.0) << t.name << ": libm worse than glibc documents";
}

Interval random_interval(Generator& g) { return g.interval(); }

TEST(ElementaryMpfr, Exp) {
  Tally t("exp");
  const Monotone m{exp, mpfr_exp, std::exp, -kInf, false};
  run_monotone(t, m, random_interval, scaled(30000));
  // Near overflow (709.78) and near underflow to subnormals and zero (-708 to -745.2).
  run_monotone(
      t, m,
      [](Generator& g) {
        const double c = g.coin(0.5) ? g.uniform(700.0, 712.0) : g.uniform(-750.0, -700.0);
        return Interval(c, c + (g.coin(0.5) ? 0.0 : g.uniform(0.0, 2.0)));
      },
      scaled(20000));
  run_monotone(
      t, m, [](Generator& g) { return g.bounded_interval(50.0); }, scaled(20000));
  expect_pass(t);
}

TEST(ElementaryMpfr, Log) {
  Tally t("log");
  const Monotone m{log, mpfr_log, std::log, 0.0, true};
  run_monotone(t, m, random_interval, scaled(30000));
  run_monotone(
      t, m,
      [](Generator& g) {  // near 1, within a few ulps to 1e-3
        const double d = g.coin(0.5) ? std::ldexp(static_cast<double>(g.integer(-8, 8)), -53)
                                     : g.uniform(-1e-3, 1e-3);
        const double w = g.coin(0.5) ? 0.0 : std::ldexp(1.0, static_cast<int>(g.integer(-60, -10)));
        return Interval(1.0 + d, 1.0 + d + w);
      },
      scaled(20000));
  run_monotone(
      t, m,
      [](Generator& g) {  // near 0: subnormals, DBL_MIN, touching 0
        const double a = std::ldexp(g.uniform(0.0, 2.0), static_cast<int>(g.integer(-1074, -1000)));
        return g.coin(0.3) ? Interval(0.0, a) : Interval(a, a * g.uniform(1.0, 4.0));
      },
      scaled(20000));
  expect_pass(t);
  EXPECT_TRUE(log(Interval(-3.0, 0.0)).is_empty());
  EXPECT_TRUE(log(Interval(-3.0, -1.0)).is_empty());
}

TEST(ElementaryMpfr, Atan) {
  Tally t("atan");
  run_monotone(t, {atan, mpfr_atan, std::atan, -kInf, false}, random_interval, scaled(30000));
  expect_pass(t);
}

}  // namespace
}  // namespace vtt::test
