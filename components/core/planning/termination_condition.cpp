#include "core/planning/termination_condition.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vtt::planning {

TerminationCondition::TerminationCondition(std::uint64_t max_iterations, double max_time_s)
    : max_iterations_(max_iterations), max_time_s_(max_time_s) {
  if (max_iterations == 0) throw std::invalid_argument("TerminationCondition: max_iterations is 0");
  if (!(max_time_s > 0.0)) {
    throw std::invalid_argument("TerminationCondition: max_time_s must be > 0, got " +
                                std::to_string(max_time_s));
  }
}

bool TerminationCondition::should_stop(std::uint64_t iterations) const noexcept {
  if (iterations >= max_iterations_) return true;
  if (std::isinf(max_time_s_)) return false;
  return elapsed_s() >= max_time_s_;
}

double TerminationCondition::elapsed_s() const noexcept {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace vtt::planning
