#pragma once
/// ROS 2 type hashes (REP 2011, "RIHS01"): SHA-256 of the type description (the type and every
/// type it refers to, fields with their type ids, no default values) serialized as canonical
/// JSON exactly as rosidl_generator_type_description's calculate_type_hash does.
#include <cstdint>
#include <string>
#include <string_view>

#include "ros2/interfaces/msg_spec.hpp"
#include "ros2/interfaces/type_registry.hpp"

namespace vtt::ros2 {

/// type_description_interfaces/FieldType id of a field type (e.g. 11 for float64, 145 for an
/// unbounded sequence of messages).
std::uint8_t field_type_id(const FieldType& type);

/// The hashed JSON of `type`: {"type_description": {...}, "referenced_type_descriptions":
/// [... sorted by type_name]}, separators ", " and ": ", keys in rosidl's order, ASCII only.
/// Throws std::out_of_range for a type (or a referenced type) the registry does not know.
std::string type_description_json(std::string_view type,
                                  const TypeRegistry& registry = TypeRegistry::instance());

/// "RIHS01_" + 64 lowercase hex digits of the SHA-256 of type_description_json(type).
std::string type_hash(std::string_view type,
                      const TypeRegistry& registry = TypeRegistry::instance());

/// The endpoint USER_DATA ROS 2 (Iron and later) puts on every reader and writer:
/// "typehash=RIHS01_...;".
std::string endpoint_user_data(std::string_view type,
                               const TypeRegistry& registry = TypeRegistry::instance());

}  // namespace vtt::ros2
