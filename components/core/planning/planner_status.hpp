#pragma once
/// Outcomes of a planning request. Expected outcomes are values, not exceptions (as in OMPL's
/// PlannerStatus); misuse of the API (e.g. an edge with zero steps) throws std::invalid_argument.
#include <string_view>

namespace vtt::planning {

enum class PlannerStatus {
  kSolved,        ///< a tube from the initial box to the goal was found and checked
  kTimeout,       ///< the termination condition (iterations or time) stopped the search
  kInvalidStart,  ///< the initial box is empty, unbounded, or its margin box is not free
  kInvalidGoal,  ///< the goal is empty, unbounded, outside the workspace, or narrower than a margin
                 ///< box
  kStartInCollision,  ///< the initial box is not proved inside the workspace and obstacle-free
  /// A tube was found but failed the final check_tube (an edge propagator or validity checker
  /// that breaks its contract); no tube is returned.
  kTubeCheckFailed,
  /// Proved before the search: no continuous path from the start region to the goal keeps the
  /// tracking margin clear, so no tube exists (free_space_paving.hpp, planning/README.md).
  kUnsolvable,
};

/// "solved", "timeout", "invalid_start", "invalid_goal", "start_in_collision",
/// "tube_check_failed", "unsolvable".
std::string_view to_string(PlannerStatus status) noexcept;

}  // namespace vtt::planning
