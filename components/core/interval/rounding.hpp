#pragma once
// Directed rounding without touching the FPU rounding mode.
//
// Every function here returns a bound on the exact real result of one IEEE-754 binary64
// operation: *_down(...) <= exact <= *_up(...). The operation is done in the default
// round-to-nearest mode (which IEEE-754 makes correctly rounded for + - * / sqrt, so the
// nearest double is at most half an ulp away) and then moved one double outward. Where the
// exact result is cheaply known to be representable (a zero operand, an exact sum detected by
// TwoSum) it is kept, so that exact computations stay tight.
//
// Assumptions, all true for gcc/clang on x86_64 with SSE2 (the only target of vtt):
// - round-to-nearest is the current mode (vtt never changes it);
// - no excess precision (SSE2, not x87) and no floating-point contraction into FMA
//   (-std=c++20 without GNU extensions sets -ffp-contract=off; -ffast-math is never used).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vtt::rounding {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Smallest double strictly greater than x (identity on +inf and NaN, -inf -> -DBL_MAX).
/// Same as std::nextafter(x, +inf), but branch-free inlined bit arithmetic (nextafter is a
/// libm call): bit patterns are monotone per sign, so stepping up is +1 on a non-negative
/// pattern and -1 on a negative one. x + 0.0 turns -0 into +0 (round-to-nearest), so that the
/// sign bit alone picks the direction and -0 steps to the smallest subnormal, like +0.
inline double next_up(double x) noexcept {
  const auto bits = std::bit_cast<std::int64_t>(x + 0.0);
  const std::int64_t step = (bits >> 63) | 1;  // -1 if negative, +1 otherwise
  const double stepped = std::bit_cast<double>(bits + step);
  return x < kInf ? stepped : x;  // +inf and NaN stay
}

/// Largest double strictly less than x (identity on -inf and NaN, +inf -> DBL_MAX).
inline double next_down(double x) noexcept { return -next_up(-x); }

/// x moved n >= 0 doubles upward, saturating at +inf (used to widen libm results by their
/// error bound). Identity on +inf and NaN. Branch-free through the signed-magnitude integer
/// key (bits for x >= 0, -|bits| for x < 0), strictly increasing over the doubles with -0 and
/// +0 sharing the key 0, so n key steps are exactly n steps in value.
inline double next_up_n(double x, int n) noexcept {
  constexpr std::int64_t kLow63 = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kInfKey = 0x7ff0000000000000;
  const auto bits = std::bit_cast<std::int64_t>(x);
  const std::int64_t sign = bits >> 63;                            // 0 or -1
  const std::int64_t key = (((bits & kLow63) ^ sign) - sign) + n;  // -|bits| when negative
  const std::int64_t clamped = key < kInfKey ? key : kInfKey;
  const std::int64_t key_sign = clamped >> 63;
  const std::int64_t magnitude = (clamped ^ key_sign) - key_sign;
  const double stepped = std::bit_cast<double>(magnitude | (key_sign & ~kLow63));
  return x < kInf ? stepped : x;  // +inf and NaN stay
}
inline double next_down_n(double x, int n) noexcept { return -next_up_n(-x, n); }

/// Exact error of s = fl(a + b) by Knuth's TwoSum. The error is exact whenever no intermediate
/// overflows; an overflow makes it inf or NaN (infinities propagate through the remaining
/// operations), never a finite number, so a finite result can be trusted.
inline double two_sum_error(double a, double b, double s) noexcept {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

inline double add_down(double a, double b) noexcept {
  const double s = a + b;
  const double e = two_sum_error(a, b, s);
  // e >= 0 and finite: exact sum is s + e >= s. Otherwise (e < 0, inf, NaN) step down; NaN
  // (an empty operand) stays NaN and -inf stays -inf.
  return (e >= 0.0 && e < kInf) ? s : next_down(s);
}

inline double add_up(double a, double b) noexcept {
  const double s = a + b;
  const double e = two_sum_error(a, b, s);
  return (e <= 0.0 && e > -kInf) ? s : next_up(s);
}

inline double sub_down(double a, double b) noexcept { return add_down(a, -b); }
inline double sub_up(double a, double b) noexcept { return add_up(a, -b); }

/// Trailing zero bits of x's 53-bit significand (at most 52). For normal x the significand
/// has 53 - tz significant bits; for subnormals fewer (the count is then conservative).
inline int significand_trailing_zeros(double x) noexcept {
  return std::countr_zero(std::bit_cast<std::uint64_t>(x) | (std::uint64_t{1} << 52U));
}

/// True when p = fl(a * b) is the exact product: the significands have at most 53 significant
/// bits together (tz(a) + tz(b) >= 53), so their product is representable, and the result is
/// normal (no underflow, no overflow). Conservative: false never means exact. Catches
/// products by small integers, powers of two and other short significands.
inline bool product_is_exact(double a, double b, double p) noexcept {
  const double m = std::fabs(p);
  return significand_trailing_zeros(a) + significand_trailing_zeros(b) >= 53 &&
         m >= std::numeric_limits<double>::min() && m < kInf;
}

/// Products in the interval sense: 0 * anything = 0 (also 0 * inf, which is a limit of
/// products of reals with one factor zero). Exact products (small integers, powers of two,
/// short significands) are kept; others move one double outward, except that an underflow
/// to a zero of the right sign (IEEE-754 keeps the sign of an underflowed product) already
/// bounds the product on that side.
inline double mul_down(double a, double b) noexcept {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (product_is_exact(a, b, p)) return p;
  return p == 0.0 && !std::signbit(p) ? 0.0 : next_down(p);  // +0: a positive underflow
}
inline double mul_up(double a, double b) noexcept {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (product_is_exact(a, b, p)) return p;
  return p == 0.0 && std::signbit(p) ? 0.0 : next_up(p);  // -0: a negative underflow
}

/// True when q = fl(a / b) is the exact quotient: q * b is then computed exactly (same test as
/// for products) and equals a.
inline bool quotient_is_exact(double a, double b, double q) noexcept {
  const double p = q * b;
  return product_is_exact(q, b, p) && p == a;
}

/// Quotients, b != 0. 0 / b = 0 and finite / inf = 0 are exact (the latter as a limit: the
/// interval code only uses it as an infimum/supremum).
inline double div_down(double a, double b) noexcept {
  if (a == 0.0 || (std::isinf(b) && std::isfinite(a))) return 0.0;
  const double q = a / b;
  if (quotient_is_exact(a, b, q)) return q;
  return q == 0.0 && !std::signbit(q) ? 0.0 : next_down(q);  // +0: a positive underflow
}
inline double div_up(double a, double b) noexcept {
  if (a == 0.0 || (std::isinf(b) && std::isfinite(a))) return 0.0;
  const double q = a / b;
  if (quotient_is_exact(a, b, q)) return q;
  return q == 0.0 && std::signbit(q) ? 0.0 : next_up(q);  // -0: a negative underflow
}

/// Square roots of x >= 0 (callers clamp negative parts away). Exact roots (r * r == x with a
/// short r, e.g. perfect squares) are kept.
inline double sqrt_down(double x) noexcept {
  if (x == 0.0 || x == kInf) return x;
  const double r = std::sqrt(x);
  if (quotient_is_exact(x, r, r)) return r;
  return next_down(r);  // r > 0 for x > 0, and next_down(r) >= 0
}
inline double sqrt_up(double x) noexcept {
  if (x == 0.0 || x == kInf) return x;
  const double r = std::sqrt(x);
  return quotient_is_exact(x, r, r) ? r : next_up(r);
}

}  // namespace vtt::rounding
