#pragma once
/// Checks the vendor conversions make before a plain message goes on the wire, so that no value
/// is silently changed (truncated, cut at a NUL) by either vendor's generated code.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

namespace vtt::msg {

/// Throws std::length_error when `value` is longer than `max_chars` (a bounded IDL string such as
/// string<256>), and std::invalid_argument when it contains a NUL character (CDR strings end at
/// the first NUL). `field` names the message field in the error.
void check_wire_string(std::string_view field, const std::string& value,
                       std::size_t max_chars = std::numeric_limits<std::size_t>::max());

/// Throws std::length_error when a sequence has more elements than its bound (a bounded IDL
/// sequence) or than CDR's 32-bit length can say.
void check_wire_sequence(std::string_view field, std::size_t size,
                         std::size_t max_elements = std::numeric_limits<std::size_t>::max());

}  // namespace vtt::msg
