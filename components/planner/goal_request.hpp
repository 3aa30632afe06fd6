#pragma once
/// What the planner makes of a goal sent at run time (rviz's "2D Goal Pose" publishes a
/// geometry_msgs/PoseStamped on /goal_pose) and of the robot's current pose enclosure, the start
/// of the next plan once the robot has moved.
#include <limits>
#include <optional>
#include <string>

#include "core/scenario/scenario.hpp"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::planner_node {

struct GoalSettings {
  std::string frame_id = "map";  ///< the planner's frame: a goal in another one is refused
  double tolerance_m = 0.5;      ///< half-width of the goal box in x and y (> 0)
  /// Half-width of the goal heading interval around the pose's yaw; infinite: any heading.
  /// Headings are compared without wrap-around (the tube's theta is continuous).
  double heading_tolerance_rad = std::numeric_limits<double>::infinity();
};

/// The goal box, or why the goal is refused (the message names the value).
struct GoalDecision {
  std::optional<StateBox> goal;
  std::string refusal;  ///< empty when `goal` is set
};

/// The goal box for `pose`: (x, y) +- tolerance_m, clipped to the workspace and rounded inward
/// (reaching any point of a smaller box still reaches the goal), the heading as settings say.
/// Refused: another frame, a number that is not finite, a quaternion that is not a rotation about
/// z (|q| far from 1, or x, y components: the robot moves in the plane), a position outside the
/// workspace or inside an obstacle (closed boxes, as the planner's validity checker tests them).
GoalDecision goal_from_pose(const msg::PoseStamped& pose, const Scenario& scenario,
                            const GoalSettings& settings);

/// The start box of a plan made from a pose enclosure of a stopped robot: `pose.box` grown on
/// each side by its own width (outward rounded). A later enclosure of the same stopped robot,
/// from the same sensor, lies in it, so the tracker finds the robot inside the new tube's first
/// box when the tube arrives.
StateBox start_from_enclosure(const msg::StateEnclosure& pose);

}  // namespace vtt::planner_node
