#pragma once
/// The .msg definitions of every message type vtt knows (the standard ROS 2 Jazzy ones it uses
/// and vtt_msgs), embedded at build time from idl/ros2_reference and idl/vtt_msgs, byte for byte.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vtt::ros2 {

struct MessageDefinition {
  std::string_view type;  ///< ROS type name "pkg/msg/Type"
  std::string_view text;  ///< the .msg file, unmodified (comments and constants included)
};

/// Every embedded definition, in the order of idl/CMakeLists.txt's VTT_IDL_TYPES.
std::span<const MessageDefinition> message_definitions();

/// The .msg text of `type` ("pkg/msg/Type"; "pkg/Type" is accepted too). Throws
/// std::out_of_range naming the type when vtt does not know it.
std::string_view message_text(std::string_view type);

/// "pkg/msg/Type" for "pkg/Type" or "pkg/msg/Type"; the package of a bare "Type" is `context`.
/// Throws std::invalid_argument for a name that is neither form.
std::string normalize_type_name(std::string_view type, std::string_view context = {});

/// The schema text rosbag2 stores in MCAP (encoding "ros2msg") for `type`: its .msg text, then
/// for each dependency not yet written, depth first in sorted order of the names as written,
/// "\n" + 80 '=' + "\nMSG: pkg/Type\n" + that dependency's text (rosbag2_cpp's
/// LocalMessageDefinitionSource::get_full_text). Throws std::out_of_range for an unknown type.
std::string full_message_text(std::string_view type);

/// The dependencies rosbag2 finds in a .msg text (non-primitive field types, "pkg/Type" form,
/// bare names qualified with `package`), sorted and unique.
std::vector<std::string> message_text_dependencies(std::string_view text, std::string_view package);

}  // namespace vtt::ros2
