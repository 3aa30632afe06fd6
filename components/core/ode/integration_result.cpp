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

}  // namespace vtt
