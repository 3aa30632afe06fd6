// Directed decimal reading (config::parse_real with a Rounding, scenario/directed_read.hpp)
// against MPFR reading the same text: the largest double <= the decimal and the smallest double
// >= it, exact decimals kept, over hard cases and random decimals.
#include "scenario/directed_read.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/scalar_text.hpp"
#include "config/yaml_loader.hpp"
#include "decimal_oracle.hpp"

namespace vtt::scenario {
namespace {

using config::Rounding;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string show(std::optional<double> x) {
  if (!x) return "nullopt";
  std::array<char, 64> b{};
  const auto r = std::to_chars(b.data(), b.data() + b.size(), *x, std::chars_format::hex);
  return config::format_real(*x) + " (" + std::string(b.data(), r.ptr) + ")";
}

// The double MPFR gives, or nullopt where that is an infinity (the decimal is beyond the largest
// double on that side, which parse_real reports as overflow).
std::optional<double> oracle(const std::string& text, mpfr_rnd_t rounding) {
  const double d = test::mpfr_decimal(text, rounding);
  if (std::isinf(d)) return std::nullopt;
  return d;
}

// Checks one text; returns false (after the gtest failures) when parse_real disagrees.
bool agrees(const std::string& text) {
  if (!config::parse_real(text)) return true;  // not a finite number to the loader at all
  const std::optional<double> down = config::parse_real(text, Rounding::kDown);
  const std::optional<double> up = config::parse_real(text, Rounding::kUp);
  const std::optional<double> want_down = oracle(text, MPFR_RNDD);
  const std::optional<double> want_up = oracle(text, MPFR_RNDU);
  EXPECT_EQ(show(down), show(want_down)) << "down of " << text;
  EXPECT_EQ(show(up), show(want_up)) << "up of " << text;
  return down == want_down && up == want_up;
}

TEST(DirectedRead, HardDecimalsMatchMpfr) {
  const char* texts[] = {
      "0.1", "0.2", "0.3", "1e-3", "0.5", "2", "-0.1", "-0.375", "2.5", "1.0", "0", "-0", "0.0",
      "0.0e99999999999999999999", "1e0", ".5", "5.", "+1.5e-3", "-7.", "0.30000000000000004",
      // halfway between two doubles (ties to even for nearest): both sides differ
      "9007199254740993", "9007199254740992", "9007199254740995", "-9007199254740993",
      // the exact value of the double nearest 0.1, and one unit either side of its last digit
      "0.1000000000000000055511151231257827021181583404541015625",
      "0.1000000000000000055511151231257827021181583404541015624",
      "0.1000000000000000055511151231257827021181583404541015626", "123456789012345678901234567890",
      "1e22", "1e23", "-1e23",
      // the top of the range: up of the second overflows while its nearest is the largest double
      "1.7976931348623157e308", "1.7976931348623158e308", "-1.7976931348623158e308",
      // subnormals and the smallest normal
      "4.9406564584124654e-324", "2.4703282292062328e-324", "1e-320", "-1e-320",
      "2.2250738585072011e-308", "2.2250738585072014e-308", "1.5207963267948965",
      "1.6207963267948966"};
  for (const char* t : texts) agrees(t);
  // Exact decimals stay exact in both directions.
  for (const char* t : {"0.5", "2", "2.5", "-0.375", "1e22", "9007199254740992",
                        "0.1000000000000000055511151231257827021181583404541015625"}) {
    EXPECT_EQ(config::parse_real(t, Rounding::kDown), config::parse_real(t, Rounding::kUp)) << t;
  }
  EXPECT_FALSE(config::parse_real("1.7976931348623158e308", Rounding::kUp));  // overflow
  EXPECT_EQ(config::parse_real("1.7976931348623158e308", Rounding::kDown),
            std::numeric_limits<double>::max());
}

// Random decimals: 1 to 30 significant digits, exponents over the whole range of a double,
// both signs, with and without a point; and the exact expansions of random doubles, alone and
// with a digit appended (just above them) or the last digit lowered (just below).
TEST(DirectedRead, RandomDecimalsMatchMpfr) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<int> digit(0, 9);
  std::uniform_int_distribution<int> length(1, 30);
  std::uniform_int_distribution<int> exponent(-340, 320);
  int failures = 0;
  for (int n = 0; n < 20000 && failures < 10; ++n) {
    std::string t = (rng() & 1) ? "-" : "";
    const int len = length(rng);
    for (int i = 0; i < len; ++i) {
      if (i == 1 && (rng() & 1)) t += '.';
      t += static_cast<char>('0' + digit(rng));
    }
    t += 'e' + std::to_string(exponent(rng));
    if (!agrees(t)) ++failures;
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 2000 && failures < 10; ++n) {
    const double x = std::ldexp(unit(rng), exponent(rng) * 3);
    if (!std::isfinite(x) || x == 0.0) continue;
    std::array<char, 900> b{};
    const auto r =
        std::to_chars(b.data(), b.data() + b.size(), x, std::chars_format::scientific, 780);
    const std::string exact(b.data(), r.ptr);
    const std::size_t e = exact.find('e');
    std::string mantissa = exact.substr(0, e);
    while (mantissa.back() == '0') mantissa.pop_back();
    const std::string tail = exact.substr(e);
    if (!agrees(mantissa + tail)) ++failures;
    EXPECT_EQ(config::parse_real(mantissa + tail, Rounding::kDown), x) << mantissa << tail;
    if (!agrees(mantissa + "1" + tail)) ++failures;
    if (mantissa.back() != '.') {
      std::string lower = mantissa;
      --lower.back();
      if (!agrees(lower + "9" + tail)) ++failures;
    }
  }
  EXPECT_EQ(failures, 0);
}

config::ConfigNode node_of(const std::string& yaml) {
  return config::parse_yaml_text(yaml, "t.yaml").at("a");
}

TEST(DirectedRead, IntervalsMoveOutwardOrInward) {
  const Interval out = read_interval(node_of("a: [0.1, 0.3]"), Direction::kOutward);
  EXPECT_EQ(out.lower(), test::mpfr_decimal("0.1", MPFR_RNDD));
  EXPECT_EQ(out.upper(), test::mpfr_decimal("0.3", MPFR_RNDU));
  const Interval in = read_interval(node_of("a: [0.1, 0.3]"), Direction::kInward);
  EXPECT_EQ(in.lower(), test::mpfr_decimal("0.1", MPFR_RNDU));
  EXPECT_EQ(in.upper(), test::mpfr_decimal("0.3", MPFR_RNDD));
  const Interval exact = read_interval(node_of("a: [0.5, 2]"), Direction::kInward);
  EXPECT_EQ(exact.lower(), 0.5);
  EXPECT_EQ(exact.upper(), 2.0);
  EXPECT_THROW(read_interval(node_of("a: [0.1, 0.1]"), Direction::kInward), config::ConfigError);
  EXPECT_EQ(read_interval(node_of("a: [0.5, 0.5]"), Direction::kInward).lower(), 0.5);
}

TEST(DirectedRead, PointValuesAtABoundMoveOntoIt) {
  const double lo = test::mpfr_decimal("0.3", MPFR_RNDU);  // v_min 0.3 read inward
  const double hi = test::mpfr_decimal("0.9", MPFR_RNDD);
  EXPECT_EQ(read_within(node_of("a: 0.3"), lo, hi), lo);
  EXPECT_EQ(read_within(node_of("a: 0.9"), lo, hi), hi);
  EXPECT_EQ(read_within(node_of("a: 0.6"), lo, hi), 0.6);
  EXPECT_THROW(read_within(node_of("a: 0.2999999"), lo, hi), config::ConfigError);
  EXPECT_THROW(read_within(node_of("a: 0.9000001"), lo, hi), config::ConfigError);
}

}  // namespace
}  // namespace vtt::scenario
