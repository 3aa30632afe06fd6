#pragma once
// vtt::Interval: a closed interval of reals with double bounds and sound outward rounding.
//
// Semantics (set-based, in the spirit of IEEE 1788):
// - An Interval is a closed connected subset of the reals: empty, [a, b] with a <= b, or
//   unbounded ([-inf, b], [a, +inf], entire). Infinite bounds are limits, never members:
//   contains(inf) is false and Interval(inf) is empty.
// - The empty interval is stored as NaN bounds, so arithmetic propagates it without branches.
//   Any operation with an empty operand returns empty. Nothing throws.
// - Every operation returns an enclosure of the exact range {f(x) : x in X}, restricted to the
//   domain of f (sqrt and log drop the part of X outside their domain; division by an interval
//   containing 0 returns the hull of the possibly two-piece result, possibly entire;
//   division by [0, 0] is empty). 0 * inf is 0 (products of an interval with [0, 0] are 0).
// - operator== is SET equality (same bounds, or both empty); there is deliberately no <, <=:
//   use certainly_less() / possibly_less() so that no comparison pretends to be total.
//
// Rounding strategy (rounding.hpp). The FPU stays in round-to-nearest (other code relies on
// it; switching modes also costs more than the arithmetic). + - * / sqrt are correctly rounded
// by IEEE-754, so the nearest double is within half an ulp of the exact result, and moving it
// one double outward (inlined, branch-free bit arithmetic) gives a bound. The step is skipped
// when the result is cheaply proved exact, which keeps point and integer computations tight:
// TwoSum's error term for + and - (also decides the direction: a correctly directed bound),
// a zero operand, products whose significands have at most 53 significant bits together
// (small integers, powers of two) and quotients / square roots verified by such a product.
// Underflowed products keep the side bounded by the signed zero. Overflow rounds toward
// +-DBL_MAX on the inner side and to +-inf on the outer side. Requires SSE2 doubles, no FMA
// contraction (-ffp-contract=off, the default with -std=c++20) and no -ffast-math.
//
// Elementary functions (elementary.cpp) wrap glibc's libm, which is not correctly rounded.
// Error bound used: 2 ulps of the exact value, for exp, log, sin, cos, tan, atan and atan2 on
// any double argument (glibc reduces trig arguments exactly, with Payne-Hanek, at any size).
// Why it holds: glibc's x86_64 ulps table (sysdeps/x86_64/fpu/libm-test-ulps, the source of
// the manual's "Errors in Math Functions" table) lists at most 1 ulp for each of these in
// round-to-nearest, and the implementations used since glibc 2.28 (exp, log, sin, cos) are
// designed for about 0.52 ulp; those figures are measured, not proven, hence a safety factor
// of 2. Each libm value is widened by kLibmUlps = 4 doubles per side: 4 steps cover 2 ulps of
// the exact value even when it lies in the binade above (where steps are half as large).
// Checked, not assumed: the MPFR suite (tests/unit/core/interval) measures the libm error on
// every sampled point, adversarial ones included, and fails above 1 ulp (the maxima it prints:
// BENCHMARKS.md, "libm error").
// Exact special values stay tight: exp(0) = 1, log(1) = 0, sin(0) = atan(0) = tan(0) = 0,
// cos(0) = 1, atan2(+0, x > 0) = 0. Results are clamped to the
// true ranges ([-1, 1]; [0, inf]; +-pi/2 and +-pi with outward bounds of pi).
// sin / cos / tan: the monotone pieces are found by locating the extrema (poles for tan)
// (k + shift) pi with outward-rounded bounds of x / pi (products with an enclosure of 1 / pi),
// so an interval whose end is within rounding of k pi / 2 always gets the extremum +-1 (or the
// pole: entire). This may add an extremum an end misses by less than |x| 2^-52, which costs
// under an ulp for |x| < 1e7. |x| > 2^50 gives [-1, 1] (tan: entire).
#include <cmath>
#include <iosfwd>
#include <limits>
#include <utility>

#include "core/interval/rounding.hpp"

namespace vtt {

class Interval {
 public:
  /// [0, 0] (Eigen value-initialises scalars to zero).
  constexpr Interval() noexcept = default;
  /// The point [x, x]; empty if x is NaN or infinite (infinity is not a real number).
  constexpr Interval(double x) noexcept  // NOLINT(google-explicit-constructor): scalar promotion
      : lo_(x - x == 0.0 ? x : kNaN), hi_(x - x == 0.0 ? x : kNaN) {}  // x - x: NaN unless finite
  /// [lo, hi]; empty if lo > hi, a bound is NaN, lo == +inf or hi == -inf.
  constexpr Interval(double lo, double hi) noexcept
      : lo_(valid(lo, hi) ? lo : kNaN), hi_(valid(lo, hi) ? hi : kNaN) {}

  static constexpr Interval empty() noexcept { return {kNaN, kNaN, Raw{}}; }
  static constexpr Interval entire() noexcept { return {-kInf, kInf, Raw{}}; }
  /// Enclosures of pi, 2 pi and pi / 2 (one double wide; the nearest double is below pi).
  static constexpr Interval pi() noexcept { return {kPiLo, kPiHi, Raw{}}; }
  static constexpr Interval two_pi() noexcept { return {2.0 * kPiLo, 2.0 * kPiHi, Raw{}}; }
  static constexpr Interval half_pi() noexcept { return {0.5 * kPiLo, 0.5 * kPiHi, Raw{}}; }

  /// Bounds; NaN for the empty interval.
  constexpr double lower() const noexcept { return lo_; }
  constexpr double upper() const noexcept { return hi_; }

  constexpr bool is_empty() const noexcept { return lo_ != lo_; }  // NaN test, constexpr
  constexpr bool is_entire() const noexcept { return lo_ == -kInf && hi_ == kInf; }
  /// Non-empty with finite bounds.
  constexpr bool is_bounded() const noexcept { return lo_ > -kInf && hi_ < kInf; }
  constexpr bool is_point() const noexcept { return lo_ == hi_; }

  /// A double inside the interval (the rounded midpoint; 0 for entire, +-DBL_MAX for
  /// half-unbounded intervals), NaN if empty.
  double mid() const noexcept;
  /// An upper bound of the distance from mid() to either bound; NaN if empty.
  double rad() const noexcept;
  /// hi - lo rounded upward (inf if unbounded), NaN if empty.
  double width() const noexcept { return rounding::sub_up(hi_, lo_); }
  /// max |x| over the interval; NaN if empty.
  double mag() const noexcept { return std::fmax(std::fabs(lo_), std::fabs(hi_)); }
  /// min |x| over the interval; NaN if empty.
  double mig() const noexcept;

  /// x in the interval (false for NaN and infinities).
  constexpr bool contains(double x) const noexcept { return lo_ <= x && x <= hi_ && x - x == 0; }
  /// y is a subset of *this (empty is a subset of everything).
  constexpr bool contains(const Interval& y) const noexcept { return y.subset_of(*this); }
  constexpr bool subset_of(const Interval& y) const noexcept {
    return is_empty() || (y.lo_ <= lo_ && hi_ <= y.hi_);
  }
  /// *this lies in the interior of y (an infinite bound of y counts as interior).
  constexpr bool interior_subset_of(const Interval& y) const noexcept {
    return is_empty() || ((y.lo_ < lo_ || y.lo_ == -kInf) && (hi_ < y.hi_ || y.hi_ == kInf));
  }
  constexpr bool intersects(const Interval& y) const noexcept {
    return lo_ <= y.hi_ && y.lo_ <= hi_;  // false if either is empty (NaN compares false)
  }

  Interval& operator+=(const Interval& y) noexcept;
  Interval& operator-=(const Interval& y) noexcept;
  Interval& operator*=(const Interval& y) noexcept;
  Interval& operator/=(const Interval& y) noexcept;

  /// Set equality: same bounds, or both empty.
  friend constexpr bool operator==(const Interval& x, const Interval& y) noexcept {
    return (x.lo_ == y.lo_ && x.hi_ == y.hi_) || (x.is_empty() && y.is_empty());
  }

  /// Builds [lo, hi] from bounds the caller guarantees to be a valid interval or NaN/NaN.
  /// Skips the validation of the public constructor (hot path of the arithmetic).
  static constexpr Interval from_bounds_unchecked(double lo, double hi) noexcept {
    return {lo, hi, Raw{}};
  }

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  /// Nearest double below pi (0x1.921fb54442d18p+1) and the next one above it.
  static constexpr double kPiLo = 0x1.921fb54442d18p+1;
  static constexpr double kPiHi = 0x1.921fb54442d19p+1;
  /// 1 / pi = 0.318309886183790671537...: the nearest double (above it) and the one below.
  static constexpr double kInvPiLo = 0x1.45f306dc9c882p-2;
  static constexpr double kInvPiHi = 0x1.45f306dc9c883p-2;

 private:
  struct Raw {};
  constexpr Interval(double lo, double hi, Raw /*unchecked*/) noexcept : lo_(lo), hi_(hi) {}
  static constexpr bool valid(double lo, double hi) noexcept {
    return lo <= hi && lo < kInf && hi > -kInf;
  }

  double lo_ = 0.0;
  double hi_ = 0.0;
};

// ---- set operations -------------------------------------------------------------------------

/// Smallest interval containing both (the convex hull of the union).
Interval hull(const Interval& x, const Interval& y) noexcept;
/// Intersection (empty if disjoint).
Interval intersect(const Interval& x, const Interval& y) noexcept;
/// Splits at lo + ratio * (hi - lo) (ratio in (0, 1); rounded, clamped inside); both halves
/// share the split point. Unbounded intervals split at mid(). Empty gives (empty, empty).
std::pair<Interval, Interval> bisect(const Interval& x, double ratio = 0.5) noexcept;
/// [lo - d, hi + d] with d = abs + rel * width(x), all rounded outward (abs, rel >= 0).
Interval inflate(const Interval& x, double abs, double rel = 0.0) noexcept;

/// x.upper() < y.lower(): every element of x is below every element of y.
constexpr bool certainly_less(const Interval& x, const Interval& y) noexcept {
  return x.upper() < y.lower();
}
/// x.lower() < y.upper(): some element of x is below some element of y.
constexpr bool possibly_less(const Interval& x, const Interval& y) noexcept {
  return x.lower() < y.upper();
}

// ---- arithmetic (inline: the hot path) ------------------------------------------------------

inline Interval operator+(const Interval& x) noexcept { return x; }
inline Interval operator-(const Interval& x) noexcept {
  return Interval::from_bounds_unchecked(-x.upper(), -x.lower());
}

inline Interval operator+(const Interval& x, const Interval& y) noexcept {
  return Interval::from_bounds_unchecked(rounding::add_down(x.lower(), y.lower()),
                                         rounding::add_up(x.upper(), y.upper()));
}

inline Interval operator-(const Interval& x, const Interval& y) noexcept {
  return Interval::from_bounds_unchecked(rounding::sub_down(x.lower(), y.upper()),
                                         rounding::sub_up(x.upper(), y.lower()));
}

namespace detail {
Interval mul_slow(const Interval& x, const Interval& y) noexcept;
Interval div_slow(const Interval& x, const Interval& y) noexcept;
}  // namespace detail

inline Interval operator*(const Interval& x, const Interval& y) noexcept {
  using rounding::mul_down;
  using rounding::mul_up;
  const double a = x.lower(), b = x.upper(), c = y.lower(), d = y.upper();
  // Fast paths for the common sign patterns; mixed signs, empties go to the general case.
  if (a >= 0.0) {
    if (c >= 0.0) return Interval::from_bounds_unchecked(mul_down(a, c), mul_up(b, d));
    if (d <= 0.0) return Interval::from_bounds_unchecked(mul_down(b, c), mul_up(a, d));
  } else if (b <= 0.0) {
    if (c >= 0.0) return Interval::from_bounds_unchecked(mul_down(a, d), mul_up(b, c));
    if (d <= 0.0) return Interval::from_bounds_unchecked(mul_down(b, d), mul_up(a, c));
  }
  return detail::mul_slow(x, y);
}

inline Interval operator/(const Interval& x, const Interval& y) noexcept {
  using rounding::div_down;
  using rounding::div_up;
  const double a = x.lower(), b = x.upper(), c = y.lower(), d = y.upper();
  if (c > 0.0) {
    if (a >= 0.0) return Interval::from_bounds_unchecked(div_down(a, d), div_up(b, c));
    if (b <= 0.0) return Interval::from_bounds_unchecked(div_down(a, c), div_up(b, d));
    return Interval::from_bounds_unchecked(div_down(a, c), div_up(b, c));
  }
  if (d < 0.0) {
    if (a >= 0.0) return Interval::from_bounds_unchecked(div_down(b, d), div_up(a, c));
    if (b <= 0.0) return Interval::from_bounds_unchecked(div_down(b, c), div_up(a, d));
    return Interval::from_bounds_unchecked(div_down(b, d), div_up(a, d));
  }
  return detail::div_slow(x, y);  // 0 in y, or an empty operand
}

inline Interval operator+(const Interval& x, double y) noexcept { return x + Interval(y); }
inline Interval operator+(double x, const Interval& y) noexcept { return Interval(x) + y; }
inline Interval operator-(const Interval& x, double y) noexcept { return x - Interval(y); }
inline Interval operator-(double x, const Interval& y) noexcept { return Interval(x) - y; }
inline Interval operator*(const Interval& x, double y) noexcept { return x * Interval(y); }
inline Interval operator*(double x, const Interval& y) noexcept { return Interval(x) * y; }
inline Interval operator/(const Interval& x, double y) noexcept { return x / Interval(y); }
inline Interval operator/(double x, const Interval& y) noexcept { return Interval(x) / y; }

inline Interval& Interval::operator+=(const Interval& y) noexcept { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) noexcept { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) noexcept { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) noexcept { return *this = *this / y; }

/// x^2 (tighter than x * x: the result is non-negative and exact 0 stays 0).
inline Interval sqr(const Interval& x) noexcept {
  using rounding::mul_down;
  using rounding::mul_up;
  const double a = x.lower(), b = x.upper();
  if (a >= 0.0) return Interval::from_bounds_unchecked(mul_down(a, a), mul_up(b, b));
  if (b <= 0.0) return Interval::from_bounds_unchecked(mul_down(b, b), mul_up(a, a));
  if (x.is_empty()) return x;
  const double m = std::fmax(-a, b);
  return Interval::from_bounds_unchecked(0.0, mul_up(m, m));
}

/// sqrt over x intersected with [0, inf); empty if x < 0.
inline Interval sqrt(const Interval& x) noexcept {
  if (!(x.upper() >= 0.0)) return Interval::empty();  // empty or entirely negative
  const double lo = x.lower() > 0.0 ? rounding::sqrt_down(x.lower()) : 0.0;
  return Interval::from_bounds_unchecked(lo, rounding::sqrt_up(x.upper()));
}

/// |x| (exact).
Interval abs(const Interval& x) noexcept;
/// Elementwise min / max of the two ranges (exact).
Interval min(const Interval& x, const Interval& y) noexcept;
Interval max(const Interval& x, const Interval& y) noexcept;
/// x^n for integer n (x^0 = [1, 1] for non-empty x; negative n is 1 / x^-n); even powers of
/// an interval straddling 0 have lower bound exactly 0.
Interval pow(const Interval& x, int n) noexcept;

/// Enclosures of the transcendental functions; error bounds in the header comment.
Interval exp(const Interval& x) noexcept;
/// log over x intersected with (0, inf) ([-inf, ...] if x reaches 0, empty if x <= 0).
Interval log(const Interval& x) noexcept;
Interval sin(const Interval& x) noexcept;
Interval cos(const Interval& x) noexcept;
/// tan; entire if x contains a pole (k + 1/2) pi (located with an enclosure of pi).
Interval tan(const Interval& x) noexcept;
Interval atan(const Interval& x) noexcept;
/// Range of the angle atan2(y, x) in [-pi, pi] over the box y x x (note the argument order,
/// as std::atan2). If the box contains the origin or crosses the negative x axis
/// (y.lower() < 0 <= y.upper() and x.lower() < 0) the result is [-pi, pi]: no unwrapping.
Interval atan2(const Interval& y, const Interval& x) noexcept;

/// Prints [lo, hi] with 17 significant digits (round-trips), or [empty].
std::ostream& operator<<(std::ostream& os, const Interval& x);

}  // namespace vtt
