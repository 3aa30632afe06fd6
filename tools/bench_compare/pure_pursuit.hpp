#pragma once
/// A regulated pure-pursuit tracker in the shape of Nav2's Regulated Pure Pursuit controller
/// (nav2_regulated_pure_pursuit_controller): a lookahead point on the path at a fixed distance,
/// the curvature of the arc through it, the speed regulated down on tight curvature and near the
/// goal, then the Dubins model's limits. It follows the tube's box centres and knows nothing of
/// the boxes themselves: the baseline of the proof's value (issue 21). Not validated.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/tracking/flat_feedback.hpp"

namespace vtt::bench_compare {

struct PurePursuitSettings {
  double lookahead_m = 0.6;    ///< > 0: distance of the lookahead point from the robot
  double desired_speed = 0.6;  ///< [m/s] speed on a straight path far from the goal
  /// Curvature regulation (Nav2 regulated_linear_scaling_min_radius): below this turning radius
  /// [m] the speed is scaled by radius / min_radius.
  double regulated_min_radius_m = 0.9;
  /// Approach regulation (Nav2 approach_velocity_scaling_dist): within this path length [m] of
  /// the path's end the speed is scaled by remaining / approach_dist.
  double approach_dist_m = 0.6;
  double min_speed = 0.2;      ///< [m/s] the model's lower speed bound while moving
  double max_speed = 1.0;      ///< [m/s]
  double max_turn_rate = 1.0;  ///< [rad/s]
};

/// Throws std::invalid_argument naming the offending value.
void check_pure_pursuit_settings(const PurePursuitSettings& s);

/// The path to follow (>= 2 points) and the robot's progress along it.
class PursuitPath {
 public:
  /// Throws std::invalid_argument for fewer than two points.
  explicit PursuitPath(std::vector<Eigen::Vector2d> points);

  /// The lookahead point for a robot at p: the first point of the path, after the closest point
  /// to p (searched forward from the progress so far, never backwards), at distance `lookahead_m`
  /// from p (interpolated on the segment the circle crosses); the path's end if the whole rest of
  /// it is nearer. Advances the progress to the closest point.
  Eigen::Vector2d lookahead_point(const Eigen::Vector2d& p, double lookahead_m);
  /// Path length from the last closest point to the end [m].
  double remaining_m() const;
  const std::vector<Eigen::Vector2d>& points() const noexcept { return points_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::size_t segment_ = 0;  // segment of the last closest point
  double along_ = 0.0;       // its fraction along that segment, [0, 1]
};

/// Curvature [1/m] of the circular arc from the pose (x, y, theta), tangent to the heading,
/// through `target`: 2 y_r / d^2 with y_r the target's lateral offset in the robot frame and d
/// its distance (Nav2's formula); 0 when the target is at the robot.
double pursuit_curvature(const Eigen::Vector3d& pose, const Eigen::Vector2d& target);

/// The regulated speed [m/s] for curvature `kappa` [1/m] and `remaining_m` of path left, before
/// the model's limits.
double regulated_speed(const PurePursuitSettings& s, double kappa, double remaining_m);

/// The command (v, u = v kappa) within the model's limits: v in [min_speed, max_speed]; where
/// |v kappa| would exceed max_turn_rate the speed is lowered (not below min_speed) to keep the
/// curvature, then u is clamped.
tracking::Control limited_command(const PurePursuitSettings& s, double speed, double kappa);

}  // namespace vtt::bench_compare
