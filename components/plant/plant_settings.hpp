#pragma once
/// The plant node's parameters (config/plant.yaml, a ROS 2 parameter file) as a plain struct.
///
/// Relative file paths in a parameter file are relative to that file's folder (so
/// `scenario_file: scenarios/reference.yaml` in config/plant.yaml names
/// config/scenarios/reference.yaml wherever the process runs); given with -p on the command line
/// they are relative to the working directory.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "config/parameter_set.hpp"
#include "config/shared_timing.hpp"
#include "core/plant/disturbance_source.hpp"
#include "core/scenario/scenario.hpp"
#include "core/tracking/tube_cover.hpp"
#include "plant/plant_controller.hpp"

namespace vtt::plant_node {

struct PlantSettings {
  std::string scenario_file;  ///< required: control bounds, disturbance, sensor, start, goal
  std::string qos_file;       ///< required: QoS profiles (config/qos/vtt.yaml)
  std::string frame_id = "map";
  std::uint64_t seed = 1;  ///< disturbance, sensor offsets and the drawn initial state
  /// The true initial state; unset: drawn uniformly (seeded) inside the scenario's initial box.
  std::optional<Eigen::Vector3d> initial_state;
  config::SourceLocation initial_state_where;  ///< where initial_state was set (for errors)
  double pose_period_s =
      config::SharedTiming{}.pose_period_s;  ///< pose enclosure rate (also the offered deadline)
  double ground_truth_period_s = 0.01;       ///< ground-truth rate (debug topic)
  double status_period_s = 0.2;              ///< status rate (and on every event)
  /// Requested deadline on /vtt/cmd [s]: a miss while moving brakes at once. Must not be shorter
  /// than the deadline the tracker's writer offers (DDS would not match them).
  double command_deadline_s = config::SharedTiming{}.command_deadline_s;
  double max_command_horizon_s = 0.5;  ///< longer horizons are refused
  double max_command_lead_s = 0.5;     ///< commands starting later than this are refused
  double disturbance_switch_period_s = 0.005;
  plant::DisturbanceMode disturbance_mode = plant::DisturbanceMode::kWorstCase;
  /// The simulated car applies the scenario's (declared) disturbance bounds times this (>= 0);
  /// the plant's own re-check of commands and the proof keep the declared bounds.
  double applied_disturbance_scale = 1.0;
  plant::SensorMode sensor_mode = plant::SensorMode::kCorner;
  /// Give up (exit status 1) if the goal is not reached within this time [s] (> 0).
  double max_run_time_s = 120.0;
  /// Keep publishing this long after the goal is reached, so every reader gets the last
  /// samples, then exit 0 [s] (>= 0).
  double linger_s = 0.5;
  /// At the goal: exit (a run to one goal), or wait for the next tube and take its goal (a
  /// robot sent from goal to goal; runs until SIGINT/SIGTERM, max_run_time_s does not apply).
  enum class AfterGoal { kExit, kWait } after_goal = AfterGoal::kExit;
  /// What "inside the tube" means to the plant's own check of every command (tube_check.hpp):
  /// it must be the tracker's `containment`, or honest commands are refused.
  tracking::CoverDims containment = tracking::CoverDims::kPose;
  /// Tube boxes before / after the robot's own box that the check counts as the tube.
  std::size_t tube_check_behind_boxes = 8;
  std::size_t tube_check_ahead_boxes = 24;
};

/// Reads the parameters; unknown ones and bad values are vtt::config::ConfigError at the line
/// that set them.
PlantSettings plant_settings_from(const config::ParameterSet& parameters);

/// The controller's settings: bounds, disturbance, sensor and goal from the scenario, the rest
/// from the parameters; the initial state drawn (seeded) in the scenario's initial box unless
/// given. Throws vtt::config::ConfigError (at initial_state's line) when a given initial state is
/// outside the initial box.
ControllerSettings controller_settings(const Scenario& scenario, const PlantSettings& settings);

/// The parameter names plant_settings_from reads (for --help).
std::string plant_parameters_help();

}  // namespace vtt::plant_node
