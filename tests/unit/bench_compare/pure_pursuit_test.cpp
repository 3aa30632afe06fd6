// The regulated pure pursuit's geometry against hand computations: the lookahead point on the
// path, the arc's curvature, the regulated speed and the model's limits.
#include "bench_compare/pure_pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vtt::bench_compare {
namespace {

TEST(PurePursuit, LookaheadPointOnAStraightPath) {
  PursuitPath path({{0.0, 0.0}, {10.0, 0.0}});
  // Robot 0.3 m off the path at x = 2: the circle of radius 0.5 meets y = 0 at x = 2 + 0.4.
  const Eigen::Vector2d q = path.lookahead_point({2.0, 0.3}, 0.5);
  EXPECT_NEAR(q.x(), 2.4, 1e-12);
  EXPECT_NEAR(q.y(), 0.0, 1e-12);
  EXPECT_NEAR(path.remaining_m(), 8.0, 1e-12);
}

TEST(PurePursuit, LookaheadPointAcrossACorner) {
  PursuitPath path({{0.0, 0.0}, {1.0, 0.0}, {1.0, 5.0}});
  // From (0.8, 0): the circle of radius 0.5 leaves the path on the second leg at
  // y = sqrt(0.25 - 0.04).
  const Eigen::Vector2d q = path.lookahead_point({0.8, 0.0}, 0.5);
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), std::sqrt(0.21), 1e-12);
}

TEST(PurePursuit, LookaheadNeverGoesBackAndEndsAtThePathEnd) {
  PursuitPath path({{0.0, 0.0}, {2.0, 0.0}});
  path.lookahead_point({1.5, 0.0}, 0.2);
  // Pushed back behind its progress, the robot still aims ahead of where it had come.
  const Eigen::Vector2d q = path.lookahead_point({1.0, 0.0}, 0.2);
  EXPECT_GE(q.x(), 1.5);
  EXPECT_EQ(path.lookahead_point({1.9, 0.0}, 0.5), Eigen::Vector2d(2.0, 0.0));
}

TEST(PurePursuit, FarFromThePathItSteersToTheClosestPoint) {
  PursuitPath path({{0.0, 0.0}, {10.0, 0.0}});
  const Eigen::Vector2d q = path.lookahead_point({3.0, 2.0}, 0.5);
  EXPECT_NEAR(q.x(), 3.0, 1e-12);
  EXPECT_NEAR(q.y(), 0.0, 1e-12);
}

TEST(PurePursuit, CurvatureOfTheArcThroughTheTarget) {
  // Heading +x, target (1, 1): the circle through both tangent to +x has radius 1.
  EXPECT_NEAR(pursuit_curvature({0.0, 0.0, 0.0}, {1.0, 1.0}), 1.0, 1e-12);
  EXPECT_NEAR(pursuit_curvature({0.0, 0.0, 0.0}, {1.0, -1.0}), -1.0, 1e-12);
  // Heading +y: left of the robot is -x, so the target (-1, 1) turns it left, radius 1.
  EXPECT_NEAR(pursuit_curvature({0.0, 0.0, std::numbers::pi / 2}, {-1.0, 1.0}), 1.0, 1e-12);
  EXPECT_NEAR(pursuit_curvature({0.0, 0.0, 0.0}, {2.0, 0.0}), 0.0, 1e-15);
  EXPECT_EQ(pursuit_curvature({1.0, 1.0, 0.3}, {1.0, 1.0}), 0.0);
}

TEST(PurePursuit, RegulatedSpeed) {
  PurePursuitSettings s;
  s.desired_speed = 0.6;
  s.regulated_min_radius_m = 0.9;
  s.approach_dist_m = 0.6;
  EXPECT_DOUBLE_EQ(regulated_speed(s, 0.5, 10.0), 0.6);              // radius 2 m >= 0.9 m
  EXPECT_DOUBLE_EQ(regulated_speed(s, 2.0, 10.0), 0.6 * 0.5 / 0.9);  // radius 0.5 m
  EXPECT_DOUBLE_EQ(regulated_speed(s, 0.0, 0.3), 0.3);               // half the approach distance
}

TEST(PurePursuit, ModelLimits) {
  PurePursuitSettings s;
  s.min_speed = 0.2;
  s.max_speed = 1.0;
  s.max_turn_rate = 1.0;
  const tracking::Control slow = limited_command(s, 0.05, 0.0);
  EXPECT_DOUBLE_EQ(slow.v, 0.2);
  // Curvature 2 at 0.6 m/s would turn at 1.2 rad/s: the speed drops to 0.5 to keep the arc.
  const tracking::Control turn = limited_command(s, 0.6, 2.0);
  EXPECT_DOUBLE_EQ(turn.v, 0.5);
  EXPECT_DOUBLE_EQ(turn.u, 1.0);
  // Curvature 10: even at the lowest speed the turn rate is clamped.
  const tracking::Control tight = limited_command(s, 0.6, -10.0);
  EXPECT_DOUBLE_EQ(tight.v, 0.2);
  EXPECT_DOUBLE_EQ(tight.u, -1.0);
  s.lookahead_m = 0.0;
  EXPECT_THROW(check_pure_pursuit_settings(s), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::bench_compare
