#pragma once
/// The tracker against the simulated plant, in one process and without middleware: the
/// closed-loop test and the tracker benchmark run this.
///
/// Timeline (control period T): at t_k = k T the sensor measures the true state, the tracker
/// computes the command that starts at t_{k+1} (the command in force keeps running meanwhile),
/// the plant receives it, and the plant advances to t_{k+1}. The true state is checked against
/// the tube on a fine time grid with the closed-form flow (independent of every enclosure the
/// tracker computed): a grid point outside every tube box is an exit.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/plant/disturbance_source.hpp"
#include "core/plant/pose_sensor.hpp"
#include "core/tracking/tracker.hpp"

namespace vtt::plant {

struct ClosedLoopSettings {
  double max_time_s = 120.0;  ///< give up after this simulated time
  double grid_s = 1e-3;       ///< fine grid of the tube check [s]
  SensorBounds sensor;
  /// The truth exactly on a corner of every pose box by default (the worst case; issue 13).
  SensorMode sensor_mode = SensorMode::kCorner;
  ActuationDisturbance disturbance;
  /// At the bounds, switching at random times, pushing away from the tube box centre.
  DisturbanceMode mode = DisturbanceMode::kWorstCase;
  double switch_period_s = 0.005;
  std::uint64_t seed = 1;
  tracking::CoverDims check_dims = tracking::CoverDims::kPose;  ///< what "in the tube" means
  bool time_cycles = false;  ///< record the wall-clock time of every tracker cycle
};

struct ClosedLoopResult {
  bool arrived = false;  ///< the tracker stopped the robot with its enclosure in the goal
  bool final_state_in_goal = false;  ///< the braked true state is in the goal box
  double arrival_time_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t grid_points = 0;
  std::uint64_t exits = 0;              ///< grid points whose true state lies in no tube box
  std::uint64_t rejected_commands = 0;  ///< commands the plant refused (must be 0)
  double min_margin = 0.0;         ///< smallest distance of the true state to the tube's boundary
  double min_margin_time_s = 0.0;  ///< when it occurred
  Eigen::Vector3d min_margin_state = Eigen::Vector3d::Zero();  ///< and where
  Eigen::Vector3d final_state = Eigen::Vector3d::Zero();
  tracking::TrackerCounters counters;
  std::vector<double> cycle_us;      ///< per-cycle wall-clock time [us] if time_cycles
  std::vector<double> cycle_cpu_us;  ///< per-cycle thread CPU time [us] if time_cycles (immune
                                     ///< to preemption by other processes on a shared machine)
};

/// One line with the outcome and the tracker's counters (for test logs and the benchmark).
std::string summary(const ClosedLoopResult& r);

/// Signed margin of x in the union of the tube boxes: the largest, over the boxes containing x,
/// of the smallest distance to a face (metres for x, y; radians for theta when dims is kPose);
/// negative (-1) if no box contains x. `hint` is a box index to start the local search from, and
/// is updated (a full search only when the local one fails).
double tube_margin(const Tube& tube, const Eigen::Vector3d& x, tracking::CoverDims dims,
                   std::size_t& hint);

/// Runs the tracker from the true initial state x0 until it reports arrival and the plant has
/// braked, or max_time_s. Throws std::invalid_argument for bad settings.
ClosedLoopResult run_closed_loop(const tracking::TrackerSettings& tracker_settings,
                                 const Tube& tube, const StateBox& goal, const Eigen::Vector3d& x0,
                                 const ClosedLoopSettings& settings);

}  // namespace vtt::plant
