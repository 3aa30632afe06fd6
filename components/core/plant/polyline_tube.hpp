#pragma once
/// Hand-made tubes (a corridor along a polyline) for tests and benchmarks that must not depend on
/// the planner: boxes every `spacing_m` along the path, each the axis-aligned bounding box of a
/// rectangle of half-length `half_length_m` along the path and half-width `half_width_m` across,
/// heading interval = the path's headings within `heading_window_m` of arc length, widened by
/// `heading_margin_rad`. Consecutive boxes overlap when half_length_m > spacing_m / 2.
#include <Eigen/Core>
#include <vector>

#include "core/tube/tube.hpp"

namespace vtt::plant {

struct PolylineTubeSpec {
  std::vector<Eigen::Vector2d> waypoints;  ///< >= 2 distinct consecutive points [m]
  double half_width_m = 0.3;
  double half_length_m = 0.2;
  double spacing_m = 0.1;
  double heading_window_m = 0.5;
  double heading_margin_rad = 0.5;
  double speed_m_s = 0.3;  ///< planned speed: sets the boxes' times and flat derivatives
};

/// Throws std::invalid_argument for fewer than two waypoints or non-positive sizes.
Tube make_polyline_tube(const PolylineTubeSpec& spec);

/// Goal box around the last waypoint: half-size h_m in x and y, any heading.
StateBox goal_at_end(const PolylineTubeSpec& spec, double h_m);

}  // namespace vtt::plant
