#include "ros2/interfaces/type_registry.hpp"

#include <stdexcept>

#include "ros2/interfaces/message_definitions.hpp"

namespace vtt::ros2 {

const TypeRegistry& TypeRegistry::instance() {
  static const TypeRegistry kRegistry;
  return kRegistry;
}

TypeRegistry::TypeRegistry() : TypeRegistry(message_definitions()) {}

TypeRegistry::TypeRegistry(std::span<const MessageDefinition> definitions) {
  for (const auto& definition : definitions) {
    specs_.emplace(std::string(definition.type), parse_msg(definition.type, definition.text));
  }
  // A dangling reference would only show when hashing or decoding; fail at once instead.
  for (const auto& [name, spec] : specs_) {
    for (const auto& field : spec.fields) {
      if (field.type.primitive == Primitive::kNested && !specs_.contains(field.type.nested_type)) {
        throw std::out_of_range(name + "." + field.name + ": no definition for " +
                                field.type.nested_type);
      }
    }
  }
}

bool TypeRegistry::contains(std::string_view type) const {
  try {
    return specs_.contains(normalize_type_name(type));
  } catch (const std::invalid_argument&) {
    return false;
  }
}

const MsgSpec& TypeRegistry::spec(std::string_view type) const {
  const auto it = specs_.find(normalize_type_name(type));
  if (it == specs_.end()) {
    throw std::out_of_range("unknown message type '" + std::string(type) + "'");
  }
  return it->second;
}

std::vector<std::string> TypeRegistry::types() const {
  std::vector<std::string> names;
  names.reserve(specs_.size());
  for (const auto& entry : specs_) {
    names.push_back(entry.first);
  }
  return names;
}

}  // namespace vtt::ros2
