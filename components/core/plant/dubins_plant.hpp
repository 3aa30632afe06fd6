#pragma once
/// The simulated Dubins car: the true state, integrated in closed form (DubinsCar::flow) under
/// piecewise-constant controls and disturbances. Used in-process by the closed-loop tests and the
/// benchmark, and by the plant process.
///
/// Command semantics (the contract the tracker's validation relies on):
/// - a command (v, u, start, horizon) is in force on [start, start + horizon) unless a later
///   command starts earlier; a command whose start is already past when it is submitted is
///   rejected (applying it late would run a different control sequence from the one validated);
/// - when no command is in force, or a stop command (v = u = 0) is, or after brake(), the car is
///   braked: it holds its pose exactly (no disturbance acts on a braked car; core/model/
///   stop_model.hpp, the contract the tracker's proof and the plant's re-check use too). This is
///   what makes validating a command up to its horizon end sufficient: after that the robot does
///   not move.
/// - while any other command is in force the applied controls are v (1 + d), u + e with the
///   DisturbanceSource's (d, e), redrawn every switching period.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/plant/disturbance_source.hpp"

namespace vtt::plant {

/// A control applied from `start_s` [s] for `horizon_s` [s] > 0: speed v [m/s], turn rate u
/// [rad/s].
struct PlantCommand {
  double v = 0.0;
  double u = 0.0;
  double start_s = 0.0;
  double horizon_s = 0.0;
};

class DubinsPlant {
 public:
  /// The true state in long double: the simulation adds no rounding that a validated
  /// enclosure (double, outward rounded) could resolve.
  using TrueState = Eigen::Matrix<long double, 3, 1>;
  /// Called at every grid point and segment end while advancing: (time [s], true state).
  using Observer = std::function<void(double, const Eigen::Vector3d&)>;

  /// True initial state x0 = (x, y, theta) at time t0_s.
  DubinsPlant(const Eigen::Vector3d& x0, DisturbanceSource disturbance, double t0_s = 0.0);

  /// Schedules a command; false (and ignored) if its start is before the plant's time, or it is
  /// not finite, or horizon <= 0. Supersedes scheduled commands that start at or after it.
  /// Times are taken to the nearest nanosecond: the plant's clock is integer ns, so every
  /// duration it simulates is exact (a time given as approx_seconds(ns) is that ns exactly).
  bool submit(const PlantCommand& command);

  /// Brakes now: every command in force or scheduled is dropped, the car holds its pose from
  /// time() on until a command submitted later starts.
  void brake() noexcept { schedule_.clear(); }

  /// Integrates the true state up to t_s >= time() (to the nearest ns). If `observer` is set it
  /// is called at every multiple of grid_s > 0 inside the interval and at every
  /// control/disturbance switch, so a test sees the continuous-time trajectory on a fine grid.
  void advance_to(double t_s, const Observer& observer = {}, double grid_s = 1e-3);

  /// The true state rounded to double (what a test or a picture needs).
  Eigen::Vector3d state() const { return state_.cast<double>(); }
  /// The true state itself (what the pose sensor encloses).
  const TrueState& true_state() const noexcept { return state_; }
  double time() const noexcept;
  std::int64_t time_ns() const noexcept { return time_ns_; }
  /// The command in force at time(), if any (none: braked).
  std::optional<PlantCommand> command_in_force() const;
  /// The disturbance source (e.g. to install an adversary).
  DisturbanceSource& disturbance() noexcept { return disturbance_; }

 private:
  struct Scheduled {
    double v, u;
    std::int64_t start_ns, end_ns;
  };
  /// Index in schedule_ of the command in force at t, or -1.
  int in_force_at(std::int64_t t) const;
  /// The next time after t at which the control changes (a start or an expiry), or never.
  std::int64_t next_control_event(std::int64_t t) const;
  void drop_finished();

  TrueState state_;
  std::int64_t time_ns_;
  DisturbanceSource disturbance_;
  Disturbance current_{};
  std::int64_t next_switch_ns_;
  std::vector<Scheduled> schedule_;  // sorted by start
};

}  // namespace vtt::plant
