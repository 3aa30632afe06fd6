// The planner's reading of a run-time goal (/goal_pose) and of the robot's enclosure as a start.
#include "planner/goal_request.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtt::planner_node {
namespace {

Scenario world() {
  Scenario s;
  s.workspace << Interval(0, 10), Interval(0, 10);
  PlanarBox obstacle;
  obstacle << Interval(2.5, 3.5), Interval(0, 6);
  s.obstacles = {obstacle};
  return s;
}

msg::PoseStamped pose(double x, double y, double yaw = 0.0) {
  msg::PoseStamped g;
  g.header.frame_id = "map";
  g.pose.position = {x, y, 0.0};
  g.pose.orientation = {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)};
  return g;
}

TEST(GoalRequest, AGoalBoxIsThePositionPlusMinusTheToleranceInsideTheWorkspace) {
  const GoalDecision d = goal_from_pose(pose(9.9, 5.0), world(), {"map", 0.3});
  ASSERT_TRUE(d.goal) << d.refusal;
  EXPECT_GT((*d.goal)(0).lower(), 9.6 - 1e-12);
  EXPECT_LT((*d.goal)(0).lower(), 9.6 + 1e-12);
  EXPECT_EQ((*d.goal)(0).upper(), 10.0);  // clipped to the workspace
  EXPECT_LE((*d.goal)(1).upper(), 5.3);   // rounded inward
  EXPECT_TRUE((*d.goal)(2).is_entire());  // any heading by default
}

TEST(GoalRequest, AHeadingToleranceBoundsTheYaw) {
  const GoalDecision d = goal_from_pose(pose(5, 8, 1.0), world(), {"map", 0.3, 0.1});
  ASSERT_TRUE(d.goal) << d.refusal;
  EXPECT_NEAR((*d.goal)(2).lower(), 0.9, 1e-12);
  EXPECT_NEAR((*d.goal)(2).upper(), 1.1, 1e-12);
  EXPECT_TRUE((*d.goal)(2).subset_of(Interval(0.9 - 1e-12, 1.1 + 1e-12)));
}

TEST(GoalRequest, RefusalsNameTheOffendingValue) {
  const Scenario s = world();
  EXPECT_EQ(goal_from_pose(pose(3.0, 3.0), s, {}).refusal,
            "goal (3, 3) is inside obstacle 0 (x 2.5..3.5, y 0..6)");
  EXPECT_NE(goal_from_pose(pose(3.5, 6.0), s, {}).refusal.find("inside obstacle 0"),
            std::string::npos)
      << "obstacles are closed boxes: their corner is in them";
  EXPECT_NE(goal_from_pose(pose(11, 1), s, {}).refusal.find("outside the map/workspace"),
            std::string::npos);
  msg::PoseStamped odom = pose(5, 8);
  odom.header.frame_id = "odom";
  EXPECT_EQ(goal_from_pose(odom, s, {}).refusal,
            "goal in frame 'odom', the planner plans in 'map'");
  msg::PoseStamped tilted = pose(5, 8);
  tilted.pose.orientation = {0.7071, 0.0, 0.0, 0.7071};
  EXPECT_NE(goal_from_pose(tilted, s, {}).refusal.find("not a unit rotation about z"),
            std::string::npos);
  msg::PoseStamped nan = pose(5, 8);
  nan.pose.position.y = std::nan("");
  EXPECT_NE(goal_from_pose(nan, s, {}).refusal.find("not finite"), std::string::npos);
}

TEST(GoalRequest, AGoalBoxThatCannotHoldATubeBoxIsRefused) {
  // The tube's last box is the nominal end +- the tracking margin (0.25 m by default).
  EXPECT_EQ(
      goal_from_pose(pose(5, 8), world(), {"map", 0.25}).refusal,
      "goal tolerance 0.25 m is not above the scenario's tracking margin (0.25 m, 0.25 m): no "
      "tube box fits in the goal box; raise goal_tolerance_m");
  EXPECT_TRUE(goal_from_pose(pose(5, 8), world(), {"map", 0.26}).goal);
}

TEST(GoalRequest, TheStartHoldsEveryLaterEnclosureOfTheStoppedRobot) {
  // Truth t; enclosures of width w from a sensor whose offset moves within the width.
  msg::StateEnclosure first;
  first.box = {{4.0, 4.2}, {1.0, 1.1}, {0.5, 0.52}};
  const StateBox start = start_from_enclosure(first);
  // The truth lies in the first box; a later enclosure of the same width holds the truth too,
  // so it lies within the first one grown by the width.
  for (const double shift : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const double x0 = 4.0 + shift * 0.2;
    const double y0 = 1.0 + shift * 0.1;
    const double t0 = 0.5 + shift * 0.02;
    EXPECT_TRUE(Interval(x0, x0 + 0.2).subset_of(start(0))) << shift;
    EXPECT_TRUE(Interval(y0, y0 + 0.1).subset_of(start(1))) << shift;
    EXPECT_TRUE(Interval(t0, t0 + 0.02).subset_of(start(2))) << shift;
  }
}

}  // namespace
}  // namespace vtt::planner_node
