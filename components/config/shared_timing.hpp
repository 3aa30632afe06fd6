#pragma once
/// The timing the nodes share, stated once: the defaults, config/timing.yaml (a "/**" block that
/// every node reads) and the relations between nodes that the proof and the QoS deadlines need.
/// Each node checks the relations among its own parameters; the relations between two nodes'
/// values are checked where both are known: by the launcher before it starts anything
/// (check_shared_timing below) and, on the wire, by DDS deadline matching.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "config/parameter_set.hpp"

namespace vtt::config {

/// The defaults of every node (what config/timing.yaml states too).
struct SharedTiming {
  double control_period_s = 0.02;    ///< tracker: one command per period (its offered deadline)
  double pose_period_s = 0.02;       ///< plant: one pose enclosure per period (offered deadline)
  double command_deadline_s = 0.08;  ///< plant: requested deadline on commands; a miss brakes
};

/// The file with the shared timing that a node without --params-file reads before its own.
std::string shipped_timing_file();

/// One node's value of a shared parameter: what it is and where it came from.
struct TimingValue {
  double value = 0.0;
  std::string where;  ///< "file:line" of the setting, or "default" (SharedTiming)
};

/// The shared-timing parameters of one tracker and one plant of the same namespace, as each
/// would read them (its parameter set, its defaults where unset).
struct RobotTiming {
  std::string ros_namespace;  ///< "/" or "/robot1"
  TimingValue tracker_pose_period, tracker_pose_deadline, tracker_control_period;
  TimingValue plant_pose_period, plant_command_deadline;
};

/// The tracker's and the plant's values (`tracker` and `plant` as load_node_parameters gives
/// them), with the defaults for what they leave unset (the tracker's pose_deadline_s: twice its
/// pose period).
RobotTiming robot_timing(std::string ros_namespace, const ParameterSet& tracker,
                         const ParameterSet& plant);

/// The relations between the two nodes' values that a run needs, each problem a sentence naming
/// both values and where they were set; empty when all hold:
///   tracker pose_period_s == plant pose_period_s (the tracker's assumption about the plant);
///   tracker pose_deadline_s >= plant pose_period_s (else the pose QoS cannot match);
///   tracker control_period_s <= plant command_deadline_s (else the command QoS cannot match).
std::vector<std::string> shared_timing_problems(const RobotTiming& timing);

}  // namespace vtt::config
