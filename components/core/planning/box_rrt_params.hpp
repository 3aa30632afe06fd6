#pragma once
/// Tuning of the box-RRT. Defaults are the ones used on the reference scenario
/// (config/scenarios/reference.yaml); every field can be set from the scenario file.
#include <cstdint>
#include <limits>
#include <vector>

namespace vtt::planning {

/// How a tree node's box is formed from the edge that reaches it (see plan.hpp for what the tube
/// then guarantees).
enum class NodeBoxMode {
  kTrackingMargin,  ///< nominal state +- tracking margin: bounded uncertainty, needs the tracker
  kOpenLoop,        ///< the end enclosure itself: one open-loop guarantee, boxes grow
};

/// Which validated enclosure make_box_rrt gives the planner for its edges.
enum class EdgeEnclosure {
  kClosedForm,   ///< DubinsInclusionPropagator: closed-form bounds, cheapest
  kTaylorModel,  ///< IntegratorEdgePropagator: the general validated integrator (core/ode)
};

struct BoxRrtParams {
  NodeBoxMode mode = NodeBoxMode::kTrackingMargin;
  EdgeEnclosure enclosure = EdgeEnclosure::kClosedForm;
  /// Seed of the planner's RNG: same seed, same problem and same params (iteration-bounded) give
  /// the same tube.
  std::uint64_t seed = 1;
  /// Termination: whichever comes first. Only the iteration budget is deterministic.
  std::uint64_t max_iterations = 20000;
  double max_time_s = std::numeric_limits<double>::infinity();
  /// Nominal duration of one tree edge [s] and the number of validated integration steps it is
  /// split into (each step gives one tube box: the enclosure over that step).
  double edge_duration_s = 1.0;
  int steps_per_edge = 4;
  /// Probability of sampling the goal (its centre position, random heading) instead of a
  /// uniform state.
  double goal_bias = 0.1;
  /// Candidate controls: commanded speeds [m/s] and turn rates [rad/s] (the product set is tried).
  /// Empty means: derived from the control bounds (v_max and the midpoint of v; u_min, u_min/2,
  /// 0, u_max/2, u_max).
  std::vector<double> speeds;
  std::vector<double> turn_rates;
  /// Weight of the heading difference [m/rad] in the distance used to pick the nearest node.
  double heading_weight = 0.5;
  /// How many candidate controls (nearest nominal end first) are integrated before the
  /// iteration gives up; each costs one validated edge integration.
  int max_edge_attempts = 3;
  /// Progress callback period in iterations (0: only at the end).
  std::uint64_t progress_every = 500;
};

}  // namespace vtt::planning
