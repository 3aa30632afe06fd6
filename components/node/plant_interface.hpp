#pragma once
/// The plant's topics and the keys of its status, shared by the plant, the demo monitor and the
/// tests (names as node/topics.hpp says, shown for the default namespace).
///
/// Time base of every stamp: ROS time = the system clock (node/wire_time.hpp).
///  - /vtt/pose               vtt_msgs/StateEnclosure  at the pose rate: a box that contains the
///                                                      true state at header.stamp; only once
///                                                      the plant has a tube (before, no
///                                                      command could pass its check)
///  - /vtt/pose_midpoint      geometry_msgs/PoseStamped the midpoint of that box (for rviz, ros2)
///  - /vtt/tube               vtt_msgs/Tube             subscribed (reliable, transient local):
///                                                      every command is checked against it
///  - /vtt/cmd                vtt_msgs/Command          subscribed: applied on [start, start +
///                                                      horizon] if it passes CommandGate
///  - /vtt/debug/ground_truth vtt_msgs/StateStamped     the true state: ONLY for tests and figures
///  - /diagnostics            diagnostic_msgs/DiagnosticArray, one status named after the node
///                            ("/plant") with the keys below
#include <array>
#include <cstddef>
#include <string_view>

#include "node/topics.hpp"

namespace vtt::plant_node {

using node::kCommandTopic;
using node::kDiagnosticsTopic;
using node::kPoseTopic;
using node::kTubeTopic;
inline constexpr std::string_view kPoseMidpointTopic = "vtt/pose_midpoint";
inline constexpr std::string_view kGroundTruthTopic = "vtt/debug/ground_truth";

/// Why the plant refused a command (plant/command_gate.hpp says when each applies).
enum class Refusal : int {
  kNonFinite = 0,
  kOutOfBounds,
  kBadHorizon,
  kOldSequence,
  kExpired,
  kLate,
  kTooEarly,
  kCancelled,
  kNoTube,
  kClaimOutsideTube,
  kNotRevalidated,
  kMalformed,  ///< dropped by the transport's edge validation (not produced by judge())
  kFinished,   ///< arrived after the goal was reached (PlantController)
};
inline constexpr int kRefusalKinds = 13;

/// Stable snake_case name ("late", "out_of_bounds", ...), used in status keys and logs.
inline std::string_view to_string(Refusal r) {
  static constexpr std::array<std::string_view, kRefusalKinds> kNames = {"non_finite",
                                                                         "out_of_bounds",
                                                                         "bad_horizon",
                                                                         "old_sequence",
                                                                         "expired",
                                                                         "late",
                                                                         "too_early",
                                                                         "cancelled",
                                                                         "no_tube",
                                                                         "claim_outside_tube",
                                                                         "revalidation_failed",
                                                                         "malformed",
                                                                         "finished"};
  return kNames.at(static_cast<std::size_t>(r));
}

/// Status keys (DiagnosticStatus.values); numbers are decimal integers unless noted.
namespace status_key {
inline constexpr std::string_view kState = "state";  ///< text: moving, stopped: ..., goal reached
inline constexpr std::string_view kGoalReached = "goal_reached";  ///< "true" / "false"
inline constexpr std::string_view kTime = "time_s";               ///< seconds since plant start
inline constexpr std::string_view kPoses = "poses_published";
inline constexpr std::string_view kGroundTruth = "ground_truth_published";
inline constexpr std::string_view kMaxPoseLateness = "max_pose_lateness_ms";  ///< decimal
inline constexpr std::string_view kMaxWrite = "max_write_ms";                 ///< decimal
inline constexpr std::string_view kMaxWriteTopic = "max_write_topic";         ///< DDS topic
inline constexpr std::string_view kReceived = "commands_received";
inline constexpr std::string_view kAccepted = "commands_accepted";
inline constexpr std::string_view kRefused = "commands_refused";  ///< sum of refused.*
inline constexpr std::string_view kRefusedPrefix = "refused.";    ///< + to_string(Refusal)
inline constexpr std::string_view kDeadlineMisses = "command_deadline_misses";
inline constexpr std::string_view kTrackerLost = "tracker_lost";
inline constexpr std::string_view kIdleSilences = "idle_silences";
inline constexpr std::string_view kSafeStops = "safe_stops";
inline constexpr std::string_view kResumes = "resumes";
inline constexpr std::string_view kLastRefusal = "last_refusal";  ///< text
/// The tube the commands are checked against (0 / 0: none yet) and tube samples refused.
inline constexpr std::string_view kTubePlanId = "tube_plan_id";
inline constexpr std::string_view kTubeBoxes = "tube_boxes";
inline constexpr std::string_view kTubesRefused = "tubes_refused";
/// The plant's own re-validation of commands (rule b): how many, mean and max CPU cost [us].
inline constexpr std::string_view kRevalidations = "revalidations";
inline constexpr std::string_view kRevalidationMeanUs = "revalidation_mean_us";  ///< decimal
inline constexpr std::string_view kRevalidationMaxUs = "revalidation_max_us";    ///< decimal
/// What the simulated car does (plant.yaml): the disturbance mode and sensor mode (their
/// parameter spellings) and the factor on the declared disturbance bounds it applies (decimal).
inline constexpr std::string_view kDisturbanceMode = "disturbance_mode";
inline constexpr std::string_view kAppliedDisturbanceScale = "applied_disturbance_scale";
inline constexpr std::string_view kSensorMode = "sensor_mode";
}  // namespace status_key

}  // namespace vtt::plant_node
