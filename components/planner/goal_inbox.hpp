#pragma once
/// Where the planner node takes its run-time inputs from (goal_source or map_source: topic): DDS
/// readers in the process (DdsPlanPublisher), a queue in tests. Keeps PlannerNode free of
/// middleware types.
#include <optional>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::planner_node {

class GoalInbox {
 public:
  virtual ~GoalInbox() = default;
  /// The goal received since the last call (the latest when several came), or nothing.
  virtual std::optional<msg::PoseStamped> take_goal() = 0;
  /// The robot's latest pose enclosure, or nothing before the first.
  virtual std::optional<msg::StateEnclosure> latest_pose() = 0;
  /// The map received since the last call (map_source: topic), or nothing.
  virtual std::optional<msg::OccupancyGrid> take_map() = 0;
};

}  // namespace vtt::planner_node
