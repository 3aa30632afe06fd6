#pragma once
/// The planner's topics and the keys of its status (names as node/topics.hpp says, shown for
/// the default namespace).
///  - /vtt/tube              vtt_msgs/Tube (QoS "tube": reliable, transient local, depth 1): the
///                           plan, so a late or restarted tracker still gets it
///  - /vtt/planner/markers   visualization_msgs/MarkerArray (QoS "markers"): workspace, obstacles
///                           (red), goal (blue), initial box (grey), tube boxes (black) and
///                           their centres (green), in frame_id
///  - /goal_pose (read)      geometry_msgs/PoseStamped (QoS "goal"), with goal_source: topic:
///                           a goal to plan for, as rviz's "2D Goal Pose" publishes it
///  - /vtt/pose (read)       vtt_msgs/StateEnclosure (QoS "pose"), with goal_source: topic:
///                           the robot's enclosure, the start of the next plan
///  - /map (read)            nav_msgs/OccupancyGrid (QoS "map"), with map_source: topic: the
///                           obstacles (occupied and unknown cells) and the workspace
///  - /diagnostics           diagnostic_msgs/DiagnosticArray, one status named after the node
///                           ("/planner") with the keys below
#include <string_view>

#include "node/topics.hpp"

namespace vtt::planner_node {

using node::kDiagnosticsTopic;
using node::kPoseTopic;
using node::kTubeTopic;
inline constexpr std::string_view kGoalTopic = "goal_pose";  ///< relative, as Nav2's
inline constexpr std::string_view kMapTopic = "map";         ///< relative, as Nav2's
inline constexpr std::string_view kMarkersTopic = "vtt/planner/markers";

namespace status_key {
/// planning | solved | <status name>; with goal_source topic also: waiting for a goal | goal
/// refused
inline constexpr std::string_view kState = "state";
inline constexpr std::string_view kIterations = "iterations";
inline constexpr std::string_view kTreeSize = "tree_size";
inline constexpr std::string_view kBestDistance = "best_distance_to_goal_m";
inline constexpr std::string_view kBoxes = "tube_boxes";
inline constexpr std::string_view kPlanId = "plan_id";
inline constexpr std::string_view kPlanMs = "plan_ms";
inline constexpr std::string_view kMessage = "message";
}  // namespace status_key

}  // namespace vtt::planner_node
