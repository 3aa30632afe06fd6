// Time inside proofs (core/interval/duration.hpp), checked in exact integer arithmetic: a double
// h is m 2^e with integer m, so n ns <= h s is n 2^-e <= m 10^9 in 128-bit integers.
#include "core/interval/duration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace vtt {
namespace {

/// Sign of n * 10^-9 - h, exactly (h > 0 finite, below 2^31 s; n >= 0).
int compare_ns(std::int64_t n, double h) {
  int e = 0;
  const double f = std::frexp(h, &e);                       // h = f 2^e, f in [0.5, 1)
  const auto m = static_cast<__int128>(std::ldexp(f, 53));  // h = m 2^(e - 53), exact
  const int shift = 53 - e;                                 // h = m / 2^shift
  // n / 10^9 vs m / 2^shift  <=>  n 2^shift vs m 10^9 (shift > 0 for h < 2^53)
  const __int128 lhs = static_cast<__int128>(n) << shift;
  const __int128 rhs = m * 1'000'000'000;
  return lhs < rhs ? -1 : (lhs > rhs ? 1 : 0);
}

TEST(Duration, HorizonsRoundDownToWholeNanoseconds) {
  // 0.06 is the double 0.0599999999999999977796: rounded to nearest it becomes 60 000 000 ns,
  // longer than validated (the old wire rule); rounded down 59 999 999 ns.
  EXPECT_EQ(ns_floor(0.06), 59'999'999);
  EXPECT_EQ(std::llround(0.06 * 1e9), 60'000'000);
  EXPECT_EQ(compare_ns(60'000'000, 0.06), 1);
  EXPECT_EQ(ns_floor(0.1), 100'000'000);  // 0.1000000000000000055511 s
  EXPECT_EQ(ns_floor(0.5), 500'000'000);  // exact
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> any(1e-6, 10.0);
  for (int i = 0; i < 200000; ++i) {
    const double h = i < 1000 ? 0.001 * (i + 1) : any(rng);
    const std::int64_t n = ns_floor(h);
    ASSERT_LE(compare_ns(n, h), 0) << h;      // never longer than h
    ASSERT_EQ(compare_ns(n + 1, h), 1) << h;  // the largest such
  }
}

TEST(Duration, SecondsOfNanosecondsEncloseTheExactValue) {
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<std::int64_t> any(1, 1'000'000'000'000'000);
  for (int i = 0; i < 200000; ++i) {
    const std::int64_t n = i < 1000 ? i + 1 : any(rng);
    const Interval s = seconds_of_ns(n);
    ASSERT_LE(compare_ns(n, s.upper()), 0) << n;  // n ns <= upper
    ASSERT_GE(compare_ns(n, s.lower()), 0) << n;  // n ns >= lower
  }
  EXPECT_EQ(seconds_of_ns(0), Interval(0.0));
}

}  // namespace
}  // namespace vtt
