#include "config/scalar_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vtt::config {
namespace {

TEST(ScalarText, ClassifiesLikeTheRos2ParameterParser) {
  for (const char* text : {"0", "42", "-3", "+4", "007"}) {
    EXPECT_EQ(classify_plain_scalar(text), ScalarKind::kInteger) << text;
  }
  for (const char* text : {"1.5", "-0.25", "1e3", "2E-4", ".5", "5.", "+1.0e+2", ".inf", "-.Inf",
                           "+.INF", ".nan", ".NaN"}) {
    EXPECT_EQ(classify_plain_scalar(text), ScalarKind::kReal) << text;
  }
  for (const char* text : {"true", "False", "yes", "NO", "on", "Off", "y", "N"}) {
    EXPECT_EQ(classify_plain_scalar(text), ScalarKind::kBool) << text;
  }
  // Words strtod would take, hex, digit separators and half-numbers are text, not numbers.
  for (const char* text : {"inf", "nan", "infinity", "0x10", "1_000", "1e", "e3", ".", "-", "",
                           "1.2.3", "abc", "1 2", "tRue"}) {
    EXPECT_EQ(classify_plain_scalar(text), ScalarKind::kString) << '"' << text << '"';
  }
}

TEST(ScalarText, ParsesNumbersExactly) {
  EXPECT_EQ(parse_integer("-9223372036854775808"), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(parse_integer("+17"), 17);
  EXPECT_FALSE(parse_integer("9223372036854775808"));  // overflow is not silently wrapped
  EXPECT_TRUE(has_integer_syntax("9223372036854775808"));
  EXPECT_FALSE(parse_integer("1.0"));
  EXPECT_EQ(parse_real("0.1"), 0.1);
  EXPECT_EQ(parse_real("+2.5e-3"), 2.5e-3);
  EXPECT_EQ(parse_real("3"), 3.0);
  EXPECT_EQ(parse_real("-.inf"), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(*parse_real(".NAN")));
  EXPECT_FALSE(parse_real("1e400"));  // overflow is an error, not infinity
  EXPECT_FALSE(parse_real("inf"));
  EXPECT_EQ(parse_bool("Yes"), true);
  EXPECT_EQ(parse_bool("off"), false);
  EXPECT_FALSE(parse_bool("maybe"));
}

// Directed reading, checked here with nextafter and known facts about the doubles nearest to
// decimals; tests/unit/scenario/directed_read_test.cpp checks it against MPFR.
TEST(ScalarText, ParsesDecimalsToEitherSide) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The double nearest 0.1 is above 0.1, the one nearest 0.15 below 0.15.
  EXPECT_EQ(parse_real("0.1", Rounding::kDown), std::nextafter(0.1, 0.0));
  EXPECT_EQ(parse_real("0.1", Rounding::kUp), 0.1);
  EXPECT_EQ(parse_real("0.15", Rounding::kDown), 0.15);
  EXPECT_EQ(parse_real("0.15", Rounding::kUp), std::nextafter(0.15, 1.0));
  EXPECT_EQ(parse_real("-0.1", Rounding::kUp), -std::nextafter(0.1, 0.0));
  EXPECT_EQ(parse_real("1e-3", Rounding::kDown), std::nextafter(1e-3, 0.0));
  // Exact decimals stay exact, whatever the spelling.
  for (const char* text : {"0.5", "2", "+2.50", "-0.375", "1e3", ".25", "4.", "0"}) {
    EXPECT_EQ(parse_real(text, Rounding::kDown), parse_real(text)) << text;
    EXPECT_EQ(parse_real(text, Rounding::kUp), parse_real(text)) << text;
  }
  // 2^53 + 1 is halfway between two doubles; its nearest (ties to even) is 2^53.
  EXPECT_EQ(parse_real("9007199254740993", Rounding::kDown), 9007199254740992.0);
  EXPECT_EQ(parse_real("9007199254740993", Rounding::kUp), 9007199254740994.0);
  // Just above the largest double: nearest and down are the largest double, up overflows.
  EXPECT_EQ(parse_real("1.7976931348623158e308"), std::numeric_limits<double>::max());
  EXPECT_FALSE(parse_real("1.7976931348623158e308", Rounding::kUp));
  EXPECT_EQ(parse_real(".inf", Rounding::kDown), kInf);
  EXPECT_FALSE(parse_real("abc", Rounding::kUp));
}

TEST(ScalarText, FormatsRealsShortestRoundTrip) {
  EXPECT_EQ(format_real(0.1), "0.1");
  EXPECT_EQ(format_real(-2.0), "-2");
  EXPECT_EQ(format_real(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(format_real(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(*parse_real(format_real(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace vtt::config
