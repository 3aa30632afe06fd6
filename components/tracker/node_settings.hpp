#pragma once
/// Parameters of the tracker process (config/tracker.yaml, block /tracker): files, periods, and
/// the core tracker's tuning (core/tracking/tracker_settings.hpp). The scenario file supplies the
/// actuation and disturbance bounds (tracking::apply_scenario); the tube message supplies the
/// tube and the goal.
#include <string>

#include "config/parameter_set.hpp"
#include "config/shared_timing.hpp"
#include "core/tracking/tracker_settings.hpp"

namespace vtt::tracker_node {

struct NodeSettings {
  std::string scenario_file;  ///< bounds of the controls and disturbances
  std::string qos_file;
  std::string frame_id = "map";
  double pose_period_s = config::SharedTiming{}.pose_period_s;  ///< the plant's [s]
  /// Requested deadline on /vtt/pose [s], >= pose_period_s (default: twice it), so that a pose
  /// a little late (or a vendor that reports ~1 ms early, as Fast DDS does) is not a miss.
  double pose_deadline_s = 0.04;
  double pose_timeout_s = 0.1;  ///< no pose for this long: stop commanding (and say so)
  /// A command must reach the plant before its start: never start earlier than now + this [s].
  double min_lead_s = 0.002;
  double status_period_s = 0.2;
  double max_run_time_s = 0.0;        ///< 0: run until SIGINT/SIGTERM
  tracking::TrackerSettings tracker;  ///< control period, horizon, gains, fallbacks
};

/// Reads and checks every parameter; errors name the parameter file and line
/// (vtt::config::ConfigError).
NodeSettings node_settings_from(const config::ParameterSet& p);

/// The parameter list for --help.
std::string tracker_parameters_help();

}  // namespace vtt::tracker_node
