// Unit tests of the interval type: construction, set operations, special values, Eigen boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/interval/box.hpp"
#include "core/interval/interval.hpp"
#include "core/interval/rounding.hpp"

namespace vtt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Interval, Construction) {
  EXPECT_EQ(Interval(), Interval(0.0, 0.0));
  EXPECT_TRUE(Interval(2.0, 1.0).is_empty());
  EXPECT_TRUE(Interval(kNaN, 1.0).is_empty());
  EXPECT_TRUE(Interval(kNaN).is_empty());
  EXPECT_TRUE(Interval(kInf).is_empty());
  EXPECT_TRUE(Interval(kInf, kInf).is_empty());
  EXPECT_TRUE(Interval(-kInf, -kInf).is_empty());
  EXPECT_TRUE(Interval(-kInf, kInf).is_entire());
  EXPECT_TRUE(Interval(1.5).is_point());
  EXPECT_TRUE(Interval(1.0, 2.0).is_bounded());
  EXPECT_FALSE(Interval(1.0, kInf).is_bounded());
  EXPECT_FALSE(Interval::empty().is_bounded());
  EXPECT_EQ(Interval::empty(), Interval(3.0, 1.0));
  EXPECT_FALSE(Interval::empty() == Interval(0.0));
}

TEST(Rounding, NextUpDown) {
  using rounding::next_down;
  using rounding::next_down_n;
  using rounding::next_up;
  using rounding::next_up_n;
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  for (const double x : {0.0, -0.0, tiny, -tiny, 1.0, -1.0, 1e-310, -1e-310, big, -big, 3.5}) {
    EXPECT_EQ(next_up(x), std::nextafter(x, kInf)) << x;
    EXPECT_EQ(next_down(x), std::nextafter(x, -kInf)) << x;
    double up = x, down = x;
    for (int i = 0; i < 4; ++i) {
      up = std::nextafter(up, kInf);
      down = std::nextafter(down, -kInf);
    }
    EXPECT_EQ(next_up_n(x, 4), up) << x;  // also across zero (std::nextafter skips -0)
    EXPECT_EQ(next_down_n(x, 4), down) << x;
  }
  EXPECT_EQ(next_up(kInf), kInf);
  EXPECT_EQ(next_up(-kInf), -big);
  EXPECT_EQ(next_down(kInf), big);
  EXPECT_EQ(next_up_n(big, 4), kInf);
  EXPECT_EQ(next_down_n(-kInf, 4), -kInf);
  EXPECT_TRUE(std::isnan(next_up(kNaN)));
  EXPECT_TRUE(std::isnan(next_up_n(kNaN, 3)));
}

TEST(Rounding, ExactnessShortcuts) {
  // Exact results keep their value, inexact ones move outward.
  EXPECT_EQ(rounding::mul_down(3.0, 0.25), 0.75);
  EXPECT_EQ(rounding::mul_up(-7.0, 1.0), -7.0);
  EXPECT_LT(rounding::mul_down(0.1, 3.0), 0.1 * 3.0);
  EXPECT_EQ(rounding::div_up(6.0, 3.0), 2.0);
  EXPECT_GT(rounding::div_up(1.0, 3.0), 1.0 / 3.0);
  EXPECT_EQ(rounding::sqrt_down(0.25), 0.5);
  EXPECT_LT(rounding::sqrt_down(2.0), std::sqrt(2.0));
  EXPECT_EQ(rounding::add_down(0.5, 0.25), 0.75);
  EXPECT_LT(rounding::add_down(0.1, 0.2), 0.1 + 0.2);
  // Underflow: the sign of the rounded zero bounds the product on one side.
  EXPECT_EQ(rounding::mul_down(1e-200, 1e-200), 0.0);
  EXPECT_GT(rounding::mul_up(1e-200, 1e-200), 0.0);
  EXPECT_EQ(rounding::mul_up(-1e-200, 1e-200), 0.0);
  EXPECT_LT(rounding::mul_down(-1e-200, 1e-200), 0.0);
  // A subnormal operand never claims exactness for an underflowing product.
  EXPECT_GT(rounding::mul_up(std::numeric_limits<double>::denorm_min(), 0.5), 0.0);
}

TEST(Interval, PiEnclosure) {
  // pi = 3.14159265358979323846..., strictly between the two bounds.
  EXPECT_LT(static_cast<long double>(Interval::pi().lower()), 3.14159265358979323846L);
  EXPECT_GT(static_cast<long double>(Interval::pi().upper()), 3.14159265358979323846L);
  EXPECT_EQ(Interval::pi().lower(), M_PI);
  EXPECT_EQ(Interval::pi().upper(), std::nextafter(M_PI, 4.0));
  EXPECT_EQ(Interval::two_pi().lower(), 2 * M_PI);
  EXPECT_EQ(Interval::half_pi().upper(), std::nextafter(M_PI, 4.0) / 2);
}

TEST(Interval, Accessors) {
  const Interval x(-1.0, 3.0);
  EXPECT_EQ(x.mid(), 1.0);
  EXPECT_EQ(x.rad(), 2.0);
  EXPECT_EQ(x.width(), 4.0);
  EXPECT_EQ(x.mag(), 3.0);
  EXPECT_EQ(x.mig(), 0.0);
  EXPECT_EQ(Interval(-3.0, -2.0).mig(), 2.0);
  EXPECT_EQ(Interval::entire().mid(), 0.0);
  EXPECT_EQ(Interval(0.0, kInf).mid(), std::numeric_limits<double>::max());
  EXPECT_EQ(Interval(-kInf, 0.0).mid(), -std::numeric_limits<double>::max());
  EXPECT_EQ(Interval::entire().width(), kInf);
  const double big = std::numeric_limits<double>::max();
  EXPECT_TRUE(Interval(-big, big).contains(Interval(-big, big).mid()));
  EXPECT_EQ(Interval(-big, big).width(), kInf);  // rounded upward: overflow is +inf
  EXPECT_TRUE(Interval(big / 2, big).contains(Interval(big / 2, big).mid()));
  EXPECT_TRUE(std::isnan(Interval::empty().mid()));
  EXPECT_TRUE(std::isnan(Interval::empty().width()));
  // width rounded upward: 1 - (-1e-30) is not representable.
  EXPECT_GT(Interval(-1e-30, 1.0).width(), 1.0);
  EXPECT_EQ(Interval(0.1, 0.5).width(), 0.4);  // 0.5 - 0.1 is exact here (TwoSum proves it)
}

TEST(Interval, Membership) {
  const Interval x(-1.0, 3.0);
  EXPECT_TRUE(x.contains(-1.0));
  EXPECT_TRUE(x.contains(3.0));
  EXPECT_FALSE(x.contains(3.0000001));
  EXPECT_FALSE(x.contains(kNaN));
  EXPECT_FALSE(Interval::entire().contains(kInf));
  EXPECT_TRUE(x.contains(Interval(0.0, 1.0)));
  EXPECT_TRUE(Interval::empty().subset_of(x));
  EXPECT_TRUE(x.contains(Interval::empty()));
  EXPECT_FALSE(x.subset_of(Interval::empty()));
  EXPECT_TRUE(Interval(0.0, 1.0).interior_subset_of(Interval(-1.0, 2.0)));
  EXPECT_FALSE(Interval(-1.0, 1.0).interior_subset_of(Interval(-1.0, 2.0)));
  EXPECT_TRUE(Interval(0.0, kInf).interior_subset_of(Interval::entire()));
  EXPECT_TRUE(x.intersects(Interval(3.0, 4.0)));
  EXPECT_FALSE(x.intersects(Interval(3.5, 4.0)));
  EXPECT_FALSE(x.intersects(Interval::empty()));
  EXPECT_TRUE(certainly_less(Interval(0.0, 1.0), Interval(2.0, 3.0)));
  EXPECT_FALSE(certainly_less(Interval(0.0, 2.0), Interval(2.0, 3.0)));
  EXPECT_TRUE(possibly_less(Interval(0.0, 2.5), Interval(2.0, 3.0)));
}

TEST(Interval, HullIntersectBisectInflate) {
  EXPECT_EQ(hull(Interval(0.0, 1.0), Interval(3.0, 4.0)), Interval(0.0, 4.0));
  EXPECT_EQ(hull(Interval::empty(), Interval(3.0, 4.0)), Interval(3.0, 4.0));
  EXPECT_EQ(intersect(Interval(0.0, 2.0), Interval(1.0, 4.0)), Interval(1.0, 2.0));
  EXPECT_TRUE(intersect(Interval(0.0, 1.0), Interval(2.0, 4.0)).is_empty());
  EXPECT_TRUE(intersect(Interval(0.0, 1.0), Interval::empty()).is_empty());
  auto [l, r] = bisect(Interval(0.0, 4.0));
  EXPECT_EQ(l, Interval(0.0, 2.0));
  EXPECT_EQ(r, Interval(2.0, 4.0));
  auto [l2, r2] = bisect(Interval(0.0, 4.0), 0.25);
  EXPECT_EQ(l2, Interval(0.0, 1.0));
  EXPECT_EQ(r2, Interval(1.0, 4.0));
  auto [l3, r3] = bisect(Interval::entire());
  EXPECT_EQ(l3, Interval(-kInf, 0.0));
  EXPECT_EQ(r3, Interval(0.0, kInf));
  const Interval inf = inflate(Interval(1.0, 2.0), 0.5, 0.25);
  EXPECT_TRUE(inf.contains(Interval(0.25, 2.75)));
  EXPECT_LT(inf.width(), 2.5 + 1e-12);
  EXPECT_TRUE(inflate(Interval::empty(), 1.0).is_empty());
}

TEST(Interval, ArithmeticBasics) {
  EXPECT_EQ(Interval(1.0, 2.0) + Interval(3.0, 4.0), Interval(4.0, 6.0));  // exact sums stay tight
  EXPECT_EQ(Interval(1.0, 2.0) - Interval(3.0, 4.0), Interval(-3.0, -1.0));
  EXPECT_EQ(Interval(0.0) * Interval::entire(), Interval(0.0));  // 0 * inf = 0
  EXPECT_EQ(Interval(-1.0, 2.0) * Interval(-3.0, 4.0), Interval(-6.0, 8.0));
  EXPECT_EQ(Interval(-1.0, 2.0) * Interval(3.0, 4.0), Interval(-4.0, 8.0));
  EXPECT_EQ(Interval(-2.0, -1.0) * Interval(-3.0, 4.0), Interval(-8.0, 6.0));
  const Interval s = Interval(0.1) + Interval(0.2);  // 0.1 + 0.2 is inexact
  EXPECT_TRUE(s.contains(0.30000000000000004));
  EXPECT_LT(s.lower(), s.upper());
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0, 0.0), Interval::empty());
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0, 4.0), Interval(0.25, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-4.0, 0.0), Interval(-kInf, -0.25));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 4.0), Interval::entire());
  EXPECT_EQ(Interval(-1.0, 2.0) / Interval(1.0, 4.0), Interval(-1.0, 2.0));
  EXPECT_EQ(sqr(Interval(-2.0, 3.0)), Interval(0.0, 9.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 2), Interval(0.0, 9.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 3), Interval(-8.0, 27.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 0), Interval(1.0));
  EXPECT_EQ(pow(Interval(-2.0, 2.0), -2), Interval(0.25, kInf));
  EXPECT_EQ(pow(Interval(2.0, 4.0), -1), Interval(0.25, 0.5));
  EXPECT_EQ(sqrt(Interval(-4.0, 4.0)).lower(), 0.0);
  EXPECT_TRUE(sqrt(Interval(-4.0, 4.0)).contains(2.0));
  EXPECT_LE(sqrt(Interval(-4.0, 4.0)).upper(), std::nextafter(2.0, 3.0));
  EXPECT_TRUE(sqrt(Interval(-4.0, -1.0)).is_empty());
  EXPECT_EQ(abs(Interval(-3.0, 2.0)), Interval(0.0, 3.0));
  EXPECT_EQ(min(Interval(-3.0, 2.0), Interval(0.0, 1.0)), Interval(-3.0, 1.0));
  EXPECT_EQ(max(Interval(-3.0, 2.0), Interval(0.0, 1.0)), Interval(0.0, 2.0));
  EXPECT_TRUE((Interval::empty() + Interval(1.0)).is_empty());
  EXPECT_TRUE((Interval::empty() * Interval(0.0)).is_empty());
  EXPECT_TRUE((Interval(1.0) / Interval::empty()).is_empty());
  EXPECT_TRUE(exp(Interval::empty()).is_empty());
  EXPECT_TRUE(sin(Interval::empty()).is_empty());
}

TEST(Interval, Unbounded) {
  const Interval pos(1.0, kInf), neg(-kInf, -1.0), all = Interval::entire();
  EXPECT_EQ(pos + Interval(1.0, 2.0), Interval(2.0, kInf));
  EXPECT_EQ(neg - pos, Interval(-kInf, -2.0));
  EXPECT_EQ(pos * Interval(-1.0), Interval(-kInf, -1.0));
  EXPECT_EQ(all * Interval(0.0), Interval(0.0));
  EXPECT_EQ(Interval(0.0, kInf) * Interval(-kInf, 0.0), Interval(-kInf, 0.0));
  EXPECT_EQ(pos * neg, Interval(-kInf, -1.0));
  EXPECT_EQ(Interval(-1.0, 1.0) * pos, all);
  EXPECT_EQ(pos / pos, Interval(0.0, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / pos, Interval(0.0, 2.0));
  EXPECT_EQ(pos / Interval(0.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(all / Interval(2.0), all);
  EXPECT_EQ(sqr(neg), Interval(1.0, kInf));
  EXPECT_EQ(pow(neg, 3), Interval(-kInf, -1.0));
  EXPECT_EQ(pow(pos, -2), Interval(0.0, 1.0));
  EXPECT_EQ(sqrt(Interval(-kInf, 4.0)), Interval(0.0, 2.0));
  EXPECT_EQ(exp(all), Interval(0.0, kInf));
  EXPECT_EQ(log(Interval(0.0, kInf)), all);
  EXPECT_EQ(abs(all), Interval(0.0, kInf));
  EXPECT_EQ(cos(pos), Interval(-1.0, 1.0));
  EXPECT_TRUE(tan(pos).is_entire());
  const Interval a = atan(pos);
  EXPECT_TRUE(a.contains(M_PI / 2) && a.upper() <= Interval::kPiHi / 2);
  EXPECT_TRUE(atan2(pos, Interval(1.0, kInf)).contains(Interval(1e-300, M_PI / 2)));
  EXPECT_TRUE(atan2(pos, Interval(1.0, kInf)).subset_of(Interval(0.0, Interval::kPiHi / 2)));
}

TEST(Interval, Overflow) {
  const double big = std::numeric_limits<double>::max();
  const Interval s = Interval(big) + Interval(big);
  EXPECT_EQ(s.lower(), big);
  EXPECT_EQ(s.upper(), kInf);
  const Interval p = Interval(1e300) * Interval(1e300);
  EXPECT_EQ(p.upper(), kInf);
  EXPECT_EQ(p.lower(), big);
}

TEST(Interval, ElementarySpecialValues) {
  EXPECT_EQ(exp(Interval(0.0)), Interval(1.0));
  EXPECT_EQ(log(Interval(1.0)), Interval(0.0));
  EXPECT_EQ(sin(Interval(0.0)), Interval(0.0));
  EXPECT_EQ(cos(Interval(0.0)), Interval(1.0));
  EXPECT_EQ(exp(Interval(-kInf, 0.0)), Interval(0.0, 1.0));
  EXPECT_EQ(log(Interval(0.0, 1.0)), Interval(-kInf, 0.0));
  EXPECT_TRUE(log(Interval(-2.0, 0.0)).is_empty());
  EXPECT_EQ(sin(Interval::entire()), Interval(-1.0, 1.0));
  EXPECT_EQ(cos(Interval(0.0, 7.0)), Interval(-1.0, 1.0));
  EXPECT_EQ(sin(Interval(1.0, 2.0)).upper(), 1.0);   // pi/2 inside
  EXPECT_EQ(cos(Interval(3.0, 3.5)).lower(), -1.0);  // pi inside
  EXPECT_TRUE(cos(Interval(0.5, 1.0)).upper() < 1.0);
  // An interval ending on the double nearest pi/2 (just below pi/2) includes the maximum.
  EXPECT_EQ(sin(Interval(1.0, Interval::half_pi().lower())).upper(), 1.0);
  EXPECT_TRUE(atan2(Interval(1.0), Interval(0.0)).contains(M_PI / 2));
  EXPECT_TRUE(atan2(Interval(0.0), Interval(-1.0)).contains(M_PI));
  EXPECT_FALSE(atan2(Interval(0.0), Interval(-1.0)).contains(-M_PI));
  EXPECT_EQ(atan2(Interval(-1.0, 1.0), Interval(-2.0, -1.0)),
            Interval(-Interval::kPiHi, Interval::kPiHi));
  EXPECT_EQ(atan2(Interval(-1.0, 1.0), Interval(-1.0, 1.0)),
            Interval(-Interval::kPiHi, Interval::kPiHi));
  EXPECT_EQ(atan2(Interval(0.0), Interval(1.0, 2.0)), Interval(0.0));
  EXPECT_TRUE(tan(Interval(1.0, 2.0)).is_entire());
  EXPECT_TRUE(atan(Interval::entire()).contains(Interval(-M_PI / 2, M_PI / 2)));
}

TEST(Interval, Printing) {
  std::ostringstream os;
  os << Interval(0.1, 1.0) << ' ' << Interval::empty() << ' ' << Interval::entire();
  EXPECT_EQ(os.str(), "[0.10000000000000001, 1] [empty] [-inf, inf]");
}

TEST(Box, EigenOperations) {
  IBox<3> a;
  a << Interval(0.0, 1.0), Interval(-1.0, 1.0), Interval(2.0);
  Eigen::Matrix3d m;
  m << 1, 2, 0, 0, 1, 0, -1, 0, 3;
  const IBox<3> ma = m.cast<Interval>() * a;
  EXPECT_EQ(ma(0), Interval(-2.0, 3.0));
  EXPECT_EQ(ma(1), Interval(-1.0, 1.0));
  EXPECT_EQ(ma(2), Interval(5.0, 6.0));
  const IBox<3> mixed = m * a;  // double matrix times interval vector
  EXPECT_EQ(mixed, ma);
  const IBox<3> sum = a + a;
  EXPECT_EQ(sum(2), Interval(4.0));
  EXPECT_EQ(a.dot(a), Interval(3.0, 6.0));  // [0,1] + [-1,1] (x * x, not sqr) + 4
  IVector d = a;
  IMatrix dm = m.cast<Interval>();
  const IVector dma = dm * d;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(dma(i).contains(ma(i)));

  EXPECT_EQ(a.squaredNorm(), Interval(4.0, 6.0));  // abs2 is sqr: [0,1] + [0,1] + 4
  EXPECT_TRUE(a.norm().contains(2.0));
  EXPECT_EQ(a.cwiseAbs()(1), Interval(0.0, 1.0));
  EXPECT_EQ(a.sum(), Interval(1.0, 4.0));
  EXPECT_EQ(mid(a), Eigen::Vector3d(0.5, 0.0, 2.0));
  EXPECT_EQ(width(a), Eigen::Vector3d(1.0, 2.0, 0.0));
  EXPECT_EQ(max_width(a), 2.0);
  EXPECT_EQ(widest_dim(a), 1);
  EXPECT_TRUE(contains(a, Eigen::Vector3d(0.5, 0.0, 2.0)));
  EXPECT_FALSE(contains(a, Eigen::Vector3d(0.5, 0.0, 2.1)));
  EXPECT_TRUE(subset_of(a, hull(a, inflate(a, 1.0))));
  EXPECT_TRUE(interior_subset_of(a, inflate(a, 1e-9)));
  EXPECT_FALSE(interior_subset_of(a, a));
  auto [lo, hi] = bisect(a);
  EXPECT_EQ(lo(1), Interval(-1.0, 0.0));
  EXPECT_EQ(hi(1), Interval(0.0, 1.0));
  EXPECT_EQ(lo(0), a(0));
  auto [l0, h0] = bisect(a, 0);
  EXPECT_EQ(l0(0), Interval(0.0, 0.5));
  EXPECT_EQ(h0(0), Interval(0.5, 1.0));
  IBox<3> b = a;
  b(2) = Interval(5.0, 6.0);
  EXPECT_TRUE(is_empty(intersect(a, b)));
  EXPECT_FALSE(is_empty(a));
  EXPECT_EQ(hull(a, b)(2), Interval(2.0, 6.0));
  EXPECT_TRUE(subset_of(intersect(a, b), a));
}

}  // namespace
}  // namespace vtt
