// TubeIntake: a well-formed tube passes; wrong frame, a first box without the start, a box
// outside the workspace and a box meeting an obstacle (touching counts) are refused with the
// offending values; refusals are counted and reported in the status.
#include "tracker/tube_intake.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtt::tracker_node {
namespace {

Scenario scenario() {
  Scenario s;
  s.workspace << Interval(0, 10), Interval(0, 10);
  PlanarBox o;
  o << Interval(2.5, 3.5), Interval(0, 6);
  s.obstacles.push_back(o);
  return s;
}

msg::TubeBox box(double x0, double x1, double y0, double y1, double t0, double t1) {
  msg::TubeBox b;
  b.time = {t0, t1};
  b.state = {{x0, x1}, {y0, y1}, {1.4, 1.7}};
  b.flat = {{x0, x1}, {y0, y1}, {-1, 1}, {-1, 1}};
  return b;
}

/// Two boxes left of the obstacle, the start inside the first.
msg::Tube tube() {
  msg::Tube t;
  t.header.frame_id = "map";
  t.plan_id = 3;
  t.initial = {{0.9, 1.1}, {0.9, 1.1}, {1.52, 1.62}};
  t.boxes.push_back(box(0.5, 1.5, 0.5, 1.5, 0, 1));
  t.boxes.push_back(box(0.5, 2.0, 1.0, 7.0, 0.5, 2));
  return t;
}

TEST(TubeIntake, AcceptsATubeInTheFreeWorkspaceThatContainsItsStart) {
  const TubeIntake intake("map", scenario());
  EXPECT_EQ(intake.check(tube()), std::nullopt);
}

TEST(TubeIntake, RefusesAnotherFrame) {
  const TubeIntake intake("map", scenario());
  msg::Tube t = tube();
  t.header.frame_id = "odom";
  const auto why = intake.check(t);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("\"odom\""), std::string::npos) << *why;
  EXPECT_NE(why->find("\"map\""), std::string::npos) << *why;
}

TEST(TubeIntake, RefusesAFirstBoxThatDoesNotContainTheStart) {
  const TubeIntake intake("map", scenario());
  msg::Tube t = tube();
  t.initial.theta = {1.52, 1.75};  // sticks out of [1.4, 1.7] by 0.05
  const auto why = intake.check(t);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("initial.theta [1.52"), std::string::npos) << *why;
  t = tube();
  t.boxes.erase(t.boxes.begin());  // the tube now starts at y = 1 > 0.9
  ASSERT_TRUE(intake.check(t).has_value());
  EXPECT_NE(intake.check(t)->find("boxes[0].state.y [1, 7]"), std::string::npos)
      << *intake.check(t);
}

TEST(TubeIntake, RefusesABoxMeetingAnObstacleEvenIfItOnlyTouches) {
  const TubeIntake intake("map", scenario());
  msg::Tube t = tube();
  t.boxes[1].state.x.upper = 2.5;  // closed boxes: touching the face x = 2.5 collides
  const auto why = intake.check(t);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("boxes[1].state x [0.5, 2.5]"), std::string::npos) << *why;
  EXPECT_NE(why->find("obstacle 0 x [2.5, 3.5] y [0, 6]"), std::string::npos) << *why;
  // One ulp short of the face: separated, accepted.
  t.boxes[1].state.x.upper = std::nextafter(2.5, 0.0);
  EXPECT_EQ(intake.check(t), std::nullopt);
  // Above the obstacle (y > 6) the same x range is free.
  t.boxes[1].state = {{2.0, 4.0}, {6.5, 7.0}, {1.4, 1.7}};
  EXPECT_EQ(intake.check(t), std::nullopt);
}

TEST(TubeIntake, RefusesABoxOutsideTheWorkspace) {
  const TubeIntake intake("map", scenario());
  msg::Tube t = tube();
  t.boxes[1].state.y.upper = 10.5;
  const auto why = intake.check(t);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("boxes[1].state x [0.5, 2] y [1, 10.5] is not inside the workspace"),
            std::string::npos)
      << *why;
}

TEST(TubeIntake, CountsRefusalsAndReportsThemInTheStatus) {
  TubeIntake intake("map", scenario());
  EXPECT_EQ(intake.refuse("7", "header.frame_id \"odom\" ..."),
            "refused tube 7: header.frame_id \"odom\" ...");
  intake.refuse("(edge)", "boxes: 0 elements, expected 1 to 200000");
  EXPECT_EQ(intake.refused(), 2u);
  msg::DiagnosticStatus s;
  intake.add_status(s);
  ASSERT_EQ(s.values.size(), 2u);
  EXPECT_EQ(s.values[0].key, intake_key::kRefused);
  EXPECT_EQ(s.values[0].value, "2");
  EXPECT_EQ(s.values[1].key, intake_key::kLastRefusal);
  EXPECT_EQ(s.values[1].value, "boxes: 0 elements, expected 1 to 200000");
}

TEST(TubeIntake, RefusesAnEmptyFrameName) {
  EXPECT_THROW(TubeIntake("", scenario()), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::tracker_node
