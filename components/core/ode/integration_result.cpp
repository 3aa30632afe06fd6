#include "core/ode/integration_result.hpp"

namespace vtt {

const char* to_string(IntegrationStatus status) {
  switch (status) {
    case IntegrationStatus::kSuccess:
      return "success";
    case IntegrationStatus::kStepFailed:
      return "step_failed";
    case IntegrationStatus::kTooManySteps:
      return "too_many_steps";
    case IntegrationStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

IVector IntegrationResult::tube_hull() const {
  IVector h = initial_box;
  for (const IntegrationStep& s : steps) h = hull(h, s.over_step);
  return h;
}

IVector IntegrationResult::enclosure_over(const Interval& time) const {
  const Eigen::Index n = initial_box.size();
  IVector everything = IVector::Constant(n, Interval::entire());
  if (time.is_empty() || steps.empty() || time.lower() < start_time ||
      time.upper() > reached_time()) {
    return everything;
  }
  IVector h = IVector::Constant(n, Interval::empty());
  for (const IntegrationStep& s : steps) {
    if (s.time.intersects(time)) h = hull(h, s.over_step);
  }
  return is_empty(h) ? everything : h;
}

}  // namespace vtt
