// Enclosures of the elementary functions. The error model and its justification are in the
// comment block at the top of interval.hpp; in short: glibc result widened by kLibmUlps doubles.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/interval/interval.hpp"

namespace vtt {

namespace {

using rounding::next_down_n;
using rounding::next_up_n;

constexpr double kInf = Interval::kInf;
/// Doubles added on each side of a libm result (covers 2 ulps of the exact value, see header).
constexpr int kLibmUlps = 4;
/// Beyond this magnitude the quadrant of x is not resolvable with a one-ulp enclosure of pi.
constexpr double kTrigMaxArg = 0x1p50;
constexpr double kHalfPiHi = 0.5 * Interval::kPiHi;
constexpr double kInvPiLo = Interval::kInvPiLo;
constexpr double kInvPiHi = Interval::kInvPiHi;

double libm_down(double y) { return next_down_n(y, kLibmUlps); }
double libm_up(double y) { return next_up_n(y, kLibmUlps); }

// Lower and upper bounds of the real x / pi, as products with an enclosure of 1 / pi
// (a multiplication is several times faster than a division).
double div_pi_down(double x) { return rounding::mul_down(x, x >= 0.0 ? kInvPiLo : kInvPiHi); }
double div_pi_up(double x) { return rounding::mul_up(x, x >= 0.0 ? kInvPiHi : kInvPiLo); }

// Integers n that may satisfy a <= (n + shift) pi <= b, as [first, last] (first > last: none).
// Sound: if a <= (n + shift) pi <= b then a / pi - shift <= n <= b / pi - shift, and the bounds
// computed below are outward roundings of those reals. |a|, |b| <= kTrigMaxArg keeps the
// quotients far inside the int64 range, so the integer floor / ceil below are exact (and avoid
// libm calls: baseline x86-64 has no rounding instruction).
struct Candidates {
  std::int64_t first;
  std::int64_t last;
};
std::int64_t floor_int(double t) {
  const auto i = static_cast<std::int64_t>(t);  // truncation toward zero
  return i - static_cast<std::int64_t>(t < static_cast<double>(i));
}
std::int64_t ceil_int(double t) {
  const auto i = static_cast<std::int64_t>(t);
  return i + static_cast<std::int64_t>(t > static_cast<double>(i));
}
Candidates extremum_candidates(double a, double b, double shift) {
  return {ceil_int(rounding::sub_down(div_pi_down(a), shift)),
          floor_int(rounding::sub_up(div_pi_up(b), shift))};
}

// sin / cos over [a, b], given the candidate extrema (n even: +1, n odd: -1) and the endpoint
// enclosures. Between consecutive extrema the function is monotone, so the range is the hull of
// the endpoint values and the extrema inside, clamped to [-1, 1].
Interval trig_range(Candidates n, Interval fa, Interval fb) {
  if (n.last - n.first >= 1) return {-1.0, 1.0};  // a maximum and a minimum inside
  double lo = std::max(-1.0, std::min(fa.lower(), fb.lower()));
  double hi = std::min(1.0, std::max(fa.upper(), fb.upper()));
  if (n.first == n.last) ((n.first & 1) != 0 ? lo : hi) = (n.first & 1) != 0 ? -1.0 : 1.0;
  return Interval::from_bounds_unchecked(lo, hi);
}

Interval sin_point(double x) {
  if (x == 0.0) return Interval(0.0);
  const double s = std::sin(x);
  return Interval::from_bounds_unchecked(libm_down(s), libm_up(s));
}

Interval cos_point(double x) {
  if (x == 0.0) return Interval(1.0);
  const double c = std::cos(x);
  return Interval::from_bounds_unchecked(libm_down(c), libm_up(c));
}

}  // namespace

Interval exp(const Interval& x) noexcept {
  if (x.is_empty()) return x;
  const double a = x.lower(), b = x.upper();
  const double lo = a == 0.0 ? 1.0 : std::max(0.0, libm_down(std::exp(a)));
  const double hi = b == 0.0 ? 1.0 : libm_up(std::exp(b));  // exp(inf) = inf stays inf
  return Interval::from_bounds_unchecked(lo, hi);
}

Interval log(const Interval& x) noexcept {
  if (!(x.upper() > 0.0)) return Interval::empty();  // empty, or no positive element
  const double a = x.lower(), b = x.upper();
  const double lo = a <= 0.0 ? -kInf : (a == 1.0 ? 0.0 : libm_down(std::log(a)));
  const double hi = b == 1.0 ? 0.0 : libm_up(std::log(b));  // log(inf) = inf stays inf
  return Interval::from_bounds_unchecked(lo, hi);
}

Interval sin(const Interval& x) noexcept {
  if (x.is_empty()) return x;
  const double a = x.lower(), b = x.upper();
  if (!(std::fabs(a) <= kTrigMaxArg && std::fabs(b) <= kTrigMaxArg)) return {-1.0, 1.0};
  // Extrema of sin at (n + 1/2) pi: maximum for even n, minimum for odd n.
  return trig_range(extremum_candidates(a, b, 0.5), sin_point(a), sin_point(b));
}

Interval cos(const Interval& x) noexcept {
  if (x.is_empty()) return x;
  const double a = x.lower(), b = x.upper();
  if (!(std::fabs(a) <= kTrigMaxArg && std::fabs(b) <= kTrigMaxArg)) return {-1.0, 1.0};
  // Extrema of cos at n pi: maximum for even n, minimum for odd n.
  return trig_range(extremum_candidates(a, b, 0.0), cos_point(a), cos_point(b));
}

Interval tan(const Interval& x) noexcept {
  if (x.is_empty()) return x;
  const double a = x.lower(), b = x.upper();
  if (!(std::fabs(a) <= kTrigMaxArg && std::fabs(b) <= kTrigMaxArg)) return Interval::entire();
  // Poles at (n + 1/2) pi; between poles tan is increasing.
  const Candidates poles = extremum_candidates(a, b, 0.5);
  if (poles.first <= poles.last) return Interval::entire();
  const double lo = a == 0.0 ? 0.0 : libm_down(std::tan(a));
  const double hi = b == 0.0 ? 0.0 : libm_up(std::tan(b));
  return Interval::from_bounds_unchecked(lo, hi);
}

Interval atan(const Interval& x) noexcept {
  if (x.is_empty()) return x;
  const double a = x.lower(), b = x.upper();
  const double lo = a == 0.0 ? 0.0 : std::max(-kHalfPiHi, libm_down(std::atan(a)));
  const double hi = b == 0.0 ? 0.0 : std::min(kHalfPiHi, libm_up(std::atan(b)));
  return Interval::from_bounds_unchecked(lo, hi);
}

Interval atan2(const Interval& y, const Interval& x) noexcept {
  if (y.is_empty() || x.is_empty()) return Interval::empty();
  const Interval full(-Interval::kPiHi, Interval::kPiHi);
  if (y.contains(0.0) && x.contains(0.0)) return full;  // the origin: every angle
  if (y.lower() < 0.0 && y.upper() >= 0.0 && x.lower() < 0.0) return full;  // branch cut
  // The angle is continuous on the box, which is convex and avoids the origin: its extrema are
  // at the corners (limits along the edges for unbounded boxes, which atan2 of infinities
  // gives). A zero y bound is taken as +0: in the reals atan2(0, x < 0) = pi, not -pi.
  const std::array<double, 2> ys = {y.lower() == 0.0 ? 0.0 : y.lower(),
                                    y.upper() == 0.0 ? 0.0 : y.upper()};
  const std::array<double, 2> xs = {x.lower(), x.upper()};
  double lo = kInf, hi = -kInf;
  for (const double yy : ys) {
    for (const double xx : xs) {
      const double t = std::atan2(yy, xx);
      const bool exact = yy == 0.0 && xx > 0.0;  // atan2(+0, x > 0) = +0 exactly
      lo = std::min(lo, exact ? 0.0 : libm_down(t));
      hi = std::max(hi, exact ? 0.0 : libm_up(t));
    }
  }
  // Clamp to the quadrants the box lies in (keeps exact 0 and pi/2 limits, e.g. at x = inf).
  double floor_angle = -Interval::kPiHi, ceil_angle = Interval::kPiHi;
  if (y.lower() >= 0.0) floor_angle = 0.0;
  if (y.upper() <= 0.0 && y.lower() < 0.0) ceil_angle = 0.0;  // y = [0, 0] may give pi
  if (x.lower() >= 0.0) {
    floor_angle = std::max(floor_angle, -kHalfPiHi);
    ceil_angle = std::min(ceil_angle, kHalfPiHi);
  }
  if (x.upper() <= 0.0 && y.lower() >= 0.0) floor_angle = 0.5 * Interval::kPiLo;
  if (x.upper() <= 0.0 && y.upper() < 0.0) ceil_angle = -0.5 * Interval::kPiLo;
  return intersect(Interval(lo, hi), Interval(floor_angle, ceil_angle));
}

}  // namespace vtt
