#pragma once
/// One closed-loop run of a ComparedTracker against the simulated Dubins car, in process and
/// without middleware, on the timeline of plant::run_closed_loop (closed_loop.hpp): at t_k = k T
/// the sensor measures the truth, the tracker prepares the command starting at t_{k+1}, the plant
/// advances to t_{k+1}. Same plant, same disturbance source and adversary (pushing away from the
/// tube, the project's worst case by default), same pose sensor, for every tracker.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "bench_compare/compared_tracker.hpp"
#include "bench_compare/run_metrics.hpp"
#include "core/plant/disturbance_source.hpp"
#include "core/plant/pose_sensor.hpp"

namespace vtt::bench_compare {

struct LoopSettings {
  double control_period_s = 0.02;
  double max_time_s = 120.0;  ///< give up after this simulated time
  double grid_s = 1e-3;       ///< fine grid of the true-state checks [s]
  plant::SensorBounds sensor;
  plant::SensorMode sensor_mode = plant::SensorMode::kCorner;
  /// What the plant applies (may exceed what the trackers declare: 1.5x, 3x).
  ActuationDisturbance disturbance;
  plant::DisturbanceMode mode = plant::DisturbanceMode::kWorstCase;
  double switch_period_s = 0.005;
  std::uint64_t seed = 1;
  double path_every_s = 0.0;  ///< > 0: record the true path this often (for the figure)
};

struct LoopResult {
  bool arrived = false;        ///< the tracker stopped at the goal
  bool final_in_goal = false;  ///< the braked true state is in the goal box
  Eigen::Vector3d final_state = Eigen::Vector3d::Zero();  ///< the braked true state
  bool halted = false;     ///< the tracker gave up (vtt: model violation)
  bool timed_out = false;  ///< max_time_s reached while still running
  double arrival_time_s = 0.0;
  double halt_time_s = -1.0;  ///< when the tracker halted [s], or -1
  std::uint64_t cycles = 0;
  std::uint64_t safe_stop_cycles = 0;
  std::uint64_t model_violations = 0;
  std::uint64_t rejected_commands = 0;
  Measured measured;                 ///< exits, collisions, path (run_metrics.hpp)
  std::vector<double> cycle_cpu_us;  ///< thread CPU time of every tracker cycle [us]
};

/// Runs `tracker` from the true initial state x0 until it arrived or halted and the plant has
/// braked, or max_time_s.
LoopResult run_compare_loop(ComparedTracker& tracker, const World& world, const StateBox& goal,
                            const Eigen::Vector3d& x0, const LoopSettings& settings);

}  // namespace vtt::bench_compare
