#include "mpfr_oracle.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "core/interval/rounding.hpp"

#ifndef VTT_MPFR_SCALE
#define VTT_MPFR_SCALE 0.5
#endif

namespace vtt::test {

namespace {
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxMessages = 12;

// Order-preserving map of finite doubles to integers (-0 and +0 both map to 0).
std::int64_t ordered_key(double x) {
  const auto magnitude = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(std::fabs(x)));
  return x < 0.0 ? -magnitude : magnitude;
}
double from_ordered_key(std::int64_t k) {
  const double magnitude = std::bit_cast<double>(static_cast<std::uint64_t>(k < 0 ? -k : k));
  return k < 0 ? -magnitude : magnitude;
}
}  // namespace

bool Exact::at_least(double d) const {
  const int c = mpfr_cmp_d(value.get(), d);
  return c > 0 || (c == 0 && ternary <= 0);
}

bool Exact::at_most(double d) const {
  const int c = mpfr_cmp_d(value.get(), d);
  return c < 0 || (c == 0 && ternary >= 0);
}

double Exact::down() const {
  double d = mpfr_get_d(value.get(), MPFR_RNDD);
  if (ternary > 0 && mpfr_cmp_d(value.get(), d) == 0) d = rounding::next_down(d);
  return d;
}

double Exact::up() const {
  double d = mpfr_get_d(value.get(), MPFR_RNDU);
  if (ternary < 0 && mpfr_cmp_d(value.get(), d) == 0) d = rounding::next_up(d);
  return d;
}

std::string Exact::str() const {
  std::array<char, 128> buffer{};
  mpfr_snprintf(buffer.data(), buffer.size(), "%.25Rg", value.get());
  return buffer.data();
}

void eval(Exact& e, MpfrUnaryFn f, double x) {
  static thread_local Mp mx(64);
  mpfr_set_d(mx.get(), x, MPFR_RNDN);  // exact: 64 >= 53 bits
  e.ternary = f(e.value.get(), mx.get(), MPFR_RNDN);
}

double ulp_error(double y, const Exact& e) {
  if (!std::isfinite(y) || mpfr_zero_p(e.value.get()) || !mpfr_number_p(e.value.get())) return 0;
  static thread_local Mp diff;
  mpfr_sub_d(diff.get(), e.value.get(), y, MPFR_RNDN);
  // ulp of a real in [2^(E-1), 2^E) is 2^(E-53), or 2^-1074 in the subnormal range.
  const long exponent = std::max<long>(mpfr_get_exp(e.value.get()) - 1, -1022);
  mpfr_mul_2si(diff.get(), diff.get(), 52 - exponent, MPFR_RNDN);
  return std::fabs(mpfr_get_d(diff.get(), MPFR_RNDN));
}

void Tally::note(const std::string& what) {
  if (messages.size() < kMaxMessages) messages.push_back(what);
}

void check_point(Tally& t, const Interval& r, const Exact& e, const std::string& input) {
  ++t.checks;
  if (r.is_empty() || !e.at_least(r.lower()) || !e.at_most(r.upper())) {
    ++t.escapes;
    t.note("ESCAPE " + t.name + "(" + input + ") exact " + e.str() + " result " + hex(r));
  }
}

void check_range(Tally& t, const Interval& r, double lo, double hi, int tol,
                 const std::string& input) {
  ++t.checks;
  if (r.is_empty() || !(r.lower() <= lo && hi <= r.upper())) {
    ++t.range_miss;
    t.note("RANGE " + t.name + "(" + input + ") exact range [" + hex(lo) + ", " + hex(hi) +
           "] result " + hex(r));
    return;
  }
  if (tol < 0) return;
  if (r.lower() < rounding::next_down_n(lo, tol) || r.upper() > rounding::next_up_n(hi, tol)) {
    ++t.loose;
    t.note("LOOSE " + t.name + "(" + input + ") exact range [" + hex(lo) + ", " + hex(hi) +
           "] result " + hex(r) + " tolerance " + std::to_string(tol));
  }
}

bool report(const Tally& t) {
  std::cout << t.name << ": " << t.checks << " checks, " << t.escapes << " escapes, "
            << t.range_miss << " range misses, " << t.loose << " too loose";
  if (t.max_libm_ulps > 0.0) std::cout << ", max libm error " << t.max_libm_ulps << " ulp";
  std::cout << '\n';
  for (const auto& m : t.messages) std::cout << "  " << m << '\n';
  return t.escapes == 0 && t.range_miss == 0 && t.loose == 0;
}

std::string hex(double x) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%a", x);
  return buffer.data();
}

std::string hex(const Interval& x) {
  if (x.is_empty()) return "[empty]";
  return "[" + hex(x.lower()) + ", " + hex(x.upper()) + "]";
}

double Generator::interesting() {
  static const std::array<double, 22> kSpecial = {
      0.0,
      std::numeric_limits<double>::denorm_min(),
      2 * 4.9406564584124654e-324,
      std::numeric_limits<double>::min(),
      rounding::next_up(std::numeric_limits<double>::min()),
      1e-300,
      1e-10,
      0.1,
      0.5,
      1.0,
      rounding::next_up(1.0),
      rounding::next_down(1.0),
      2.0,
      3.0,
      10.0,
      1e10,
      1e300,
      kMax,
      rounding::next_down(kMax),
      M_PI,
      M_PI / 2,
      1e-5};
  const double sign = coin(0.5) ? -1.0 : 1.0;
  switch (integer(0, 11)) {
    case 0:
      return sign * kSpecial[static_cast<std::size_t>(integer(0, kSpecial.size() - 1))];
    case 1:  // subnormal
      return sign * std::bit_cast<double>(static_cast<std::uint64_t>(integer(1, (1L << 52) - 1)));
    case 2:
    case 3:
      return sign * std::min(kMax, std::pow(10.0, uniform(-320.0, 308.3)));
    case 4:
      return static_cast<double>(integer(-1000, 1000));
    case 5:
    case 6:
      return uniform(-10.0, 10.0);
    case 7:
      return uniform(-1e6, 1e6);
    case 8: {  // any finite double
      double x = kInf;
      while (!std::isfinite(x)) x = std::bit_cast<double>(static_cast<std::uint64_t>(rng_()));
      return x;
    }
    case 9:
      return sign * std::ldexp(1.0, static_cast<int>(integer(-1074, 1023)));
    default:
      return uniform(-1.0, 1.0) * std::ldexp(1.0, static_cast<int>(integer(-60, 60)));
  }
}

Interval Generator::interval() {
  const double x = interesting();
  switch (integer(0, 9)) {
    case 0:
      return Interval(x);
    case 1:
    case 2: {
      const double y = interesting();
      return {std::min(x, y), std::max(x, y)};
    }
    case 3: {
      const double r = std::fabs(x) * std::pow(10.0, -static_cast<double>(integer(0, 16)));
      return {x - r, x + r};
    }
    case 4: {
      const double r = uniform(0.0, 1.0) * std::pow(10.0, static_cast<double>(integer(-12, 2)));
      return {x - r, x + r};
    }
    case 5:
      return coin(0.5) ? Interval(0.0, std::fabs(x)) : Interval(-std::fabs(x), 0.0);
    case 6:
      return {-std::fabs(x), std::fabs(interesting())};
    case 7:
      return {x, rounding::next_up(x)};
    case 8:
      return coin(0.5) ? Interval(x, kInf) : Interval(-kInf, x);
    default: {
      if (coin(0.2)) return Interval::entire();
      const double y = interesting();
      return {std::min(x, y), std::max(x, y)};
    }
  }
}

Interval Generator::bounded_interval(double max_abs) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    const Interval x = interval();
    if (!x.is_empty() && x.is_bounded() && x.mag() <= max_abs) return x;
  }
  const double a = uniform(-max_abs, max_abs), b = uniform(-max_abs, max_abs);
  return {std::min(a, b), std::max(a, b)};
}

double Generator::point_in(const Interval& x) {
  const double lo = std::max(x.lower(), -kMax), hi = std::min(x.upper(), kMax);
  switch (integer(0, 5)) {
    case 0:
      return lo;
    case 1:
      return hi;
    case 2:
    case 3: {
      const std::int64_t k =
          std::uniform_int_distribution<std::int64_t>(ordered_key(lo), ordered_key(hi))(rng_);
      return std::clamp(from_ordered_key(k), lo, hi);
    }
    case 4: {
      const double u = uniform(0.0, 1.0);
      const double p = lo * (1.0 - u) + hi * u;
      return std::isfinite(p) ? std::clamp(p, lo, hi) : lo;
    }
    default:
      return x.contains(0.0) ? 0.0 : x.mid();
  }
}

double Generator::near_half_pi_multiple(long k, int offset) {
  Mp v;
  mpfr_const_pi(v.get(), MPFR_RNDN);
  mpfr_mul_si(v.get(), v.get(), k, MPFR_RNDN);
  mpfr_div_2ui(v.get(), v.get(), 1, MPFR_RNDN);
  double d = mpfr_get_d(v.get(), MPFR_RNDN);
  for (; offset > 0; --offset) d = rounding::next_up(d);
  for (; offset < 0; ++offset) d = rounding::next_down(d);
  return d;
}

Interval Generator::trig_adversarial() {
  long k = 0;
  switch (integer(0, 3)) {
    case 0:
      k = integer(-8, 8);
      break;
    case 1:
      k = integer(-2000, 2000);
      break;
    case 2:
      k = integer(-2000000, 2000000);
      break;
    default:
      k = coin(0.5) ? 2000000 : -2000000;
      break;  // 1e6 * pi
  }
  const double d = near_half_pi_multiple(k, static_cast<int>(integer(-2, 2)));
  const double w =
      coin(0.5) ? std::pow(10.0, -static_cast<double>(integer(0, 15))) : uniform(0.0, 7.0);
  switch (integer(0, 4)) {
    case 0:
      return Interval(d);
    case 1:
      return {d, d + w};
    case 2:
      return {d - w, d};
    case 3:
      return {near_half_pi_multiple(k, -1), near_half_pi_multiple(k, 1)};
    default: {
      const double e = near_half_pi_multiple(k + integer(1, 5), static_cast<int>(integer(-2, 2)));
      return {std::min(d, e), std::max(d, e)};
    }
  }
}

long scaled(long n) { return static_cast<long>(static_cast<double>(n) * VTT_MPFR_SCALE); }

}  // namespace vtt::test
