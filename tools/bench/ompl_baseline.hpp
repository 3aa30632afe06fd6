#pragma once
// OMPL's geometric RRT on its Dubins state space, on the same map as the box-RRT: the
// non-validated baseline of vtt_bench_planner. Libompl 1.5.2 (Debian) is built with assertions
// and aborts now and then (ompl-facts: dubinsRSL epsilon assertion), so every run happens in a
// forked child process and an abort is reported, not fatal.
#include <cstdint>
#include <string>

#include "core/scenario/scenario.hpp"

namespace vtt::bench {

struct OmplRun {
  std::string status;  ///< "solved", "approximate", "timeout", "aborted" (child killed by a signal)
  double plan_ms = 0;  ///< solve() wall-clock time inside the child (NaN when aborted)
  double path_length_m = 0;
};

/// One RRT query from the centre of the initial box to the goal box (any heading), turning
/// radius v_max / u_max, obstacles grown by `obstacle_margin_m`, motion checks every
/// `resolution_m` metres, at most `timeout_s`; RNG seeded with `seed`.
OmplRun run_ompl_rrt(const Scenario& scenario, std::uint64_t seed, double timeout_s,
                     double obstacle_margin_m = 0.1, double resolution_m = 0.02);

}  // namespace vtt::bench
