// Taylor-model arithmetic: every operation's result, evaluated at sample points of the domain,
// and every range bound must contain the exact value of the operation applied to the operands'
// values. The reference is MPFR at 512 bits with directed rounding: an operand here has zero
// remainder, so its value at a point is a sum of products of doubles (each product exact in 212
// bits), and the reference carries an interval [lo, hi] around each exact value, rounded down
// and up. A result passes only if it contains that whole interval: containment is proved, with no
// tolerance.
#include "core/ode/taylor_model.hpp"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vtt {
namespace {

constexpr mpfr_prec_t kPrecision = 512;

/// An interval [lo, hi] of MPFR numbers that contains an exact real.
class MpRange {
 public:
  MpRange() {
    mpfr_init2(lo_, kPrecision);
    mpfr_init2(hi_, kPrecision);
    mpfr_set_zero(lo_, 1);
    mpfr_set_zero(hi_, 1);
  }
  ~MpRange() {
    mpfr_clear(lo_);
    mpfr_clear(hi_);
  }
  MpRange(const MpRange& o) : MpRange() { *this = o; }
  MpRange& operator=(const MpRange& o) {
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
    return *this;
  }

  friend MpRange operator+(const MpRange& a, const MpRange& b) {
    MpRange r;
    mpfr_add(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
    mpfr_add(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
    return r;
  }
  friend MpRange operator-(const MpRange& a, const MpRange& b) {
    MpRange r;
    mpfr_sub(r.lo_, a.lo_, b.hi_, MPFR_RNDD);
    mpfr_sub(r.hi_, a.hi_, b.lo_, MPFR_RNDU);
    return r;
  }
  friend MpRange operator*(const MpRange& a, const MpRange& b) {
    MpRange r, p;
    mpfr_set_inf(r.lo_, 1);
    mpfr_set_inf(r.hi_, -1);
    for (mpfr_srcptr x : {a.lo_, a.hi_}) {
      for (mpfr_srcptr y : {b.lo_, b.hi_}) {
        mpfr_mul(p.lo_, x, y, MPFR_RNDD);
        mpfr_mul(p.hi_, x, y, MPFR_RNDU);
        mpfr_min(r.lo_, r.lo_, p.lo_, MPFR_RNDD);
        mpfr_max(r.hi_, r.hi_, p.hi_, MPFR_RNDU);
      }
    }
    return r;
  }
  friend MpRange operator*(const MpRange& a, double k) { return a * MpRange::of(k); }

  /// sin or cos of the range: f(lo) rounded outward, widened by hi - lo (both are 1-Lipschitz).
  MpRange apply(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t)) const {
    MpRange r, w;
    mpfr_sub(w.hi_, hi_, lo_, MPFR_RNDU);
    f(r.lo_, lo_, MPFR_RNDD);
    f(r.hi_, lo_, MPFR_RNDU);
    mpfr_sub(r.lo_, r.lo_, w.hi_, MPFR_RNDD);
    mpfr_add(r.hi_, r.hi_, w.hi_, MPFR_RNDU);
    return r;
  }

  static MpRange of(double x) {
    MpRange r;
    mpfr_set_d(r.lo_, x, MPFR_RNDD);  // exact
    mpfr_set_d(r.hi_, x, MPFR_RNDU);
    return r;
  }

  /// The exact real is proved inside [i.lower(), i.upper()].
  bool inside(const Interval& i) const {
    return mpfr_cmp_d(lo_, i.lower()) >= 0 && mpfr_cmp_d(hi_, i.upper()) <= 0;
  }

 private:
  mpfr_t lo_, hi_;
};

/// The value of t's polynomial at xi (t's remainder is zero in these tests).
MpRange poly_value(const TaylorModel& t, const std::vector<double>& xi) {
  const MonomialBasis& b = t.basis();
  MpRange s;
  for (int m = 0; m < b.size(); ++m) {
    MpRange term = MpRange::of(t[m]);
    for (int v = 0; v < b.variables(); ++v) {
      for (int e = 0; e < b.exponents(m)[v]; ++e) term = term * xi[v];
    }
    s = s + term;
  }
  return s;
}

bool encloses(const TaylorModel& t, const std::vector<double>& xi, const MpRange& exact) {
  return exact.inside(t.evaluate(xi));
}

TaylorModel random_model(const MonomialBasis& b, std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TaylorModel t(b);
  for (int m = 0; m < b.size(); ++m) t[m] = u(rng) * scale / (1 + b.degree(m));
  return t;
}

TEST(MonomialBasis, SizesAndProducts) {
  const MonomialBasis b(3, 4);
  EXPECT_EQ(b.size(), 35);
  EXPECT_EQ(b.degree(0), 0);
  EXPECT_EQ(b.degree(MonomialBasis::linear(2)), 1);
  const int sq = b.square(1);
  ASSERT_GE(sq, 0);
  EXPECT_EQ(b.product(MonomialBasis::linear(1), MonomialBasis::linear(1)), sq);
  EXPECT_EQ(b.product(sq, sq),
            b.product(b.product(sq, MonomialBasis::linear(1)), MonomialBasis::linear(1)));
  EXPECT_EQ(b.product(b.product(sq, sq), MonomialBasis::linear(0)), -1);  // degree 5 > 4
  EXPECT_THROW(MonomialBasis(12, 8), std::invalid_argument);
}

TEST(TaylorModel, OperationsEncloseExactValues) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int vars : {0, 1, 3, 5}) {
    const MonomialBasis b(vars, 3);
    for (int trial = 0; trial < 50; ++trial) {
      const TaylorModel a = random_model(b, rng, 2.0);
      const TaylorModel c = random_model(b, rng, 0.7);
      TaylorModel sum(b), diff(b), prod(b), scaled(b), s(b), co(b);
      tm_add(a, c, sum);
      tm_sub(a, c, diff);
      tm_mul_add(a, c, prod);
      tm_scale(a, Interval(0.3, 0.31), scaled);
      TaylorModel scratch[3] = {TaylorModel(b), TaylorModel(b), TaylorModel(b)};
      tm_sin_cos(a, s, co, std::span<TaylorModel, 3>(scratch));
      const Interval ba = a.bound();
      for (int k = 0; k < 40; ++k) {
        std::vector<double> xi(vars);
        for (double& x : xi) x = k < 2 ? (k == 0 ? -1.0 : 1.0) : u(rng);
        const MpRange va = poly_value(a, xi);
        const MpRange vc = poly_value(c, xi);
        EXPECT_TRUE(encloses(sum, xi, va + vc));
        EXPECT_TRUE(encloses(diff, xi, va - vc));
        EXPECT_TRUE(encloses(prod, xi, va * vc));
        // Both ends of the scale factor (the doubles 0.3 and 0.31 that bound it).
        EXPECT_TRUE(encloses(scaled, xi, va * 0.3) && encloses(scaled, xi, va * 0.31));
        EXPECT_TRUE(encloses(s, xi, va.apply(mpfr_sin))) << vars << " " << trial;
        EXPECT_TRUE(encloses(co, xi, va.apply(mpfr_cos)));
        EXPECT_TRUE(va.inside(ba)) << vars << " " << trial << " " << k;  // the range bound
      }
    }
  }
}

TEST(TaylorModel, BoundIsExactForQuadraticsInOneVariable) {
  const MonomialBasis b(2, 3);
  TaylorModel t(b);
  t[0] = 1.0;
  t[MonomialBasis::linear(0)] = 0.5;
  t[b.square(0)] = 1.0;  // 1 + xi/2 + xi^2 on [-1, 1]: range [15/16, 5/2]
  const Interval r = t.bound();
  EXPECT_NEAR(r.lower(), 15.0 / 16.0, 1e-15);
  EXPECT_NEAR(r.upper(), 2.5, 1e-15);
  EXPECT_TRUE(r.contains(15.0 / 16.0) && r.contains(2.5));
}

TEST(TaylorModel, LinearDominatedBoundIsTightAndSound) {
  // 3 + 0.5 x - 0.4 y - 0.02 x y + 0.01 x^2 y: extremes at corners (3.5 - 0.4 ... ), the cross
  // terms would cost 2 * (0.02 + 0.01) with a term-by-term bound.
  const MonomialBasis b(2, 3);
  TaylorModel t(b);
  t[0] = 3.0;
  t[MonomialBasis::linear(0)] = 0.5;
  t[MonomialBasis::linear(1)] = -0.4;
  const int xy = b.product(MonomialBasis::linear(0), MonomialBasis::linear(1));
  t[xy] = -0.02;
  t[b.product(b.square(0), MonomialBasis::linear(1))] = 0.01;
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const double x = -1 + i / 200.0, y = -1 + j / 200.0;
      const double v = 3 + 0.5 * x - 0.4 * y - 0.02 * x * y + 0.01 * x * x * y;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const Interval r = t.bound();
  EXPECT_LE(r.lower(), lo);
  EXPECT_GE(r.upper(), hi);
  EXPECT_LT(r.width(), (hi - lo) * (1 + 1e-3));         // 4 shrinking iterations: within 0.1 %
  EXPECT_GT(t.bound_fast().width(), r.width() + 0.05);  // the term-by-term bound is wider
}

TEST(TaylorModel, RemaindersPropagate) {
  const MonomialBasis b(1, 2);
  TaylorModel a(b), c(b), out(b);
  a.set_constant(Interval(1.0, 2.0));
  c.set_variable(Interval(-3.0, 3.0), 0);
  tm_mul_add(a, c, out);  // [1, 2] * xi3, xi3 in [-3, 3]
  EXPECT_TRUE(out.bound().contains(6.0) && out.bound().contains(-6.0));
  EXPECT_TRUE(out.evaluate(std::vector<double>{1.0}).contains(6.0));
  EXPECT_TRUE(out.evaluate(std::vector<double>{1.0}).contains(3.0));
}

}  // namespace
}  // namespace vtt
