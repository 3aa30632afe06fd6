#pragma once
/// Text forms of a DynamicValue: YAML as `ros2 topic echo` prints it, and JSON.
#include <string>

#include "ros2/interfaces/dynamic_message.hpp"

namespace vtt::ros2 {

/// The value as YAML, the way `ros2 topic echo` prints a message (block style, nested maps
/// indented by two, sequences of messages as "- " items, empty sequences as [], floats as
/// Python prints them, strings quoted only where YAML needs it). No trailing "---".
std::string to_yaml(const DynamicValue& value);

/// The value as compact JSON (floats shortest round-trip; inf/nan as the strings "inf", "-inf",
/// "nan", which JSON cannot carry).
std::string to_json(const DynamicValue& value);

/// Python's repr() of a double ("1.0", "1e-05", "1.5e+16", "inf"): what rclpy tools print.
std::string python_float_repr(double value);

}  // namespace vtt::ros2
