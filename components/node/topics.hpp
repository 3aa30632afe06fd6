#pragma once
/// The topics more than one node uses, declared once; each node's interface header names the ones
/// it uses (plant_interface.hpp, tracker_interface.hpp, planner_interface.hpp say who publishes
/// and who subscribes, with QoS). Robot topics are relative ROS names resolved by the node's
/// config::NodeIdentity as rclcpp does (namespace, then remaps; DDS topic "rt" + resolved name):
/// /vtt/pose in the default namespace, /robot1/vtt/pose under `-r __ns:=/robot1`, so several
/// robots share a domain. A remap (-r vtt/pose:=/x, or its resolved name /vtt/pose:=/x) changes a
/// name for one process, as in ROS 2. /diagnostics stays absolute (ROS convention: one aggregated
/// topic). A reader that uses these constants with a dds::Participant resolves them in that
/// participant's namespace ("/" unless given).
#include <string_view>

namespace vtt::node {

inline constexpr std::string_view kTubeTopic = "vtt/tube";    ///< vtt_msgs/Tube, by the planner
inline constexpr std::string_view kPoseTopic = "vtt/pose";    ///< vtt_msgs/StateEnclosure, plant
inline constexpr std::string_view kCommandTopic = "vtt/cmd";  ///< vtt_msgs/Command, by the tracker
inline constexpr std::string_view kDiagnosticsTopic = "/diagnostics";  ///< every node's status

}  // namespace vtt::node
