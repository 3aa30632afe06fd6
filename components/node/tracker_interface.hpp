#pragma once
/// The tracker process's topics and status keys (names as node/topics.hpp says, shown for the
/// default namespace).
/// Time base of every stamp: ROS time = the system clock (node/wire_time.hpp).
///  - /vtt/tube               vtt_msgs/Tube (subscribed, reliable, transient local)
///  - /vtt/pose               vtt_msgs/StateEnclosure (subscribed, deadline = pose period)
///  - /vtt/cmd                vtt_msgs/Command (published, deadline = control period): each
///                            command with the validated enclosure that justified it
///  - /vtt/tracker/markers    visualization_msgs/MarkerArray: the spline's reference point and the
///                            validated horizon enclosure of the last command
///  - /diagnostics            diagnostic_msgs/DiagnosticArray, one status named after the node
#include <string_view>

#include "node/topics.hpp"

namespace vtt::tracker_node {

using node::kCommandTopic;
using node::kDiagnosticsTopic;
using node::kPoseTopic;
using node::kTubeTopic;
inline constexpr std::string_view kMarkersTopic = "vtt/tracker/markers";

namespace status_key {
inline constexpr std::string_view kState = "state";  ///< text
inline constexpr std::string_view kPlanId = "plan_id";
inline constexpr std::string_view kCycles = "cycles";
inline constexpr std::string_view kCommands = "commands_sent";
inline constexpr std::string_view kFailuresPrefix = "validation_failures.level_";  ///< + 0..3
inline constexpr std::string_view kByLevelPrefix = "cycles_ending_at.level_";      ///< + 0..4
inline constexpr std::string_view kPoseDeadlineMisses = "pose_deadline_misses";
inline constexpr std::string_view kPoseTimeouts = "pose_timeouts";
inline constexpr std::string_view kTubesRefused = "tubes_refused";
inline constexpr std::string_view kLastRefusal = "last_tube_refusal";
inline constexpr std::string_view kArrived = "arrived";  ///< "true" / "false"
inline constexpr std::string_view kLastCycleUs = "last_cycle_us";
/// Poses that contradicted the monitor's validated estimate: the declared disturbance or sensor
/// bounds do not hold; the tracker then stops the robot and halts ("halted": "true").
inline constexpr std::string_view kModelViolations = "model_violations";
inline constexpr std::string_view kMonitorRestarts = "monitor_restarts";
inline constexpr std::string_view kHalted = "halted";  ///< "true" / "false"
}  // namespace status_key

}  // namespace vtt::tracker_node
