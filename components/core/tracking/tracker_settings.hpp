#pragma once
/// Every tunable of the tracker in one plain struct with defaults (the settings of the
/// closed-loop test and the benchmark); filled from config/tracker.yaml by the tracker node.
#include <cstddef>
#include <vector>

#include "core/tracking/command_validator.hpp"
#include "core/tracking/flat_feedback.hpp"
#include "core/tracking/reference_planner.hpp"
#include "core/tracking/tube_locator.hpp"

namespace vtt::tracking {

struct TrackerSettings {
  /// Time between two commands [s] (> 0); each command starts one period after the pose it was
  /// computed from, so the period is also the budget for transport and computation.
  double control_period_s = 0.02;
  /// Validity of a command [s] (>= control_period_s). The plant brakes when it expires, so the
  /// robot survives the loss of horizon / period - 1 consecutive commands.
  double horizon_s = 0.1;
  /// Fallback level 1: the same control with these shorter horizons, tried in order
  /// (each in [control_period_s, horizon_s)).
  std::vector<double> shorter_horizons_s = {0.06, 0.04};
  /// Horizon of the safe stop command (v = u = 0) [s] (> 0): the plant is braked while it is in
  /// force and afterwards (core/model/stop_model.hpp).
  double stop_horizon_s = 0.04;
  /// Boxes before the robot's box and after the spline's target that the validation may use.
  std::size_t check_behind = 8;
  std::size_t check_ahead = 4;
  /// Re-plan the spline when the flat output is farther than this from the reference [m] (> 0),
  /// or when less than `replan_remaining_s` of the spline is left (>= 0).
  double replan_distance_m = 0.06;
  double replan_remaining_s = 0.1;

  /// false: the commands the tracker returned are in force exactly as returned (in process).
  /// true: the plant may have refused some (late arrival): the prefix from the pose to the new
  /// command's start is validated under the hull of the controls of every command whose window
  /// meets it and of the brake (v = u = 0) - the tracker process sets this. The model monitor
  /// uses the same hull between two poses.
  bool uncertain_prefix = false;

  /// A command of an earlier instance of the tracker (a restart) may still run at the plant,
  /// unknown to this one: for this long [s] (>= 0) after the first pose this tracker sees, the
  /// prefix and the monitor assume that any command with v in unknown_speed and u in
  /// unknown_turn_rate may be in force (what the plant accepts). It must cover the plant's
  /// max_command_lead_s + max_command_horizon_s. 0: none (in process). Needs uncertain_prefix.
  double unknown_command_s = 0.0;
  Interval unknown_speed = Interval(0.0);
  Interval unknown_turn_rate = Interval(0.0);

  /// validator.cover.dims decides what "inside the tube" means everywhere (the tracker copies it
  /// into locator.dims and reference.dims).
  FeedbackSettings feedback;
  ReferenceSettings reference;
  LocatorSettings locator;
  ValidatorSettings validator;
};

/// Throws std::invalid_argument naming the offending field and value.
void check_tracker_settings(const TrackerSettings& s);

}  // namespace vtt::tracking
