// The comparison's metrics on a hand-made trajectory: an exit is counted for every grid point
// whose true state lies in no tube box, in pose and in position separately; collisions are
// points inside an obstacle or outside the workspace.
#include "bench_compare/run_metrics.hpp"

#include <gtest/gtest.h>

namespace vtt::bench_compare {
namespace {

TubeBox box(double x0, double x1, double y0, double y1, double t0, double t1) {
  TubeBox b;
  b.time = Interval(t0, t1);
  b.state = StateBox(Interval(x0, x1), Interval(y0, y1), Interval(-0.5, 0.5));
  return b;
}

World two_boxes() {
  World w;
  // [0, 2] x [0, 1] then [1.5, 3] x [0, 1]; an obstacle above them.
  w.tube.boxes = {box(0, 2, 0, 1, 0, 2), box(1.5, 3, 0, 1, 1, 3)};
  w.workspace = PlanarBox(Interval(0, 4), Interval(0, 4));
  w.obstacles = {PlanarBox(Interval(1, 2), Interval(2, 3))};
  return w;
}

TEST(RunMetrics, CountsEveryPointOutsideTheTube) {
  const World w = two_boxes();
  RunMetrics m(w, 0.5);
  m.observe(0.0, {0.5, 0.5, 0.0});  // in box 0
  m.observe(1.0, {1.8, 0.5, 0.0});  // in both
  m.observe(1.5, {1.8, 1.2, 0.0});  // above both: exit (pose and position)
  m.observe(2.0, {1.8, 1.5, 0.0});  // still out
  m.observe(2.5, {2.5, 0.5, 0.0});  // back in box 1
  m.observe(3.0, {2.5, 0.5, 0.9});  // heading outside every box: a pose exit only
  m.observe(3.5, {1.5, 2.5, 0.0});  // inside the obstacle
  m.observe(4.0, {4.5, 0.5, 0.0});  // outside the workspace
  EXPECT_EQ(m.measured().points, 8U);
  EXPECT_EQ(m.measured().pose_exits, 5U);
  EXPECT_EQ(m.measured().position_exits, 4U);
  EXPECT_EQ(m.measured().collisions, 2U);
  EXPECT_DOUBLE_EQ(m.measured().first_exit_s, 1.5);
  // One mark per run of consecutive exits: at t = 1.5 and t = 3.0.
  ASSERT_EQ(m.measured().exit_marks.size(), 2U);
  EXPECT_EQ(m.measured().exit_marks[0], Eigen::Vector2d(1.8, 1.2));
  EXPECT_EQ(m.measured().exit_marks[1], Eigen::Vector2d(2.5, 0.5));
  EXPECT_LT(m.measured().min_position_margin, 0.0);
  EXPECT_EQ(m.measured().path.size(), 8U);
}

TEST(RunMetrics, ATrajectoryInsideHasNoExitAndItsMargin) {
  const World w = two_boxes();
  RunMetrics m(w);
  for (int k = 0; k <= 20; ++k) m.observe(0.1 * k, {0.2 + 0.12 * k, 0.4, 0.1});
  EXPECT_EQ(m.measured().pose_exits, 0U);
  EXPECT_EQ(m.measured().collisions, 0U);
  EXPECT_DOUBLE_EQ(m.measured().first_exit_s, -1.0);
  EXPECT_NEAR(m.measured().min_position_margin, 0.2,
              1e-12);  // x = 0.2 at the start, 0.4 from y = 0
  EXPECT_TRUE(m.measured().path.empty());
}

TEST(RunMetrics, TimeIndexedExitsUseTheBoxOfThePointsTime) {
  const World w = two_boxes();  // box 0 holds t in [0, 2], box 1 t in [1, 3]
  RunMetrics m(w);
  m.observe(0.5, {0.5, 0.5, 0.0});  // box 0 at its time: in
  m.observe(1.5, {2.5, 0.5, 0.0});  // box 1 at its time: in
  m.observe(2.5, {0.5, 0.5, 0.0});  // box 0's place after its time, not in box 1: out in time
  m.observe(3.5, {2.5, 0.5, 0.0});  // box 1's place after the tube's last time: out in time
  EXPECT_EQ(m.measured().pose_exits, 0U);
  EXPECT_EQ(m.measured().time_indexed_exits, 2U);
}

}  // namespace
}  // namespace vtt::bench_compare
