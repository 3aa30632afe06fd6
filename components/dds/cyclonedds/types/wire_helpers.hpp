#pragma once
// Internal to vtt::dds_cyclonedds_types: what the generated conversions (conversions.cpp, from
// tools/idl/generate_messages.py) need for strings and sequences.
// Allocation rule: every pointer is stored in the wire struct as soon as it is allocated, and
// sequence buffers are zeroed, so a conversion that throws half way leaves a struct that
// dds_sample_free(..., DDS_FREE_CONTENTS) releases completely.
#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "dds/messages/wire_checks.hpp"

namespace vtt::dds::cyclonedds::detail {

/// A dds_string_dup copy of `value` (checked: no NUL inside).
inline char* to_wire_string(std::string_view field, const std::string& value) {
  msg::check_wire_string(field, value);
  return dds_string_dup(value.c_str());
}

/// Cyclone leaves an unset string NULL; it reads as empty.
inline std::string from_wire_string(const char* value) {
  return value == nullptr ? std::string() : std::string(value);
}

/// Copies a bounded string into idlc's char[N + 1] array; throws if it does not fit.
template <std::size_t N>
void to_wire_bounded(std::string_view field, const std::string& value, char (&out)[N]) {
  msg::check_wire_string(field, value, N - 1);
  std::memcpy(out, value.c_str(), value.size() + 1);
}

/// Allocates `seq` with `size` zeroed elements (nothing for an empty sequence).
template <class Seq>
void allocate(std::string_view field, std::size_t size, Seq& seq) {
  msg::check_wire_sequence(field, size);
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  seq = Seq{};
  if (size == 0) {
    return;
  }
  seq._buffer = static_cast<Element*>(dds_alloc(size * sizeof(Element)));
  std::memset(static_cast<void*>(seq._buffer), 0, size * sizeof(Element));
  seq._maximum = static_cast<std::uint32_t>(size);
  seq._length = static_cast<std::uint32_t>(size);
  seq._release = true;
}

}  // namespace vtt::dds::cyclonedds::detail
