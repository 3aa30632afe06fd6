// Lookup of the embedded .msg texts and rosbag2's concatenated schema text.
#include "ros2/interfaces/message_definitions.hpp"

#include <algorithm>
#include <functional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>

namespace vtt::ros2 {
namespace {

// rosbag2_cpp's MSG_FIELD_TYPE_REGEX and PRIMITIVE_TYPES, kept identical so the dependency set
// (and with it the schema text) is what rosbag2 would write for the same .msg files.
const std::regex& field_type_regex() {
  static const std::regex kRegex(R"((?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+)");
  return kRegex;
}

bool is_rosbag2_primitive(const std::string& type) {
  static const std::set<std::string> kPrimitives{"bool",   "byte",  "char",   "float32", "float64",
                                                 "int8",   "uint8", "int16",  "uint16",  "int32",
                                                 "uint32", "int64", "uint64", "string"};
  return kPrimitives.contains(type);
}

std::string_view package_of(std::string_view normalized) {
  return normalized.substr(0, normalized.find('/'));
}

}  // namespace

std::string normalize_type_name(std::string_view type, std::string_view context) {
  const auto slashes = std::count(type.begin(), type.end(), '/');
  if (type.empty() || type.front() == '/' || type.back() == '/') {
    throw std::invalid_argument("not a ROS message type name: '" + std::string(type) + "'");
  }
  if (slashes == 0) {
    if (context.empty()) {
      throw std::invalid_argument("message type '" + std::string(type) + "' has no package");
    }
    return std::string(context) + "/msg/" + std::string(type);
  }
  if (slashes == 1) {
    const auto slash = type.find('/');
    return std::string(type.substr(0, slash)) + "/msg" + std::string(type.substr(slash));
  }
  if (slashes == 2 && type.substr(type.find('/'), 5) == "/msg/") {
    return std::string(type);
  }
  throw std::invalid_argument("not a ROS message type name: '" + std::string(type) + "'");
}

std::string_view message_text(std::string_view type) {
  const std::string name = normalize_type_name(type);
  for (const auto& definition : message_definitions()) {
    if (definition.type == name) {
      return definition.text;
    }
  }
  throw std::out_of_range("no .msg definition for message type '" + std::string(type) + "'");
}

std::vector<std::string> message_text_dependencies(std::string_view text,
                                                   std::string_view package) {
  std::set<std::string> dependencies;
  const std::string copy(text);
  for (auto it = std::sregex_iterator(copy.begin(), copy.end(), field_type_regex());
       it != std::sregex_iterator(); ++it) {
    std::string type = (*it)[1];
    if (is_rosbag2_primitive(type)) {
      continue;
    }
    dependencies.insert(type.find('/') == std::string::npos ? std::string(package) + "/" + type
                                                            : type);
  }
  return {dependencies.begin(), dependencies.end()};
}

std::string full_message_text(std::string_view type) {
  // Keyed by the name as written in the .msg, like rosbag2 (which writes it after "MSG: ").
  std::set<std::string> seen;
  const std::function<std::string(const std::string&, int)> append = [&](const std::string& name,
                                                                         int depth) -> std::string {
    if (depth <= 0) {
      throw std::runtime_error("message type nesting too deep below " + std::string(type));
    }
    const std::string_view text = message_text(name);
    std::string result(text);
    for (const auto& dependency : message_text_dependencies(text, package_of(name))) {
      if (seen.insert(dependency).second) {
        result += "\n" + std::string(80, '=') + "\nMSG: " + dependency + "\n";
        result += append(normalize_type_name(dependency), depth - 1);
      }
    }
    return result;
  };
  constexpr int kMaxDepth =
      50;  // rosbag2's ROSBAG2_CPP_LOCAL_MESSAGE_DEFINITION_SOURCE_MAX_RECURSION_DEPTH
  return append(normalize_type_name(type), kMaxDepth);
}

}  // namespace vtt::ros2
