// Soundness and tightness of the interval arithmetic against MPFR, on random and adversarial
// inputs: every sign pattern, zero-crossings, points, adjacent doubles, subnormal to DBL_MAX
// magnitudes, half-unbounded intervals. Zero escapes is the only passing figure.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <string>

#include "core/interval/box.hpp"
#include "core/interval/interval.hpp"
#include "mpfr_oracle.hpp"

namespace vtt::test {
namespace {

constexpr int kPointsPerInput = 6;
using MpfrBinary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);
using IntervalBinary = std::function<Interval(const Interval&, const Interval&)>;

// f(x, y) evaluated by MPFR, with its rounding direction.
void mpfr_binary(Exact& e, MpfrBinary f, double x, double y) {
  static thread_local Mp mx(64), my(64);
  mpfr_set_d(mx.get(), x, MPFR_RNDN);  // exact: 64 >= 53 bits
  mpfr_set_d(my.get(), y, MPFR_RNDN);
  e.ternary = f(e.value.get(), mx.get(), my.get(), MPFR_RNDN);
}

// One binary operation over random interval pairs: every sampled point pair (endpoints
// included) must map inside the result; for bounded inputs the exact range, reached at the
// corners since each operation is monotone in each argument, must be inside and within one
// double of the result.
void run_binary(Tally& t, const IntervalBinary& op, MpfrBinary f, bool is_division) {
  Generator g(0x5eed0001U + std::hash<std::string>{}(t.name));
  Exact e;
  const long n = scaled(40000);
  for (long i = 0; i < n; ++i) {
    const Interval x = g.interval();
    const Interval y = g.interval();
    const Interval r = op(x, y);
    const std::string input = hex(x) + ", " + hex(y);
    for (int j = 0; j < kPointsPerInput; ++j) {
      const double px = g.point_in(x), py = g.point_in(y);
      if (is_division && py == 0.0) continue;  // outside the domain
      mpfr_binary(e, f, px, py);
      check_point(t, r, e, input + " at " + hex(px) + ", " + hex(py));
    }
    if (!x.is_bounded() || !y.is_bounded() || (is_division && y.contains(0.0))) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double cx : {x.lower(), x.upper()}) {
      for (const double cy : {y.lower(), y.upper()}) {
        mpfr_binary(e, f, cx, cy);
        lo = std::min(lo, e.down());
        hi = std::max(hi, e.up());
      }
    }
    check_range(t, r, lo, hi, 1, input);
  }
}

TEST(IntervalMpfr, Addition) {
  Tally t{"add"};
  run_binary(
      t, [](const Interval& x, const Interval& y) { return x + y; }, mpfr_add, false);
  EXPECT_TRUE(report(t));
}

TEST(IntervalMpfr, Subtraction) {
  Tally t{"sub"};
  run_binary(
      t, [](const Interval& x, const Interval& y) { return x - y; }, mpfr_sub, false);
  EXPECT_TRUE(report(t));
}

TEST(IntervalMpfr, Multiplication) {
  Tally t{"mul"};
  run_binary(
      t, [](const Interval& x, const Interval& y) { return x * y; }, mpfr_mul, false);
  EXPECT_TRUE(report(t));
}

TEST(IntervalMpfr, Division) {
  Tally t{"div"};
  run_binary(
      t, [](const Interval& x, const Interval& y) { return x / y; }, mpfr_div, true);
  EXPECT_TRUE(report(t));
}

TEST(IntervalMpfr, MixedWithDouble) {
  // Interval op double and double op Interval must agree with the point-interval versions.
  Generator g(0x5eed0002U);
  long mismatches = 0;
  for (long i = 0; i < scaled(20000); ++i) {
    const Interval x = g.interval();
    const double d = g.interesting();
    const Interval p(d);
    mismatches += !(x + d == x + p) + !(d + x == p + x) + !(x - d == x - p) + !(d - x == p - x);
    mismatches += !(x * d == x * p) + !(d * x == p * x) + !(x / d == x / p) + !(d / x == p / x);
  }
  EXPECT_EQ(mismatches, 0);
}

// Unary functions of one interval with the exact range from the endpoints and, for the even
// cases, from 0 when inside.
using MpfrUnary = std::function<int(mpfr_ptr, mpfr_srcptr)>;

void mpfr_unary(Exact& e, const MpfrUnary& f, double x) {
  static thread_local Mp mx(64);
  mpfr_set_d(mx.get(), x, MPFR_RNDN);
  e.ternary = f(e.value.get(), mx.get());
}

struct UnaryCase {
  std::function<Interval(const Interval&)> op;
  MpfrUnary f;
  std::function<bool(double)> in_domain;
  bool even;  // minimum of |x|-monotone functions at 0
  int tol;
  bool pole_at_zero = false;  // negative powers: no endpoint-based range when 0 is inside
};

void run_unary(Tally& t, const UnaryCase& c, long n) {
  Generator g(0x5eed0003U + std::hash<std::string>{}(t.name));
  Exact e;
  for (long i = 0; i < n; ++i) {
    const Interval x = g.interval();
    const Interval r = c.op(x);
    for (int j = 0; j < kPointsPerInput; ++j) {
      const double p = g.point_in(x);
      if (!c.in_domain(p)) continue;
      mpfr_unary(e, c.f, p);
      check_point(t, r, e, hex(x) + " at " + hex(p));
    }
    if (!x.is_bounded() || !c.in_domain(x.lower()) || !c.in_domain(x.upper())) continue;
    if (c.pole_at_zero && x.contains(0.0)) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double b : {x.lower(), x.upper()}) {
      mpfr_unary(e, c.f, b);
      lo = std::min(lo, e.down());
      hi = std::max(hi, e.up());
    }
    if (c.even && x.contains(0.0)) {
      mpfr_unary(e, c.f, 0.0);
      lo = std::min(lo, e.down());
      hi = std::max(hi, e.up());
    }
    check_range(t, r, lo, hi, c.tol, hex(x));
  }
}

bool anywhere(double /*x*/) { return true; }

TEST(IntervalMpfr, SquareSqrtAbs) {
  Tally sq{"sqr"};
  run_unary(
      sq,
      {[](const Interval& x) { return sqr(x); },
       [](mpfr_ptr r, mpfr_srcptr x) { return mpfr_sqr(r, x, MPFR_RNDN); }, anywhere, true, 1},
      scaled(40000));
  EXPECT_TRUE(report(sq));
  Tally sr{"sqrt"};
  run_unary(sr,
            {[](const Interval& x) { return sqrt(x); },
             [](mpfr_ptr r, mpfr_srcptr x) { return mpfr_sqrt(r, x, MPFR_RNDN); },
             [](double x) { return x >= 0.0; }, false, 1},
            scaled(40000));
  EXPECT_TRUE(report(sr));
  Tally ab{"abs"};
  run_unary(
      ab,
      {[](const Interval& x) { return abs(x); },
       [](mpfr_ptr r, mpfr_srcptr x) { return mpfr_abs(r, x, MPFR_RNDN); }, anywhere, true, 0},
      scaled(20000));
  EXPECT_TRUE(report(ab));
}

TEST(IntervalMpfr, IntegerPowers) {
  for (const int n : {-7, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 7, 8, 13}) {
    Tally t{"pow" + std::to_string(n)};
    const int tol = 2 * std::abs(n) + 2;
    run_unary(t,
              {[n](const Interval& x) { return pow(x, n); },
               [n](mpfr_ptr r, mpfr_srcptr x) { return mpfr_pow_si(r, x, n, MPFR_RNDN); },
               [n](double x) { return n > 0 || x != 0.0; }, n % 2 == 0 && n > 0, tol, n < 0},
              scaled(8000));
    EXPECT_TRUE(report(t));
  }
}

TEST(IntervalMpfr, MinMax) {
  Tally t{"min/max"};
  Generator g(0x5eed0004U);
  Exact e;
  for (long i = 0; i < scaled(20000); ++i) {
    const Interval x = g.interval(), y = g.interval();
    const Interval mn = min(x, y), mx = max(x, y);
    for (int j = 0; j < kPointsPerInput; ++j) {
      const double px = g.point_in(x), py = g.point_in(y);
      mpfr_binary(e, mpfr_min, px, py);
      check_point(t, mn, e, hex(x) + ", " + hex(y));
      mpfr_binary(e, mpfr_max, px, py);
      check_point(t, mx, e, hex(x) + ", " + hex(y));
    }
  }
  EXPECT_TRUE(report(t));
}

// Matrix-vector products through Eigen (fixed size: lazy coefficient product; dynamic size:
// gemv with alpha = [1, 1]) against exact MPFR sums of products (4400 bits hold any sum of
// three products of doubles exactly).
TEST(IntervalMpfr, EigenMatrixVectorProduct) {
  Tally t{"eigen matvec"};
  Generator g(0x5eed0005U);
  Mp acc(4400), prod(4400), a(64), b(64);
  for (long i = 0; i < scaled(4000); ++i) {
    Eigen::Matrix<Interval, 3, 3> m;
    IBox<3> v;
    for (int r = 0; r < 3; ++r) {
      v(r) = g.bounded_interval(1e100);
      for (int c = 0; c < 3; ++c) m(r, c) = g.bounded_interval(1e100);
    }
    const IBox<3> fixed = m * v;
    const IVector dynamic = IMatrix(m) * IVector(v);
    for (int j = 0; j < 4; ++j) {
      Eigen::Matrix3d pm;
      Eigen::Vector3d pv;
      for (int r = 0; r < 3; ++r) {
        pv(r) = g.point_in(v(r));
        for (int c = 0; c < 3; ++c) pm(r, c) = g.point_in(m(r, c));
      }
      for (int r = 0; r < 3; ++r) {
        mpfr_set_zero(acc.get(), 1);
        for (int c = 0; c < 3; ++c) {
          mpfr_set_d(a.get(), pm(r, c), MPFR_RNDN);
          mpfr_set_d(b.get(), pv(c), MPFR_RNDN);
          mpfr_mul(prod.get(), a.get(), b.get(), MPFR_RNDN);      // exact
          mpfr_add(acc.get(), acc.get(), prod.get(), MPFR_RNDN);  // exact at 4400 bits
        }
        Exact e;
        e.ternary = mpfr_set(e.value.get(), acc.get(), MPFR_RNDN);
        check_point(t, fixed(r), e, "fixed row " + std::to_string(r));
        check_point(t, dynamic(r), e, "dynamic row " + std::to_string(r));
      }
    }
  }
  EXPECT_TRUE(report(t));
}

TEST(IntervalMpfr, EmptyOperandsGiveEmpty) {
  Generator g(0x5eed0006U);
  const Interval e = Interval::empty();
  for (int i = 0; i < 2000; ++i) {
    const Interval x = g.interval();
    EXPECT_TRUE((x + e).is_empty() && (e - x).is_empty() && (x * e).is_empty());
    EXPECT_TRUE((e / x).is_empty() && (x / e).is_empty() && sqr(e).is_empty());
    EXPECT_TRUE(pow(e, 3).is_empty() && min(x, e).is_empty() && abs(e).is_empty());
  }
}

}  // namespace
}  // namespace vtt::test
