#pragma once
/// A message decoded without compiled types: a tree of values built from the XCDR1 bytes and the
/// .msg spec, as ROS 2 tools do with introspection type support (ros2 topic echo).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "ros2/interfaces/type_registry.hpp"

namespace vtt::ros2 {

struct DynamicValue;
using DynamicArray = std::vector<DynamicValue>;
/// A message's fields in definition order: values[i] is the field called names[i]. (Two parallel
/// vectors, not pairs: a pair of an incomplete type cannot sit in the variant below.)
struct DynamicStruct {
  std::vector<std::string> names;
  std::vector<DynamicValue> values;
};

/// bool; signed integers (int8..int64) as int64; unsigned ones (uint8..uint64, byte, char) as
/// uint64; float32/float64 as double (float32 exactly widened); strings; arrays; messages.
struct DynamicValue {
  std::variant<bool, std::int64_t, std::uint64_t, double, std::string, DynamicArray, DynamicStruct>
      value;
};

/// Decodes `payload` (CDR with its 4-byte encapsulation header; only little-endian XCDR1, as ROS 2
/// sends) as `type`. Throws std::runtime_error naming the field path and byte offset for a
/// truncated or malformed payload (e.g. a string without its NUL, a sequence longer than the
/// bytes left), std::out_of_range for an unknown type. Trailing padding bytes are allowed.
DynamicValue decode_cdr(std::string_view type, std::span<const std::uint8_t> payload,
                        const TypeRegistry& registry = TypeRegistry::instance());

}  // namespace vtt::ros2
