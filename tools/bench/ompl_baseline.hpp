#pragma once
// OMPL's planners on the same map as the box-RRT: the non-validated baselines of
// vtt_bench_planner. Geometric RRT on DubinsStateSpace (continuous Dubins curves, motion checks
// at a chosen spacing or at OMPL's default resolution) and kinodynamic control::RRT on the Dubins
// ODE (random controls from the control bounds held for random durations). Libompl 1.5.2 (Debian)
// is built with assertions and aborts now and then (ompl-facts: dubinsRSL epsilon assertion), so
// every run happens in a forked child process and an abort is reported, not fatal.
#include <cstdint>
#include <limits>
#include <string>

#include "core/planning/obstacle_index.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::bench {

enum class OmplPlanner {
  kGeometricRrt,  ///< og::RRT on DubinsStateSpace, turning radius v_max / u_max
  kControlRrt,    ///< oc::RRT, x' = v cos th, y' = v sin th, th' = u, (v, u) in the bounds
};

struct OmplQuery {
  OmplPlanner planner = OmplPlanner::kGeometricRrt;
  std::uint64_t seed = 1;
  double timeout_s = 10;
  double obstacle_margin_m = 0.1;  ///< obstacles grown, workspace shrunk by this
  /// Geometric RRT: motion checks every resolution_m metres; NaN keeps OMPL's default (1% of
  /// the space's maximum extent).
  double resolution_m = 0.02;
  /// Control RRT: propagation step [s] (each step's end state is checked) and the control
  /// duration range in steps.
  double propagation_step_s = 0.05;
  unsigned min_control_steps = 1, max_control_steps = 20;
  /// Solve the query once untimed in the child before the timed solve (page faults, caches).
  bool warm_up = true;
  /// How the state checker finds the grown obstacles: kLinear (every one, as before issue 16)
  /// or kGrid (the planner's ObstacleIndex; same answers).
  planning::ObstacleSearch search = planning::ObstacleSearch::kLinear;
};

struct OmplRun {
  std::string status;  ///< "solved", "approximate", "timeout", "aborted" (child killed by a signal)
  double plan_ms = std::numeric_limits<double>::quiet_NaN();  ///< solve() time inside the child
  double path_length_m = 0;
  /// Largest distance [m] between two consecutive checked states of a motion (geometric: the
  /// check resolution; control: propagation step times v_max).
  double check_spacing_m = std::numeric_limits<double>::quiet_NaN();
};

/// One query from the centre of the initial box to the goal box (any heading); RNG seeded with
/// query.seed.
OmplRun run_ompl(const Scenario& scenario, const OmplQuery& query);

}  // namespace vtt::bench
