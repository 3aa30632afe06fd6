#include "dds/messages/wire_checks.hpp"

#include <cstdint>
#include <stdexcept>

namespace vtt::msg {

void check_wire_string(std::string_view field, const std::string& value, std::size_t max_chars) {
  if (value.size() > max_chars) {
    throw std::length_error(std::string(field) + ": string of " + std::to_string(value.size()) +
                            " characters exceeds the wire bound of " + std::to_string(max_chars));
  }
  if (value.find('\0') != std::string::npos) {
    throw std::invalid_argument(std::string(field) + ": string contains a NUL character at " +
                                std::to_string(value.find('\0')) +
                                " (CDR strings cannot carry one)");
  }
}

void check_wire_sequence(std::string_view field, std::size_t size, std::size_t max_elements) {
  if (size > max_elements) {
    throw std::length_error(std::string(field) + ": sequence of " + std::to_string(size) +
                            " elements exceeds the wire bound of " + std::to_string(max_elements));
  }
  if (size > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error(std::string(field) + ": sequence of " + std::to_string(size) +
                            " elements does not fit CDR's 32-bit length");
  }
}

}  // namespace vtt::msg
