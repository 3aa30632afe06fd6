#include "core/planning/planner_status.hpp"

namespace vtt::planning {

std::string_view to_string(PlannerStatus status) noexcept {
  switch (status) {
    case PlannerStatus::kSolved:
      return "solved";
    case PlannerStatus::kTimeout:
      return "timeout";
    case PlannerStatus::kInvalidStart:
      return "invalid_start";
    case PlannerStatus::kInvalidGoal:
      return "invalid_goal";
    case PlannerStatus::kStartInCollision:
      return "start_in_collision";
    case PlannerStatus::kTubeCheckFailed:
      return "tube_check_failed";
    case PlannerStatus::kUnsolvable:
      return "unsolvable";
  }
  return "unknown";
}

}  // namespace vtt::planning
