#include "config/scalar_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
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

std::optional<double> parse_real(std::string_view text) {
  if (const auto special = special_real(text)) return special;
  if (!has_integer_syntax(text) && !has_real_syntax(text)) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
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
