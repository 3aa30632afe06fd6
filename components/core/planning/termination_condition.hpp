#pragma once
/// When the planner gives up: an iteration budget and a wall-clock budget, whichever comes first
/// (OMPL's PlannerTerminationCondition). Only the iteration budget is deterministic: for "same
/// seed, same tube" set max_time_s to infinity (or large) and bound the iterations.
#include <chrono>
#include <cstdint>
#include <limits>

namespace vtt::planning {

class TerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// max_iterations >= 1; max_time_s > 0 (infinity: no time limit). Throws std::invalid_argument.
  TerminationCondition(std::uint64_t max_iterations,
                       double max_time_s = std::numeric_limits<double>::infinity());

  /// Starts the clock; called by the planner when it begins to search.
  void start() noexcept { start_ = Clock::now(); }
  /// True once `iterations` reached the budget or the time budget elapsed since start().
  bool should_stop(std::uint64_t iterations) const noexcept;
  /// Seconds since start().
  double elapsed_s() const noexcept;

  std::uint64_t max_iterations() const noexcept { return max_iterations_; }
  double max_time_s() const noexcept { return max_time_s_; }

 private:
  std::uint64_t max_iterations_;
  double max_time_s_;
  Clock::time_point start_ = Clock::now();
};

}  // namespace vtt::planning
