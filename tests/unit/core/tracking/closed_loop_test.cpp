// Closed loop without DDS: the core tracker against the simulated Dubins car (quick versions).
#include "core/plant/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

/// Start states in the reference scenario's start box.
Eigen::Vector3d start_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> xy(0.9, 1.1), th(M_PI / 2 - 0.05, M_PI / 2 + 0.05);
  return {xy(rng), xy(rng), th(rng)};
}

void run_many(const PolylineTubeSpec& spec, DisturbanceMode mode, int runs, std::uint64_t seed) {
  const Tube tube = make_polyline_tube(spec);
  const StateBox goal = goal_at_end(spec, 0.25);
  const tracking::TrackerSettings ts;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < runs; ++i) {
    ClosedLoopSettings cs;
    cs.mode = mode;
    cs.seed = seed * 1000 + static_cast<std::uint64_t>(i);
    const Eigen::Vector3d x0 = start_state(rng);
    const ClosedLoopResult r = run_closed_loop(ts, tube, goal, x0, cs);
    SCOPED_TRACE(::testing::Message() << "run " << i << " x0 " << x0.transpose());
    EXPECT_EQ(r.exits, 0U);
    EXPECT_TRUE(r.arrived);
    EXPECT_TRUE(r.final_state_in_goal);
    EXPECT_EQ(r.rejected_commands, 0U);
    std::printf("run %d: %s\n", i, summary(r).c_str());
  }
}

TEST(ClosedLoop, StraightCorridorUniformDisturbance) {
  run_many(straight(), DisturbanceMode::kUniform, 5, 1);
}

TEST(ClosedLoop, LShapedCorridorAdversarial) {
  run_many(l_shaped(), DisturbanceMode::kAdversarial, 5, 2);
}

TEST(ClosedLoop, ReferenceScenarioTube) {
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  const Tube& tube = ref.plan.tube;
  std::printf("reference tube: %zu boxes\n", tube.boxes.size());
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 5; ++i) {
    ClosedLoopSettings cs;
    cs.mode = DisturbanceMode::kAdversarial;
    cs.seed = 77 + static_cast<std::uint64_t>(i);
    const Eigen::Vector3d x0 = start_state(rng);
    const ClosedLoopResult r = run_closed_loop(ts, tube, ref.scenario.goal, x0, cs);
    std::printf("ref run %d: %s\n", i, summary(r).c_str());
    EXPECT_EQ(r.exits, 0U);
    EXPECT_TRUE(r.arrived);
  }
}

}  // namespace
}  // namespace vtt::plant
