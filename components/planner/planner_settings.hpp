#pragma once
/// The planner node's parameters (config/planner.yaml, a ROS 2 parameter file, block /planner).
/// Relative paths in a parameter file are relative to that file's folder; given with -p or on
/// the command line they are relative to the working directory.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "config/parameter_set.hpp"

namespace vtt::planner_node {

struct PlannerSettings {
  std::string scenario_file;  ///< required
  std::string qos_file;       ///< required unless dry_run
  std::string frame_id = "map";
  std::optional<std::uint64_t> seed;            ///< overrides the scenario's planner.seed
  std::optional<double> max_time_s;             ///< overrides the scenario's planner.max_time_s
  std::optional<std::uint64_t> max_iterations;  ///< overrides planner.max_iterations
  std::string save_tube;                        ///< write the tube file here ("" = no file)
  double status_period_s = 1.0;                 ///< /diagnostics period while alive (> 0)
  /// After publishing: 0 keeps the node (and its transient-local tube) alive until SIGINT or
  /// SIGTERM; > 0 exits after that many seconds (>= 0).
  double exit_after_s = 0.0;
  /// No DDS at all: plan, print, save the tube file, exit (for tools and CI).
  bool dry_run = false;
  /// Where goals come from: the scenario (plan once at start) or /goal_pose (plan for each
  /// goal received, from the robot's latest pose enclosure once one arrived).
  enum class GoalSource { kScenario, kTopic } goal_source = GoalSource::kScenario;
  /// Where the workspace and the obstacles come from: the scenario, or /map (a
  /// nav_msgs/OccupancyGrid, e.g. from vtt_map_server: occupied and unknown cells are obstacles,
  /// the map's extent the workspace; each new map replaces them). With topic nothing is planned
  /// before the first map.
  enum class MapSource { kScenario, kTopic } map_source = MapSource::kScenario;
  double goal_tolerance_m = 0.5;  ///< /goal_pose: half-width of the goal box in x and y
  /// /goal_pose: half-width of the heading interval; infinite (the default): any heading.
  double goal_heading_tolerance_rad = std::numeric_limits<double>::infinity();
};

/// Reads the parameters; unknown ones and bad values are vtt::config::ConfigError at the line
/// that set them.
PlannerSettings planner_settings_from(const config::ParameterSet& parameters);

/// The parameter names planner_settings_from reads (for --help).
std::string planner_parameters_help();

}  // namespace vtt::planner_node
