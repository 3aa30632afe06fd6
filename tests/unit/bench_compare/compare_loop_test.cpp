// Small closed loops of the comparison on a hand-made L-shaped tube: under the plant's worst case
// at the declared bound vtt's validated tracker leaves the tube at no grid point from any corner
// of the start box (the proof's claim, asserted) and reaches the goal; the loop runs it exactly
// as plant::run_closed_loop does; at 3x the bound it halts on a proved model violation; the two
// baselines run through the same loop.
#include "bench_compare/compare_loop.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/plant/closed_loop.hpp"
#include "core/plant/polyline_tube.hpp"

namespace vtt::bench_compare {
namespace {

plant::PolylineTubeSpec l_shaped() {
  plant::PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 3.0}, {3.0, 3.0}};
  return s;
}

std::vector<Eigen::Vector3d> start_corners() {
  constexpr double kHalfPi = std::numbers::pi / 2;
  std::vector<Eigen::Vector3d> c;
  c.reserve(8);
  for (int i = 0; i < 8; ++i) {
    c.emplace_back((i & 1) ? 1.1 : 0.9, (i & 2) ? 1.1 : 0.9,
                   (i & 4) ? kHalfPi + 0.05 : kHalfPi - 0.05);
  }
  return c;
}

struct Fixture {
  World world;
  StateBox goal;
  tracking::TrackerSettings settings;
  Fixture() {
    world.tube = plant::make_polyline_tube(l_shaped());
    world.workspace = PlanarBox(Interval(0, 5), Interval(0, 5));
    goal = plant::goal_at_end(l_shaped(), 0.25);
  }
};

TEST(CompareLoop, ValidatedTrackerNeverLeavesTheTubeAtTheDeclaredBound) {
  const Fixture f;
  int i = 0;
  for (const Eigen::Vector3d& x0 : start_corners()) {
    LoopSettings ls;  // worst case, corner sensor, the declared disturbance itself
    ls.seed = 100 + static_cast<std::uint64_t>(i++);
    ASSERT_EQ(ls.disturbance, f.settings.validator.disturbance);
    ValidatedTracker tracker(f.settings, f.world.tube, f.goal);
    const LoopResult r = run_compare_loop(tracker, f.world, f.goal, x0, ls);
    EXPECT_EQ(r.measured.pose_exits, 0U) << "x0 " << x0.transpose();
    EXPECT_GT(r.measured.points, r.cycles * 10);  // the 1 ms grid was observed
    EXPECT_TRUE(r.arrived && r.final_in_goal) << "x0 " << x0.transpose();
    EXPECT_EQ(r.model_violations, 0U);
    EXPECT_EQ(r.rejected_commands, 0U);
    EXPECT_EQ(r.cycle_cpu_us.size(), r.cycles);
  }
}

TEST(CompareLoop, RunsTheValidatedTrackerAsTheProjectsClosedLoopDoes) {
  // Same plant, disturbance stream, adversary and sensor as plant::run_closed_loop: the same run.
  const Fixture f;
  const Eigen::Vector3d x0 = start_corners()[5];
  LoopSettings ls;
  ls.seed = 7;
  ValidatedTracker tracker(f.settings, f.world.tube, f.goal);
  const LoopResult r = run_compare_loop(tracker, f.world, f.goal, x0, ls);
  plant::ClosedLoopSettings cs;
  cs.seed = 7;
  const plant::ClosedLoopResult c =
      plant::run_closed_loop(f.settings, f.world.tube, f.goal, x0, cs);
  ASSERT_TRUE(c.arrived) << plant::summary(c);
  EXPECT_TRUE(r.arrived);
  EXPECT_EQ(r.arrival_time_s, c.arrival_time_s);
  EXPECT_EQ(r.final_state, c.final_state);
  EXPECT_EQ(r.measured.pose_exits, c.exits);
  EXPECT_EQ(r.safe_stop_cycles, c.counters.commands_by_level[3]);
}

TEST(CompareLoop, BeyondTheDeclaredBoundTheValidatedTrackerHalts) {
  // The plant at 3x the bound the tracker declares: the monitor proves the violation and the
  // run ends without the goal (never a success), inside the tube.
  const Fixture f;
  LoopSettings ls;
  ls.disturbance = {3 * f.settings.validator.disturbance.dv,
                    3 * f.settings.validator.disturbance.du};
  ValidatedTracker tracker(f.settings, f.world.tube, f.goal);
  const LoopResult r = run_compare_loop(tracker, f.world, f.goal, start_corners()[3], ls);
  EXPECT_TRUE(r.halted);
  EXPECT_GE(r.model_violations, 1U);
  EXPECT_FALSE(r.arrived);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.measured.pose_exits, 0U);
}

TEST(CompareLoop, BaselinesRunTheSameLoop) {
  const Fixture f;
  LoopSettings ls;
  NominalFlatTracker nominal(f.settings, f.world.tube, f.goal);
  const LoopResult a = run_compare_loop(nominal, f.world, f.goal, start_corners()[0], ls);
  EXPECT_TRUE(a.arrived);
  PurePursuitSettings pp;
  PurePursuitTracker pursuit(pp, f.world.tube, f.goal, f.settings.horizon_s);
  const LoopResult b = run_compare_loop(pursuit, f.world, f.goal, start_corners()[0], ls);
  EXPECT_TRUE(b.arrived);
  EXPECT_FALSE(a.timed_out || b.timed_out);
}

}  // namespace
}  // namespace vtt::bench_compare
