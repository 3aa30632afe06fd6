#include "core/planning/box_rrt.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/planning/tube_check.hpp"
#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

using test::planar;
using test::reference_scenario;
using test::state;

PlanResult plan(const Scenario& s) {
  BoxRrt planner = make_box_rrt(s);
  return planner.solve(make_termination(s.planner));
}

std::vector<std::string> issues(const Scenario& s, const PlanResult& r) {
  const BoxWorldValidityChecker checker(s.workspace, s.obstacles);
  return check_tube(r.tube, checker, s.initial, s.goal);
}

TEST(BoxRrt, SolvesTheReferenceScenario) {
  const Scenario s = reference_scenario();
  const PlanResult r = plan(s);
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  EXPECT_TRUE(r.message.empty());
  EXPECT_TRUE(issues(s, r).empty()) << issues(s, r).front();
  ASSERT_FALSE(r.edges.empty());
  // Edges tile the tube: each edge's boxes follow the previous edge's, the terminal box last.
  int next = 0;
  for (const PlanEdge& e : r.edges) {
    EXPECT_EQ(e.first_box, next);
    EXPECT_GE(e.box_count, 1);
    next += e.box_count;
    EXPECT_TRUE(subset_of(e.start_box, r.tube.boxes[e.first_box].state));
  }
  EXPECT_EQ(next + 1, static_cast<int>(r.tube.boxes.size()));
  EXPECT_TRUE(r.edges.front().chained);
  EXPECT_TRUE(subset_of(s.initial, r.edges.front().start_box));
}

TEST(BoxRrt, SameSeedSameTube) {
  const Scenario s = reference_scenario();
  const PlanResult a = plan(s), b = plan(s);
  ASSERT_EQ(a.status, PlannerStatus::kSolved);
  ASSERT_EQ(a.tube.boxes.size(), b.tube.boxes.size());
  for (std::size_t k = 0; k < a.tube.boxes.size(); ++k) {
    EXPECT_TRUE(a.tube.boxes[k].state == b.tube.boxes[k].state) << k;
    EXPECT_TRUE(a.tube.boxes[k].time == b.tube.boxes[k].time) << k;
  }
  EXPECT_EQ(a.progress.iterations, b.progress.iterations);
  Scenario other = s;
  other.planner.seed = 2;
  const PlanResult c = plan(other);
  ASSERT_EQ(c.status, PlannerStatus::kSolved);
  EXPECT_FALSE(c.progress.iterations == a.progress.iterations &&
               c.tube.boxes.size() == a.tube.boxes.size() &&
               c.tube.boxes.back().state == a.tube.boxes.back().state);
}

TEST(BoxRrt, StartInCollision) {
  Scenario s = reference_scenario();
  s.initial = state({2.4, 2.6}, {0.9, 1.1}, {1.5, 1.6});
  const PlanResult r = plan(s);
  EXPECT_EQ(r.status, PlannerStatus::kStartInCollision);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.tube.boxes.empty());
}

TEST(BoxRrt, InvalidStartAndGoal) {
  Scenario s = reference_scenario();
  s.initial(2) = Interval::entire();
  EXPECT_EQ(plan(s).status, PlannerStatus::kInvalidStart);
  s = reference_scenario();
  s.initial = state({2.2, 2.4}, {0.9, 1.1}, {1.5, 1.6});  // free, but its margin box is not
  EXPECT_EQ(plan(s).status, PlannerStatus::kInvalidStart);
  s = reference_scenario();
  s.goal = state({8, 8.3}, {0.5, 2.5}, Interval::entire());  // narrower than the margin box
  EXPECT_EQ(plan(s).status, PlannerStatus::kInvalidGoal);
  s.goal = state(Interval::empty(), {0.5, 2.5}, Interval::entire());
  EXPECT_EQ(plan(s).status, PlannerStatus::kInvalidGoal);
}

TEST(BoxRrt, WalledOffGoalIsProvedUnsolvableBeforeTheSearch) {
  Scenario s = reference_scenario();
  s.obstacles.push_back(planar(6.5, 10, 3, 4));  // walls the goal corner off
  s.obstacles.push_back(planar(3.5, 5.5, 0, 4));
  int reports = 0;
  BoxRrt planner = make_box_rrt(s);
  const PlanResult r =
      planner.solve(make_termination(s.planner), [&](const PlannerProgress&) { ++reports; });
  EXPECT_EQ(r.status, PlannerStatus::kUnsolvable) << r.message;
  EXPECT_NE(r.message.find("the goal is not connected to the start (proved by a paving of "),
            std::string::npos)
      << r.message;
  ASSERT_TRUE(r.connectivity.has_value());
  EXPECT_EQ(r.connectivity->verdict, Connectivity::kSeparated);
  EXPECT_EQ(r.edges_integrated, 0U);
  EXPECT_EQ(reports, 0);
  EXPECT_TRUE(r.tube.boxes.empty());
}

TEST(BoxRrt, UnreachableGoalHeadingTimesOutWithProgress) {
  // The goal admits headings [0, 0.3], exactly twice the margin: every terminal box is wider in
  // heading (the margin box hulled with an end enclosure that grows with the disturbance), so no
  // tube exists, but the paving of positions cannot tell: timeout.
  Scenario s = reference_scenario();
  s.goal(2) = Interval(0, 0.3);
  s.planner.max_iterations = 3000;
  s.planner.progress_every = 1000;
  std::vector<PlannerProgress> seen;
  BoxRrt planner = make_box_rrt(s);
  const PlanResult r = planner.solve(make_termination(s.planner),
                                     [&](const PlannerProgress& p) { seen.push_back(p); });
  EXPECT_EQ(r.status, PlannerStatus::kTimeout);
  EXPECT_NE(r.message.find("3000 iterations"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("start and goal are joined"), std::string::npos) << r.message;
  ASSERT_TRUE(r.connectivity.has_value());
  EXPECT_EQ(r.connectivity->verdict, Connectivity::kJoined);
  ASSERT_EQ(seen.size(), 3U);  // every 1000 iterations (the last one is also the end)
  EXPECT_EQ(seen[0].iterations, 1000U);
  EXPECT_EQ(seen.back().iterations, 3000U);
  EXPECT_GT(seen.back().tree_size, 10U);
  EXPECT_GE(seen.back().best_distance_to_goal, 0.0);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].tree_size, seen[i - 1].tree_size);
    EXPECT_LE(seen[i].best_distance_to_goal, seen[i - 1].best_distance_to_goal);
  }
}

TEST(BoxRrt, StartInsideGoalGivesOneBox) {
  Scenario s = reference_scenario();
  s.goal = state({0, 3}, {0, 2.5}, Interval::entire());
  s.obstacles.clear();
  const PlanResult r = plan(s);
  ASSERT_EQ(r.status, PlannerStatus::kSolved);
  EXPECT_EQ(r.tube.boxes.size(), 1U);
  EXPECT_TRUE(r.edges.empty());
  EXPECT_TRUE(issues(s, r).empty());
}

TEST(BoxRrt, BoundedGoalHeadingIsComparedModulo2Pi) {
  StateBox goal = state({0, 1}, {0, 1}, {-0.5, 0.5});
  EXPECT_TRUE(inside_goal(state({0.2, 0.4}, {0.2, 0.4}, {6.2, 6.4}), goal));
  EXPECT_FALSE(inside_goal(state({0.2, 0.4}, {0.2, 0.4}, {6.2, 6.9}), goal));
  EXPECT_FALSE(inside_goal(state({0.2, 1.4}, {0.2, 0.4}, {0.0, 0.1}), goal));
}

TEST(BoxRrt, RejectsMisuse) {
  const Scenario s = reference_scenario();
  BoxRrtParams p = s.planner;
  auto checker = std::make_shared<BoxWorldValidityChecker>(s.workspace, s.obstacles);
  auto make = [&](const BoxRrtParams& params) {
    return BoxRrt(make_problem(s), params, checker, nullptr);
  };
  EXPECT_THROW(make(p), std::invalid_argument);  // null propagator
  Scenario bad = s;
  bad.planner.steps_per_edge = 0;
  EXPECT_THROW(make_box_rrt(bad), std::invalid_argument);
  bad = s;
  bad.planner.speeds = {2.0};
  EXPECT_THROW(make_box_rrt(bad), std::invalid_argument);
  bad = s;
  bad.planner.goal_bias = 1.5;
  EXPECT_THROW(make_box_rrt(bad), std::invalid_argument);
}

TEST(BoxRrt, OpenLoopModeChainsEveryEdge) {
  Scenario s = reference_scenario();
  s.planner.mode = NodeBoxMode::kOpenLoop;
  s.obstacles.clear();
  s.goal = state({3, 6}, {0.5, 4.5}, Interval::entire());
  const PlanResult r = plan(s);
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  EXPECT_TRUE(issues(s, r).empty());
  for (const PlanEdge& e : r.edges) EXPECT_TRUE(e.chained);
}

}  // namespace
}  // namespace vtt::planning
