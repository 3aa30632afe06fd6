#pragma once
// ROS 2 names as the launcher handles them: node names, namespaces, and how a namespace pushed
// by `push-ros-namespace` combines with the one around it (launch_ros's prefix rule).

#include <string>

namespace vtt::launch {

/// A node name or one namespace segment: letters, digits and '_', not starting with a digit.
[[nodiscard]] bool valid_ros_name(const std::string& s);

/// "ns", "/ns/" and "/ns" all mean "/ns"; "" and "/" mean the root namespace (empty).
[[nodiscard]] std::string normalize_namespace(std::string ns);

/// True when every segment of the normalized namespace `ns` is a valid ROS name ("" is valid).
[[nodiscard]] bool valid_namespace(const std::string& ns);

/// The namespace `ns` (as written in a launch file) inside `base` (normalized): an absolute `ns`
/// ("/x") stands alone, a relative one ("x") is appended to `base`. Returns it normalized.
[[nodiscard]] std::string push_namespace(const std::string& base, const std::string& ns);

}  // namespace vtt::launch
