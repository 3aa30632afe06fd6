// The proof's assumptions watched at run time, in the tracker process's setting (uncertain
// prefix): a plant that runs beyond the declared disturbance bound is reported as a model
// violation and stopped, never a success; within the bound nothing is reported. And a tracker
// that starts while an earlier instance's command still runs does not assume the robot braked.
#include <gtest/gtest.h>

#include <array>
#include <iostream>

#include "closed_loop_cases.hpp"
#include "core/interval/duration.hpp"
#include "core/plant/dubins_plant.hpp"
#include "core/plant/polyline_tube.hpp"
#include "core/plant/pose_sensor.hpp"
#include "core/tracking/tracker.hpp"

namespace vtt::plant {
namespace {

/// A corridor with one turn (x in [0.7, 1.3] along its first leg).
PolylineTubeSpec corridor() {
  PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 4.0}, {3.0, 4.0}};
  return s;
}

/// The tracker process's settings (TrackerLoop: uncertain prefix, unknown command after start).
tracking::TrackerSettings process_settings() {
  tracking::TrackerSettings s;
  s.uncertain_prefix = true;
  s.unknown_command_s = 1.0;
  s.unknown_speed = Interval(0.0, 1.0);
  s.unknown_turn_rate = Interval(-1.0, 1.0);
  return s;
}

struct Beyond {
  double scale;
  DisturbanceMode mode;
};

class MonitorBeyondTheBound : public ::testing::TestWithParam<Beyond> {};

TEST_P(MonitorBeyondTheBound, IsReportedAndTheRunDoesNotArrive) {
  // With the truth on a corner of every pose box (the plant's default sensor) the poses soon
  // contradict the estimate at 1.5x, 5x and 25x, pushing outward or switching at random: the
  // tracker reports the model violation, stops and halts, and the run does not arrive. (With
  // offsets inside the box a 1.5x run can stay consistent with the declared model; no sound
  // monitor can tell then, and the plant-side referee, which knows what it simulates, reports
  // it: tests/integration.)
  const Beyond b = GetParam();
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  ClosedLoopSettings cs;
  cs.mode = b.mode;
  cs.disturbance = {0.02 * b.scale, 0.02 * b.scale};  // the tracker declares 0.02, 0.02
  cs.max_time_s = 30.0;
  const ClosedLoopResult r =
      run_closed_loop(process_settings(), tube, goal_at_end(spec, 0.25), {1.0, 1.0, 1.5707963}, cs);
  std::cout << b.scale << "x " << (b.mode == DisturbanceMode::kBangBang ? "switching" : "outward")
            << ": " << summary(r) << "\n";
  EXPECT_GT(r.counters.model_violations, 0U) << summary(r);
  EXPECT_FALSE(r.arrived) << summary(r);
}

INSTANTIATE_TEST_SUITE_P(DeployedSetting, MonitorBeyondTheBound,
                         ::testing::Values(Beyond{1.5, DisturbanceMode::kBangBang},
                                           Beyond{1.5, DisturbanceMode::kWorstCase},
                                           Beyond{5.0, DisturbanceMode::kBangBang},
                                           Beyond{5.0, DisturbanceMode::kWorstCase},
                                           Beyond{25.0, DisturbanceMode::kBangBang},
                                           Beyond{25.0, DisturbanceMode::kWorstCase}),
                         [](const ::testing::TestParamInfo<Beyond>& p) {
                           return std::to_string(static_cast<int>(p.param.scale * 10)) +
                                  "_tenths_" +
                                  (p.param.mode == DisturbanceMode::kBangBang ? "switching"
                                                                              : "outward");
                         });

TEST(MonitorWithinTheBound, ReportsNothingFromEveryStartCorner) {
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  int run = 0;
  for (const Eigen::Vector3d& x0 : test::start_corners()) {
    ClosedLoopSettings cs;
    cs.mode = test::mode_for(run);
    cs.seed = static_cast<std::uint64_t>(++run);
    cs.max_time_s = 40.0;
    const ClosedLoopResult r =
        run_closed_loop(process_settings(), tube, goal_at_end(spec, 0.25), x0, cs);
    test::expect_good_run(r, x0);
  }
}

TEST(MonitorWithinTheBound, ConsecutiveStopsInThePrefixHoldTheTruth) {
  // A tube that ends before the goal: the tracker stops at its end and keeps sending validated
  // stops, so every prefix is a run of stop commands (braked exactly, stop_model.hpp) under the
  // worst turn-rate disturbance. The truth never leaves the tube and never contradicts the
  // estimate.
  PolylineTubeSpec spec;
  spec.waypoints = {{1.0, 1.0}, {1.0, 3.0}};
  const Tube tube = make_polyline_tube(spec);
  StateBox goal;
  goal << Interval(0.8, 1.2), Interval(5.0, 5.5), Interval::entire();
  ClosedLoopSettings cs;
  cs.max_time_s = 20.0;
  const ClosedLoopResult r =
      run_closed_loop(process_settings(), tube, goal, {1.0, 1.0, 1.5707963}, cs);
  EXPECT_FALSE(r.arrived);
  EXPECT_EQ(r.exits, 0U) << summary(r);
  EXPECT_EQ(r.counters.model_violations, 0U) << summary(r);
  EXPECT_GT(r.counters.commands_by_level[3], 50U) << summary(r);  // many consecutive stops
}

TEST(TrackerRestart, AnEarlierInstancesLongCommandIsInThePrefix) {
  // The plant runs a command of an earlier tracker instance (0.5 s, the plant's longest) when a
  // new tracker starts; the new one has sent nothing. Its enclosure at the first command's start
  // must hold the true state: assuming the robot braked (the old rule) loses it.
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  const Eigen::Vector3d x0(1.0, 1.0, 1.5707963);
  for (const bool assume_unknown : {true, false}) {
    DubinsPlant plant(x0, DisturbanceSource({0.02, 0.02}, DisturbanceMode::kBangBang, 5));
    ASSERT_TRUE(plant.submit({0.8, 0.2, 0.0, 0.5}));
    PoseSensor sensor({0.02, 0.02, 0.01}, 6);
    plant.advance_to(0.1);
    tracking::TrackerSettings s = process_settings();
    if (!assume_unknown) s.unknown_command_s = 0.0;
    tracking::Tracker tracker(s, tube, goal_at_end(spec, 0.25));
    const std::int64_t t_p = 100'000'000, t_s = 200'000'000;  // a prefix of 100 ms
    const tracking::CycleReport r = tracker.cycle(sensor.measure(plant.state()), t_p, t_s);
    plant.advance_to(0.2);
    if (assume_unknown) {
      ASSERT_NE(r.status, tracking::CycleStatus::kPrefixInvalid) << r.reason;
      EXPECT_TRUE(contains(r.predicted, plant.state()))
          << r.predicted.transpose() << " vs " << plant.state().transpose();
    } else {
      EXPECT_FALSE(contains(r.predicted, plant.state()))  // the hole of the old rule
          << r.predicted.transpose() << " vs " << plant.state().transpose();
    }
  }
}

TEST(TrackerMemory, RemembersCommandsByTimeNotByCount) {
  // With a horizon of 20 periods every command may still be in force for 20 cycles: all of them
  // are remembered (the old fixed window of 8 dropped commands the plant could still run), and
  // no more than that.
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  tracking::TrackerSettings s = process_settings();
  s.horizon_s = 0.4;
  s.shorter_horizons_s = {0.2, 0.1};
  DubinsPlant plant({1.0, 1.0, 1.5707963},
                    DisturbanceSource({0.02, 0.02}, DisturbanceMode::kBangBang, 9));
  PoseSensor sensor({0.02, 0.02, 0.01}, 10);
  tracking::Tracker tracker(s, tube, goal_at_end(spec, 0.25));
  std::size_t most = 0;
  const std::int64_t period = 20'000'000;
  for (std::int64_t k = 0; k < 200; ++k) {
    const tracking::CycleReport r =
        tracker.cycle(sensor.measure(plant.state()), k * period, (k + 1) * period);
    if (r.command) {
      ASSERT_TRUE(plant.submit({r.command->v, r.command->u, approx_seconds(r.command->start_ns),
                                approx_seconds(r.command->horizon_ns)}));
    }
    most = std::max(most, tracker.remembered_commands());
    plant.advance_to(approx_seconds((k + 1) * period));
  }
  EXPECT_GE(most, 20U);
  EXPECT_LE(most, 22U);
}

}  // namespace
}  // namespace vtt::plant
