#pragma once
// Test-only reference for the interval soundness suite: MPFR values with their rounding
// direction, input generators (random and adversarial), and a tally of escapes.
//
// An Exact holds MPFR's round-to-nearest value v of a real f and the ternary flag t (sign of
// v - f). That decides exactly where f lies relative to any double d: a double strictly between
// f and v would be a closer representable number, so it cannot exist; hence f >= d iff v > d,
// or v == d and t <= 0. No comparison in the suite relies on the working precision being
// "high enough".
#include <mpfr.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/interval/interval.hpp"

namespace vtt::test {

inline constexpr mpfr_prec_t kPrecision = 256;

/// RAII mpfr_t.
class Mp {
 public:
  explicit Mp(mpfr_prec_t precision = kPrecision) { mpfr_init2(value_, precision); }
  ~Mp() { mpfr_clear(value_); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
  mpfr_ptr get() { return value_; }
  mpfr_srcptr get() const { return value_; }

 private:
  mpfr_t value_;
};

/// A real number known through its nearest MPFR value and rounding direction.
struct Exact {
  Mp value;
  int ternary = 0;
  bool at_least(double d) const;  // real >= d
  bool at_most(double d) const;   // real <= d
  double down() const;            // largest double <= real (may be -inf)
  double up() const;              // smallest double >= real (may be +inf)
  std::string str() const;
};

using MpfrUnaryFn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
/// e = f(x) by MPFR (round to nearest, with the ternary flag).
void eval(Exact& e, MpfrUnaryFn f, double x);
/// |y - real| in ulps of the real value (glibc's libm-test convention); 0 if not comparable
/// (real is 0, y infinite).
double ulp_error(double y, const Exact& e);

/// Counts checks and failures of one operation; keeps the first failure messages.
struct Tally {
  explicit Tally(std::string n) : name(std::move(n)) {}
  std::string name;
  long checks = 0;
  long escapes = 0;            // an exact value outside the result: a soundness failure
  long range_miss = 0;         // the exact range (endpoints, extrema) not inside: soundness failure
  long loose = 0;              // result wider than the tolerance around the exact range
  double max_libm_ulps = 0.0;  // for elementary functions: measured error of the libm value
  std::vector<std::string> messages;
  void note(const std::string& what);
};

/// real value of e must be in r.
void check_point(Tally& t, const Interval& r, const Exact& e, const std::string& input);
/// The exact range [lo, hi] (given as a lower bound of its infimum and an upper bound of its
/// supremum, both as doubles obtained by directed rounding of exact values) must be inside r,
/// and r must not exceed it by more than tol doubles on either side (tol < 0: no tightness).
void check_range(Tally& t, const Interval& r, double lo, double hi, int tol,
                 const std::string& input);
/// Prints the tally (always: the figures are the evidence) and returns whether it passed.
bool report(const Tally& t);

/// Hex-float text of doubles and intervals, exact and round-trippable.
std::string hex(double x);
std::string hex(const Interval& x);

/// Random and adversarial inputs, seeded (reproducible).
class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}
  /// A finite double from a mix of special values, magnitudes from subnormal to DBL_MAX,
  /// small integers and uniform values; random sign.
  double interesting();
  /// An interval of a random shape: point, two interesting bounds, centre +- relative or
  /// absolute radius, touching or straddling zero, adjacent doubles, half-unbounded, entire.
  Interval interval();
  /// Same with bounds of magnitude at most max_abs (finite, both bounds).
  Interval bounded_interval(double max_abs);
  /// A finite member of x (x non-empty): an endpoint, an ordered-bit uniform sample (spans
  /// all magnitudes, crossing zero), a uniform sample, or 0 when inside.
  double point_in(const Interval& x);
  /// The double nearest to k * pi / 2, moved by `offset` doubles.
  static double near_half_pi_multiple(long k, int offset);
  /// An interval with at least one bound at or next to a multiple of pi / 2 (k up to 1e6).
  Interval trig_adversarial();
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  long integer(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(rng_); }
  bool coin(double p) { return std::bernoulli_distribution(p)(rng_); }

 private:
  std::mt19937_64 rng_;
};

/// Number of random inputs per test, scaled by the build (quick suite 0.5, sweep 10).
long scaled(long n);

}  // namespace vtt::test
