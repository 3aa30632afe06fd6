#include "config/scalar_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>

namespace vtt::config {
namespace {

constexpr std::array<std::string_view, 11> kTrueWords = {
    "y", "Y", "yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"};
constexpr std::array<std::string_view, 11> kFalseWords = {
    "n", "N", "no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view strip_sign(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  return text;
}

// Consumes a run of digits from the front of `text`; returns how many.
std::size_t eat_digits(std::string_view& text) {
  std::size_t n = 0;
  while (n < text.size() && is_digit(text[n])) ++n;
  text.remove_prefix(n);
  return n;
}

bool has_real_syntax(std::string_view text) {
  text = strip_sign(text);
  const std::size_t int_digits = eat_digits(text);
  std::size_t frac_digits = 0;
  bool point = false;
  if (!text.empty() && text.front() == '.') {
    point = true;
    text.remove_prefix(1);
    frac_digits = eat_digits(text);
  }
  if (int_digits + frac_digits == 0) return false;
  if (!text.empty() && (text.front() == 'e' || text.front() == 'E')) {
    text.remove_prefix(1);
    text = strip_sign(text);
    if (eat_digits(text) == 0) return false;
    return text.empty();
  }
  return text.empty() && point;
}

std::optional<double> special_real(std::string_view text) {
  const bool negative = !text.empty() && text.front() == '-';
  const std::string_view body = strip_sign(text);
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::nullopt;
}

// The magnitude of a decimal as 0.d1 d2 d3 ... x 10^exponent with d1 != 0 and no trailing zero
// digit (zero: no digits). Two such forms compare by exponent, then digit by digit.
struct DecimalDigits {
  std::string digits;
  std::int64_t exponent = 0;
};

// Saturates far beyond any exponent a finite non-zero double can have (|e| <= 324), so an
// absurd exponent cannot overflow and still compares on the right side.
constexpr std::int64_t kExponentCap = 1'000'000'000;

// `text`: real or integer syntax (checked by the caller); the sign is ignored.
DecimalDigits decimal_digits(std::string_view text) {
  text = strip_sign(text);
  DecimalDigits d;
  std::int64_t point = 0;  // digits before the decimal point
  bool after_point = false;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') {
      after_point = true;
      continue;
    }
    if (d.digits.empty() && text[i] == '0') {  // a leading zero only moves the point
      if (after_point) --point;
      continue;
    }
    d.digits += text[i];
    if (!after_point) ++point;
  }
  std::int64_t written = 0;  // the exponent after 'e', saturated
  if (i < text.size()) {
    std::string_view e = text.substr(i + 1);
    const bool negative = !e.empty() && e.front() == '-';
    e = strip_sign(e);
    for (const char c : e) written = std::min(written * 10 + (c - '0'), kExponentCap);
    if (negative) written = -written;
  }
  while (!d.digits.empty() && d.digits.back() == '0') d.digits.pop_back();
  d.exponent = d.digits.empty() ? 0 : point + written;
  return d;
}

// The exact decimal expansion of |x| (finite): a double has at most 767 significant digits,
// and to_chars with a precision prints them exactly (no rounding at 780 digits).
DecimalDigits exact_digits(double x) {
  std::array<char, 800> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(),
                                          std::fabs(x), std::chars_format::scientific, 780);
  (void)error;  // 800 characters hold "d." + 780 digits + "e-324"
  return decimal_digits(std::string_view(buffer.data(), end - buffer.data()));
}

// Sign of |a| - |b|.
int compare_magnitude(const DecimalDigits& a, const DecimalDigits& b) {
  if (a.digits.empty() || b.digits.empty()) {
    return static_cast<int>(!a.digits.empty()) - static_cast<int>(!b.digits.empty());
  }
  if (a.exponent != b.exponent) return a.exponent < b.exponent ? -1 : 1;
  const int c = a.digits.compare(b.digits);  // a proper prefix is smaller: no trailing zeros
  return (c > 0) - (c < 0);
}

// Moves `nearest` (the double nearest the decimal `text`) to the asked side of the decimal.
// Exactness is decided by exact decimal comparison, not by the FPU rounding mode: vtt never
// changes the mode (core/interval/rounding.hpp relies on it), and std::from_chars ignores it
// (glibc's strtod honours it, but reads the locale's decimal point).
double round_to_side(std::string_view text, double nearest, Rounding rounding) {
  const int magnitude = compare_magnitude(exact_digits(nearest), decimal_digits(text));
  const bool negative = !text.empty() && text.front() == '-';
  const int above = negative ? -magnitude : magnitude;  // sign of nearest - decimal
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (rounding == Rounding::kDown && above > 0) return std::nextafter(nearest, -kInf);
  if (rounding == Rounding::kUp && above < 0) return std::nextafter(nearest, kInf);
  return nearest;
}

}  // namespace

bool has_integer_syntax(std::string_view text) {
  text = strip_sign(text);
  return !text.empty() && eat_digits(text) > 0 && text.empty();
}

ScalarKind classify_plain_scalar(std::string_view text) {
  if (parse_bool(text)) return ScalarKind::kBool;
  if (has_integer_syntax(text)) return ScalarKind::kInteger;
  if (has_real_syntax(text) || special_real(text)) return ScalarKind::kReal;
  return ScalarKind::kString;
}

std::optional<bool> parse_bool(std::string_view text) {
  for (const std::string_view word : kTrueWords) {
    if (text == word) return true;
  }
  for (const std::string_view word : kFalseWords) {
    if (text == word) return false;
  }
  return std::nullopt;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  if (!has_integer_syntax(text)) return std::nullopt;
  // from_chars rejects a leading '+'.
  if (text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_real(std::string_view text, Rounding rounding) {
  if (const auto special = special_real(text)) return special;
  if (!has_integer_syntax(text) && !has_real_syntax(text)) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  if (rounding == Rounding::kNearest) return value;
  const double sided = round_to_side(text, value, rounding);
  if (std::isinf(sided)) return std::nullopt;  // beyond the largest double on the asked side
  return sided;
}

std::string format_real(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  (void)error;  // 32 characters always hold the shortest form of a double
  return std::string(buffer.data(), end);
}

}  // namespace vtt::config
