#pragma once
/// What the comparison measures of one run on the true trajectory (issue 21): exits from the
/// tube, collisions with obstacles, and the path for the figure. Independent of every tracker:
/// fed with the plant's true state on its fine grid.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/tube/tube.hpp"

namespace vtt::bench_compare {

/// The world the metrics are taken against.
struct World {
  Tube tube;
  PlanarBox workspace;
  std::vector<PlanarBox> obstacles;
};

/// What one run measured (see RunMetrics::observe).
struct Measured {
  std::uint64_t points = 0;          ///< grid points observed
  std::uint64_t pose_exits = 0;      ///< points in no tube box (x, y, theta)
  std::uint64_t position_exits = 0;  ///< points in no tube box's (x, y) projection
  std::uint64_t collisions = 0;      ///< points inside an obstacle or outside the workspace
  /// Points outside every tube box whose time interval holds the point's time (the planner's
  /// clock, t = 0 at the start; after the tube's last time no box holds t): how far a tracker is
  /// from following the tube in time, not only in space.
  std::uint64_t time_indexed_exits = 0;
  /// Smallest signed position margin to the tube's boundary [m] (negative: outside).
  double min_position_margin = 1e300;
  double first_exit_s = -1.0;         ///< time of the first pose exit [s], or -1
  std::vector<Eigen::Vector2d> path;  ///< recorded true positions
  /// Positions of the first point of every maximal run of pose exits (the figure's marks).
  std::vector<Eigen::Vector2d> exit_marks;
};

class RunMetrics {
 public:
  /// `path_every_s` > 0: keep a path point at most this often (0: keep no path).
  explicit RunMetrics(const World& world, double path_every_s = 0.0);

  /// The true state x at time t [s]. An exit is a grid point whose true state lies in no tube
  /// box: in pose (x, y, theta: the proof's claim) or in position (x, y: what keeps the robot
  /// off the obstacles). A collision is a point strictly inside an obstacle or outside the
  /// workspace.
  void observe(double t, const Eigen::Vector3d& x);

  const Measured& measured() const noexcept { return m_; }

 private:
  const World& world_;
  double path_every_s_;
  double next_path_s_ = 0.0;
  std::size_t pose_hint_ = 0, position_hint_ = 0;
  std::size_t time_lo_ = 0;  // first box whose time interval does not end before t
  bool outside_ = false;
  Measured m_;
};

}  // namespace vtt::bench_compare
