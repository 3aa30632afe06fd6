#include "core/planning/tube_check.hpp"

#include "core/planning/box_rrt.hpp"

namespace vtt::planning {

namespace {

bool bounded(const StateBox& b) {
  return !is_empty(b) && b(0).is_bounded() && b(1).is_bounded() && b(2).is_bounded();
}

void check_box(const Tube& tube, std::size_t k, const StateValidityChecker& checker,
               std::vector<std::string>& issues) {
  const TubeBox& b = tube.boxes[k];
  const std::string at = "box " + std::to_string(k) + ": ";
  if (!bounded(b.state)) issues.push_back(at + "state box empty or unbounded");
  if (b.time.is_empty() || !b.time.is_bounded()) issues.push_back(at + "time interval empty");
  if (!(b.flat(0) == b.state(0)) || !(b.flat(1) == b.state(1))) {
    issues.push_back(at + "flat output (z1, z2) differs from the state's (x, y)");
  }
  if (!checker.is_valid(b.state)) issues.push_back(at + "not proved obstacle-free");
  if (k == 0) return;
  const TubeBox& prev = tube.boxes[k - 1];
  if (b.time.lower() < prev.time.lower() || b.time.upper() < prev.time.upper()) {
    issues.push_back(at + "time interval not sorted after the previous box");
  }
  if (b.time.lower() > prev.time.upper()) issues.push_back(at + "time gap after the previous box");
  if (is_empty(intersect(b.state, prev.state))) {
    issues.push_back(at + "does not overlap the previous box");
  }
}

}  // namespace

std::vector<std::string> check_tube(const Tube& tube, const StateValidityChecker& checker,
                                    const StateBox& initial, const StateBox& goal) {
  std::vector<std::string> issues;
  if (tube.boxes.empty()) {
    issues.emplace_back("tube has no boxes");
    return issues;
  }
  for (std::size_t k = 0; k < tube.boxes.size(); ++k) check_box(tube, k, checker, issues);
  if (!tube.boxes.front().time.contains(0.0))
    issues.emplace_back("first box does not start at t = 0");
  if (!subset_of(initial, tube.boxes.front().state)) {
    issues.emplace_back("first box does not contain the initial box");
  }
  if (!inside_goal(tube.boxes.back().state, goal))
    issues.emplace_back("last box not inside the goal");
  return issues;
}

}  // namespace vtt::planning
