// Issue 13, hole 3: every tube box the planner returns with kSolved is proved inside the workspace
// and clear of every obstacle by the injected checker, the terminal box included, also when the
// goal box overlaps an obstacle. If no valid terminal box exists the planner reports a status.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "core/planning/box_rrt.hpp"
#include "core/planning/tube_check.hpp"
#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

using test::planar;
using test::reference_scenario;
using test::state;

// The enclosure of the one undisturbed trajectory from the start box's centre (a robot that a
// tracker holds exactly on its nominal), sound for that trajectory: a point of the arc over
// [t0, t1] lies within the arc length v h of both ends, hence in hull(ends) +- v h / 2. Its boxes
// are much thinner than the planner's margin box, so only the planner's own check can keep the
// terminal box (hulled with the margin box) off an obstacle. The first step also holds the start
// box, so that the tube is connected and passes check_tube.
class NominalPathPropagator final : public EdgePropagator {
 public:
  /// covers_start = false breaks the contract (the start states are not enclosed).
  explicit NominalPathPropagator(bool covers_start = true) : covers_start_(covers_start) {}
  int propagate(const StateBox& start, Control c, double step_s, int steps,
                const StepVisitor& visit) const override {
    const Eigen::Vector3d n0 = mid(start);
    for (int k = 0; k < steps; ++k) {
      StepEnclosure e;
      e.t0 = k * step_s;
      e.t1 = (k + 1) * step_s;
      const Eigen::Vector3d a = dubins_nominal_flow(n0, c, e.t0);
      const Eigen::Vector3d b = dubins_nominal_flow(n0, c, e.t1);
      const double r = 0.5 * c.v * step_s + kSlack;
      for (int i = 0; i < 3; ++i) {
        const double grow = i < 2 ? r : kSlack;
        e.over_step(i) = Interval(std::min(a(i), b(i)) - grow, std::max(a(i), b(i)) + grow);
        e.at_end(i) = Interval(b(i) - kSlack, b(i) + kSlack);
      }
      if (k == 0 && covers_start_)
        e.over_step = hull(e.over_step, start);  // the start states are in the tube
      if (!visit(e)) return k + 1;
    }
    return steps;
  }
  Interval applied_speed(Control c) const override { return Interval(c.v); }

 private:
  static constexpr double kSlack = 1e-9;
  bool covers_start_;
};

struct Planned {
  PlanResult result;
  std::shared_ptr<const BoxWorldValidityChecker> checker;
};

Planned plan_with_nominal_path(const Scenario& s, bool covers_start = true) {
  auto checker = std::make_shared<BoxWorldValidityChecker>(s.workspace, s.obstacles);
  BoxRrt planner(make_problem(s), s.planner, checker,
                 std::make_shared<NominalPathPropagator>(covers_start));
  return {planner.solve(make_termination(s.planner)), checker};
}

// A goal whose every margin-sized box meets a small obstacle at its centre: the margin is 0.25 m,
// so a terminal box inside [8, 9] x [1, 2] is centred in [8.25, 8.75] x [1.25, 1.75] and spans
// 0.5 m, hence meets [8.45, 8.55] x [1.45, 1.55]; the nominal path itself can miss the obstacle.
Scenario goal_around_obstacle() {
  Scenario s = reference_scenario();
  s.goal = state({8, 9}, {1, 2}, Interval::entire());
  s.obstacles.push_back(planar(8.45, 8.55, 1.45, 1.55));
  s.planner.steps_per_edge = 20;  // thin path boxes: 0.05 s steps
  s.planner.max_iterations = 3000;
  return s;
}

void expect_every_box_valid(const Planned& p) {
  const std::vector<TubeBox>& boxes = p.result.tube.boxes;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const StateBox& b = boxes[k].state;
    EXPECT_TRUE(p.checker->is_valid(b))
        << "tube box " << k << " of " << boxes.size() << " (t = [" << boxes[k].time.lower() << ", "
        << boxes[k].time.upper() << "], x = [" << b(0).lower() << ", " << b(0).upper() << "], y = ["
        << b(1).lower() << ", " << b(1).upper() << "]) is not proved clear of the obstacles";
  }
}

TEST(BoxRrtGoalObstacle, TerminalBoxIsCheckedLikeEveryOtherBox) {
  const Planned p = plan_with_nominal_path(goal_around_obstacle());
  expect_every_box_valid(p);
  // Every terminal box (the margin box hulled in) meets the obstacle: no tube exists.
  EXPECT_EQ(p.result.status, PlannerStatus::kTimeout) << to_string(p.result.status);
  EXPECT_TRUE(p.result.tube.boxes.empty());
}

TEST(BoxRrtGoalObstacle, OpenLoopTerminalBoxAvoidsTheObstacle) {
  // Without the margin box the terminal box is the thin end enclosure: solvable, and valid.
  Scenario s = goal_around_obstacle();
  s.planner.mode = NodeBoxMode::kOpenLoop;
  const Planned p = plan_with_nominal_path(s);
  ASSERT_EQ(p.result.status, PlannerStatus::kSolved) << p.result.message;
  expect_every_box_valid(p);
  EXPECT_TRUE(inside_goal(p.result.tube.boxes.back().state, s.goal));
}

TEST(BoxRrtGoalObstacle, ATubeFailingItsFinalCheckIsNotSolved) {
  // A propagator whose first box misses the start states: the search reaches the goal, but the
  // library's final check_tube refuses the tube.
  Scenario s = goal_around_obstacle();
  s.planner.mode = NodeBoxMode::kOpenLoop;
  const Planned p = plan_with_nominal_path(s, false);
  EXPECT_EQ(p.result.status, PlannerStatus::kTubeCheckFailed) << to_string(p.result.status);
  EXPECT_NE(p.result.message.find("initial box"), std::string::npos) << p.result.message;
  EXPECT_TRUE(p.result.tube.boxes.empty());
}

PlanResult plan(const Scenario& s) {
  BoxRrt planner = make_box_rrt(s);
  return planner.solve(make_termination(s.planner));
}

TEST(BoxRrtGoalObstacle, GoalBoxOverlappingAnObstacle) {
  // The default planner on the reference map with an obstacle over the goal's lower-left part:
  // the tube ends in the free part of the goal and every box passes the independent check.
  Scenario s = reference_scenario();
  s.obstacles.push_back(planar(7.5, 8.7, 0, 1.6));
  const PlanResult r = plan(s);
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  const BoxWorldValidityChecker checker(s.workspace, s.obstacles);
  const std::vector<std::string> issues = check_tube(r.tube, checker, s.initial, s.goal);
  EXPECT_TRUE(issues.empty()) << issues.front();
}

TEST(BoxRrtGoalObstacle, GoalCoveredByAnObstacleIsAStatus) {
  Scenario s = reference_scenario();
  s.obstacles.push_back(planar(7.9, 9.6, 0.4, 2.6));
  s.planner.max_iterations = 2000;
  const PlanResult r = plan(s);
  // No free point in the goal: the paving proves it before the search.
  EXPECT_EQ(r.status, PlannerStatus::kUnsolvable) << to_string(r.status);
  EXPECT_TRUE(r.tube.boxes.empty());
  EXPECT_FALSE(r.message.empty());
}

TEST(BoxRrtGoalObstacle, GoalOutsideTheWorkspaceIsInvalid) {
  Scenario s = reference_scenario();
  s.goal = state({11, 12}, {0.5, 2.5}, Interval::entire());
  EXPECT_EQ(plan(s).status, PlannerStatus::kInvalidGoal);
}

}  // namespace
}  // namespace vtt::planning
