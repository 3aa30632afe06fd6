#include "core/interval/interval.hpp"

#include <algorithm>
#include <limits>
#include <ostream>

namespace vtt {

namespace {
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = Interval::kInf;
}  // namespace

double Interval::mid() const noexcept {
  if (is_empty()) return kNaN;
  if (lo_ == -kInf) return hi_ == kInf ? 0.0 : -kMax;
  if (hi_ == kInf) return kMax;
  double m = 0.5 * (lo_ + hi_);  // exact halving of a rounded sum: stays in [lo, hi]
  if (!std::isfinite(m)) m = 0.5 * lo_ + 0.5 * hi_;  // lo + hi overflowed
  return std::clamp(m, lo_, hi_);
}

double Interval::rad() const noexcept {
  const double m = mid();
  return std::max(rounding::sub_up(m, lo_), rounding::sub_up(hi_, m));
}

double Interval::mig() const noexcept {
  if (is_empty()) return kNaN;
  if (lo_ <= 0.0 && 0.0 <= hi_) return 0.0;
  return std::min(std::fabs(lo_), std::fabs(hi_));
}

Interval hull(const Interval& x, const Interval& y) noexcept {
  if (x.is_empty()) return y;
  if (y.is_empty()) return x;
  return Interval::from_bounds_unchecked(std::min(x.lower(), y.lower()),
                                         std::max(x.upper(), y.upper()));
}

Interval intersect(const Interval& x, const Interval& y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return {std::max(x.lower(), y.lower()), std::min(x.upper(), y.upper())};  // empty if disjoint
}

std::pair<Interval, Interval> bisect(const Interval& x, double ratio) noexcept {
  if (x.is_empty()) return {x, x};
  const double lo = x.lower(), hi = x.upper();
  double m = x.mid();
  if (ratio != 0.5 && x.is_bounded()) {
    m = lo * (1.0 - ratio) + hi * ratio;     // no overflow for ratio in [0, 1], unlike hi - lo
    if (!(m >= lo && m <= hi)) m = x.mid();  // ratio out of range or NaN
  }
  return {Interval::from_bounds_unchecked(lo, m), Interval::from_bounds_unchecked(m, hi)};
}

Interval inflate(const Interval& x, double abs, double rel) noexcept {
  if (x.is_empty()) return x;
  const double d = rounding::add_up(std::fabs(abs), rounding::mul_up(std::fabs(rel), x.width()));
  return Interval::from_bounds_unchecked(rounding::sub_down(x.lower(), d),
                                         rounding::add_up(x.upper(), d));
}

namespace detail {

Interval mul_slow(const Interval& x, const Interval& y) noexcept {
  using rounding::mul_down;
  using rounding::mul_up;
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lower(), b = x.upper(), c = y.lower(), d = y.upper();
  // Here x or y straddles 0 strictly (the sign-definite cases are inline).
  if (a < 0.0 && b > 0.0) {
    if (c >= 0.0) return Interval::from_bounds_unchecked(mul_down(a, d), mul_up(b, d));
    if (d <= 0.0) return Interval::from_bounds_unchecked(mul_down(b, c), mul_up(a, c));
    return Interval::from_bounds_unchecked(std::min(mul_down(a, d), mul_down(b, c)),
                                           std::max(mul_up(a, c), mul_up(b, d)));
  }
  if (a >= 0.0) return Interval::from_bounds_unchecked(mul_down(b, c), mul_up(b, d));
  return Interval::from_bounds_unchecked(mul_down(a, d), mul_up(a, c));  // b <= 0
}

Interval div_slow(const Interval& x, const Interval& y) noexcept {
  using rounding::div_down;
  using rounding::div_up;
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  const double a = x.lower(), b = x.upper(), c = y.lower(), d = y.upper();
  // Here c <= 0 <= d.
  if (c == 0.0 && d == 0.0) return Interval::empty();   // no real quotient exists
  if (a <= 0.0 && b >= 0.0) return Interval::entire();  // 0 / 0-ish: every real is a limit
  if (c == 0.0) {                                       // y = [0, d], d > 0
    if (a > 0.0) return Interval::from_bounds_unchecked(div_down(a, d), kInf);
    return Interval::from_bounds_unchecked(-kInf, div_up(b, d));
  }
  if (d == 0.0) {  // y = [c, 0], c < 0
    if (a > 0.0) return Interval::from_bounds_unchecked(-kInf, div_up(a, c));
    return Interval::from_bounds_unchecked(div_down(b, c), kInf);
  }
  return Interval::entire();  // c < 0 < d: two unbounded pieces, their hull is entire
}

}  // namespace detail

Interval abs(const Interval& x) noexcept {
  if (x.lower() >= 0.0) return x;
  if (x.upper() <= 0.0) return -x;
  if (x.is_empty()) return x;
  return Interval::from_bounds_unchecked(0.0, std::max(-x.lower(), x.upper()));
}

Interval min(const Interval& x, const Interval& y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return Interval::from_bounds_unchecked(std::min(x.lower(), y.lower()),
                                         std::min(x.upper(), y.upper()));
}

Interval max(const Interval& x, const Interval& y) noexcept {
  if (x.is_empty() || y.is_empty()) return Interval::empty();
  return Interval::from_bounds_unchecked(std::max(x.lower(), y.lower()),
                                         std::max(x.upper(), y.upper()));
}

namespace {

// m^n for m >= 0 by binary exponentiation; every product rounded in the same direction is a
// bound because multiplication of non-negative numbers is monotone in each factor.
template <bool kUp>
double pow_nonneg(double m, unsigned long long n) noexcept {
  double result = 1.0;
  bool first = true;  // the first factor is taken exactly instead of rounding 1 * base
  for (double base = m; n != 0; n >>= 1U) {
    if ((n & 1U) != 0) {
      result =
          first ? base : (kUp ? rounding::mul_up(result, base) : rounding::mul_down(result, base));
      first = false;
    }
    if (n > 1) base = kUp ? rounding::mul_up(base, base) : rounding::mul_down(base, base);
  }
  return result;
}

// x^n for n >= 1.
Interval pow_positive(const Interval& x, unsigned long long n) noexcept {
  if (n % 2 == 0) {
    return Interval::from_bounds_unchecked(pow_nonneg<false>(x.mig(), n),
                                           pow_nonneg<true>(x.mag(), n));
  }
  const double a = x.lower(), b = x.upper();  // odd power: increasing
  const double lo = a >= 0.0 ? pow_nonneg<false>(a, n) : -pow_nonneg<true>(-a, n);
  const double hi = b >= 0.0 ? pow_nonneg<true>(b, n) : -pow_nonneg<false>(-b, n);
  return Interval::from_bounds_unchecked(lo, hi);
}

}  // namespace

Interval pow(const Interval& x, int n) noexcept {
  if (x.is_empty()) return x;
  if (n == 0) return Interval(1.0);
  // Through long long so that n = INT_MIN negates without overflow.
  const long long wide = n;
  if (wide > 0) return pow_positive(x, static_cast<unsigned long long>(wide));
  const auto m = static_cast<unsigned long long>(-wide);
  // Both 1 / x^m and (1 / x)^m enclose the range; the first is tighter in general (one
  // rounding of 1 / x amplified m times is avoided) but divides by an overflowed bound when x^m
  // leaves the double range, where the second keeps tiny results tiny. With 0 in x only the
  // first keeps the even-power lower bound 1 / mag^m.
  const Interval direct = Interval(1.0) / pow_positive(x, m);
  if (x.contains(0.0)) return direct;
  return intersect(direct, pow_positive(Interval(1.0) / x, m));
}

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  if (x.is_empty()) return os << "[empty]";
  const auto flags = os.flags();
  const auto precision = os.precision(17);
  os.unsetf(std::ios_base::floatfield);
  os << '[' << x.lower() << ", " << x.upper() << ']';
  os.flags(flags);
  os.precision(precision);
  return os;
}

}  // namespace vtt
