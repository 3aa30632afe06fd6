// Closed loop without DDS: the core tracker against the simulated Dubins car, quick versions
// (8 starts on each hand-made tube, 20 plus the 8 start-box corners on the reference tube; the
// 1000-start run on the reference tube is closed_loop_slow_test.cpp).
#include <gtest/gtest.h>

#include "closed_loop_cases.hpp"
#include "core/plant/polyline_tube.hpp"
#include "reference_setup.hpp"

namespace vtt::plant {
namespace {

PolylineTubeSpec straight() {
  PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 4.0}};
  return s;
}

PolylineTubeSpec l_shaped() {
  PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 3.0}, {3.0, 3.0}};
  return s;
}

void run_starts(const tracking::TrackerSettings& ts, const Tube& tube, const StateBox& goal,
                int runs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < runs; ++i) {
    ClosedLoopSettings cs;
    cs.mode = test::mode_for(i);
    cs.seed = seed * 1000 + static_cast<std::uint64_t>(i);
    const Eigen::Vector3d x0 = test::start_state(rng);
    test::expect_good_run(run_closed_loop(ts, tube, goal, x0, cs), x0);
  }
}

TEST(ClosedLoop, StraightCorridor) {
  run_starts({}, make_polyline_tube(straight()), goal_at_end(straight(), 0.25), 8, 1);
}

TEST(ClosedLoop, LShapedCorridor) {
  run_starts({}, make_polyline_tube(l_shaped()), goal_at_end(l_shaped(), 0.25), 8, 2);
}

TEST(ClosedLoop, ReferenceScenarioTube) {
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  run_starts(ts, ref.plan.tube, ref.scenario.goal, 20, 3);
}

TEST(ClosedLoop, ReferenceScenarioWithTheProcessPrefixRule) {
  // The tracker process does not know whether the plant refused a command: it validates the
  // prefix under the hull of the commands possibly in force (uncertain_prefix). Still arrives.
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  ts.uncertain_prefix = true;
  run_starts(ts, ref.plan.tube, ref.scenario.goal, 6, 4);
}

TEST(ClosedLoop, ReferenceScenarioStartCornersAdversarial) {
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  int i = 0;
  for (const Eigen::Vector3d& x0 : test::start_corners()) {
    ClosedLoopSettings cs;
    cs.mode = DisturbanceMode::kAdversarial;
    cs.seed = 500 + static_cast<std::uint64_t>(i++);
    test::expect_good_run(run_closed_loop(ts, ref.plan.tube, ref.scenario.goal, x0, cs), x0);
  }
}

}  // namespace
}  // namespace vtt::plant
