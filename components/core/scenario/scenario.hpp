#pragma once
/// The planning scenario as plain data (no I/O here: components/scenario loads it from YAML).
/// Lengths in metres, angles in radians, times in seconds. Reference values are those of
/// config/scenarios/reference.yaml (issue 4).
#include <string>
#include <vector>

#include "core/model/actuation_disturbance.hpp"
#include "core/planning/box_rrt_params.hpp"
#include "core/tube/tube.hpp"

namespace vtt {

/// Commanded control bounds of the Dubins car: v in [v_min, v_max] m/s, u in [u_min, u_max] rad/s.
struct ControlBounds {
  double v_min = 0.2, v_max = 1.0;
  double u_min = -1.0, u_max = 1.0;
};

/// Half-widths of a box around a nominal pose: x [m], y [m], theta [rad].
struct PoseHalfWidths {
  double x = 0, y = 0, theta = 0;
};

struct Scenario {
  std::string name;
  PlanarBox workspace;
  std::vector<PlanarBox> obstacles;
  /// The robot starts somewhere in this box (theta bounded).
  StateBox initial;
  /// The goal region; theta may be entire (any heading).
  StateBox goal;
  ControlBounds controls;
  ActuationDisturbance disturbance;
  /// Half-widths of the plant's pose enclosure (what the sensor guarantees).
  PoseHalfWidths sensor{0.02, 0.02, 0.01};
  /// Half-widths of the box around the nominal state the tracker is trusted to hold the robot in
  /// at every tree node (includes the sensor half-widths; must exceed them).
  PoseHalfWidths tracking_margin{0.25, 0.25, 0.15};
  planning::BoxRrtParams planner;
};

}  // namespace vtt
