#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

// How vtt reads the text of a plain (unquoted) YAML scalar. YAML scalars are untyped text; these
// are the rules ROS 2's parameter parser (rcl_yaml_param_parser) applies, used for every vtt file
// so a value means the same thing in a scenario and in a parameter file:
//   bool     y Y yes Yes YES true True TRUE on On ON / n N no No NO false False FALSE off Off OFF
//   integer  [-+]?[0-9]+ (decimal only; 64-bit)
//   real     decimal with a point and/or exponent, or .inf .Inf .INF (signed), .nan .NaN .NAN
// Quoted scalars are always strings; that decision is made by the callers, which see the quotes.
namespace vtt::config {

/// What a plain scalar's text is, by the rules above (integer takes precedence over real).
enum class ScalarKind { kBool, kInteger, kReal, kString };

ScalarKind classify_plain_scalar(std::string_view text);

/// The boolean spelled by `text`, or nullopt.
std::optional<bool> parse_bool(std::string_view text);

/// The integer spelled by `text`; nullopt when it is not integer syntax or overflows int64.
std::optional<std::int64_t> parse_integer(std::string_view text);

/// Which double a decimal becomes: the nearest one, or the closest one on a chosen side of the
/// exact decimal value (kDown: the largest double <= it, kUp: the smallest double >= it). A
/// decimal that is exactly a double (0.5, 2, -0.375) becomes that double in every mode.
enum class Rounding { kNearest, kDown, kUp };

/// The number spelled by `text` (integer or real syntax, including .inf/.nan) rounded as asked;
/// nullopt when it is not a number or its magnitude overflows a double (kUp of a decimal just
/// above the largest double overflows although its nearest double does not). Where the bound
/// of a real quantity is read, the direction makes `0.1` covered whatever its nearest double is.
std::optional<double> parse_real(std::string_view text, Rounding rounding = Rounding::kNearest);

/// True when `text` has integer syntax (whether or not it fits in 64 bits).
bool has_integer_syntax(std::string_view text);

/// Shortest text that reads back as `value` (`0.1`, `1e+300`, `.inf`, `.nan`), for messages.
std::string format_real(double value);

}  // namespace vtt::config
