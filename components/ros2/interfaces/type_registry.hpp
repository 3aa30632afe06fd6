#pragma once
/// Parsed .msg specs of every message type vtt knows (message_definitions()), parsed once.
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ros2/interfaces/message_definitions.hpp"
#include "ros2/interfaces/msg_spec.hpp"

namespace vtt::ros2 {

class TypeRegistry {
 public:
  /// The registry of the embedded definitions (thread-safe, built on first use).
  static const TypeRegistry& instance();

  /// Parses every embedded definition (message_definitions()). Throws std::invalid_argument if
  /// one does not parse, and std::out_of_range if a field refers to a type with no definition.
  TypeRegistry();
  /// The same over other definitions (tests, or types a tool learns at run time).
  explicit TypeRegistry(std::span<const MessageDefinition> definitions);

  bool contains(std::string_view type) const;
  /// The spec of `type` ("pkg/msg/Type" or "pkg/Type"); throws std::out_of_range if unknown.
  const MsgSpec& spec(std::string_view type) const;
  /// All known types, sorted.
  std::vector<std::string> types() const;

 private:
  std::map<std::string, MsgSpec, std::less<>> specs_;
};

}  // namespace vtt::ros2
