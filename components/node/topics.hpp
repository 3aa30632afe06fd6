#pragma once
/// The topics more than one node uses, declared once; each node's interface header names the ones
/// it uses (plant_interface.hpp, tracker_interface.hpp, planner_interface.hpp say who publishes
/// and who subscribes, with QoS). Robot topics are relative ROS names, resolved in the node's
/// namespace; /diagnostics is absolute (ROS convention: one aggregated topic).
#include <string_view>

namespace vtt::node {

inline constexpr std::string_view kTubeTopic = "vtt/tube";    ///< vtt_msgs/Tube, by the planner
inline constexpr std::string_view kPoseTopic = "vtt/pose";    ///< vtt_msgs/StateEnclosure, plant
inline constexpr std::string_view kCommandTopic = "vtt/cmd";  ///< vtt_msgs/Command, by the tracker
inline constexpr std::string_view kDiagnosticsTopic = "/diagnostics";  ///< every node's status

}  // namespace vtt::node
