// The tracker dies (SIGKILL) or stalls (SIGSTOP, then SIGCONT) in the middle of a run of the
// real processes. Measured from the plant's ground truth: the robot stops within the plant's
// command deadline plus one pose period, never leaves the tube, and moves on to the goal once a
// tracker (the respawned one, or the stalled one woken up) commands again. Commands computed
// before a stall and delivered after it are refused by the plant (its refusal counters).
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>

#include "../timing_rule.hpp"
#include "demo_monitor/run_summary.hpp"
#include "fault_run.hpp"
#include "node/plant_interface.hpp"
#include "node/tracker_interface.hpp"
#include "truth_motion.hpp"

namespace vtt::faults {
namespace {

// config/plant.yaml and config/tracker.yaml.
constexpr double kCommandDeadlineS = 0.08;
constexpr double kPosePeriodS = 0.02;
// The machine has 2 cores shared by every test and build: a loaded scheduler can delay the
// plant's deadline event, its tick and the ground-truth sample by tens of milliseconds.
constexpr double kLoadMarginS = 0.15;
constexpr double kStopBoundS = kCommandDeadlineS + kPosePeriodS + kLoadMarginS;
constexpr double kMovingSpeed = 0.05;  // m/s: the robot was really moving before the fault

void record(const char* key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  ::testing::Test::RecordProperty(key, text);
  std::printf("[faults] %s = %s\n", key, text);
}

/// The verdict every run must satisfy: goal reached, inside the tube on every ground-truth
/// sample, launch clean.
void expect_goal_inside_tube(FaultRun& run, int status) {
  const demo::RunSummary s = demo::summarize(run.monitor().snapshot());
  const std::string context = run.context();
  EXPECT_EQ(status, 0) << context;
  EXPECT_TRUE(s.goal_reached) << context;
  EXPECT_GT(s.truth_samples, 1000u) << context;
  EXPECT_EQ(s.truth_outside, 0u) << to_text(s) << context;
  EXPECT_TRUE(s.always_inside_tube) << context;
  record("truth_samples", static_cast<double>(s.truth_samples));
  if (s.min_margin_m) record("min_margin_m", *s.min_margin_m);
}

class TrackerKilled : public ::testing::TestWithParam<Arrangement> {};

TEST_P(TrackerKilled, PlantStopsInsideTheTubeAndTheRespawnedTrackerReachesTheGoal) {
  FaultRun run(GetParam(), {"respawn_tracker:=true", "respawn_delay:=1.0"});
  ASSERT_TRUE(run.wait_moving(6.0)) << run.context();
  const pid_t tracker = run.pid_of("tracker-2");
  ASSERT_GT(tracker, 0) << run.context();
  ASSERT_TRUE(run.wait_speed(kMovingSpeed)) << run.context();
  const std::int64_t kill_ns = now_ns();
  ASSERT_EQ(::kill(tracker, SIGKILL), 0);
  const pid_t respawned = run.pid_of("tracker-2", 2, 30);
  const std::int64_t respawn_seen_ns = now_ns();  // an upper bound of the restart
  ASSERT_GT(respawned, 0) << run.context();
  const int status = run.launch().wait(200);

  const std::vector<demo::TruthSample> truth = by_stamp(run.monitor().snapshot().truth);
  const double speed_before = max_speed(truth, kill_ns - 200'000'000, kill_ns);
  EXPECT_GT(speed_before, kMovingSpeed) << "not moving when the tracker was killed\n"
                                        << run.context();
  // The respawned tracker cannot command before it exists: until then the robot must be still.
  const auto stop = still_from(truth, kill_ns, respawn_seen_ns - 300'000'000);
  ASSERT_TRUE(stop.has_value()) << "the robot never stopped after the tracker died\n"
                                << run.context();
  const double stop_s = seconds_between(kill_ns, *stop);
  EXPECT_LE(stop_s, kStopBoundS) << run.context();
  const auto resumed = first_motion_after(truth, *stop);
  ASSERT_TRUE(resumed.has_value()) << "never moved again\n" << run.context();
  EXPECT_GT(*resumed, respawn_seen_ns - 1'000'000'000) << "moved before the respawn";
  record("speed_before_kill_mps", speed_before);
  record("stop_after_kill_s", stop_s);
  record("stop_bound_s", kStopBoundS);
  record("moving_again_after_kill_s", seconds_between(kill_ns, *resumed));

  // The new tracker took the planner's tube (transient local) and commanded from the pose.
  const auto tubes = run.probe().tubes();
  ASSERT_EQ(tubes.size(), 1u);
  const auto tracker_status = run.probe().last_status("tracker");
  ASSERT_TRUE(tracker_status.has_value());
  EXPECT_EQ(count_in(*tracker_status, std::string(tracker_node::status_key::kPlanId)),
            tubes.begin()->first);
  std::uint64_t after_respawn = 0;
  for (const SeenCommand& c : run.probe().commands()) {
    if (c.arrival_ns > respawn_seen_ns - 1'000'000'000 && c.command.plan_id == tubes.begin()->first)
      ++after_respawn;
  }
  EXPECT_GT(after_respawn, 50u) << run.context();
  record("commands_after_respawn", static_cast<double>(after_respawn));
  const auto plant = run.probe().last_status("plant");
  ASSERT_TRUE(plant.has_value());
  EXPECT_GE(count_in(*plant, std::string(plant_node::status_key::kSafeStops)), 1u);
  EXPECT_GE(count_in(*plant, std::string(plant_node::status_key::kResumes)), 1u);
  // Commands computed before the plant's safe stop are refused for their timing (late, expired,
  // cancelled: ../timing_rule.hpp); any other refusal would mean a wrong command.
  ::vtt::testing::expect_only_timing_refusals(::vtt::testing::refusal_counts(plant->values),
                                              run.context());
  expect_goal_inside_tube(run, status);
}

INSTANTIATE_TEST_SUITE_P(Vendors, TrackerKilled, ::testing::Values(kMixed, kInverse),
                         [](const auto& p) { return std::string(p.param.name); });

// SIGSTOP for longer than the command deadline (and the tracker's pose timeout), then SIGCONT.
TEST(TrackerStalled, SafeStopThenResumeAndStaleCommandsAreRefused) {
  constexpr double kStallS = 0.5;
  constexpr std::size_t kStale = 3;
  FaultRun run(kMixed, {});
  run.probe().open_command_writer();  // discovered while the robot starts
  ASSERT_TRUE(run.wait_moving(6.0)) << run.context();
  // The plant's reader, the monitor's and the probe's own (local) one.
  ASSERT_TRUE(run.wait_until([&] { return run.probe().command_readers() >= 3; }, 10))
      << run.probe().command_readers() << " command readers matched";
  const pid_t tracker = run.pid_of("tracker-2");
  ASSERT_GT(tracker, 0);
  ASSERT_TRUE(run.wait_speed(kMovingSpeed)) << run.context();
  const std::vector<SeenCommand> before = run.probe().commands();
  ASSERT_GE(before.size(), kStale);
  const std::int64_t stop_ns = now_ns();
  ASSERT_EQ(::kill(tracker, SIGSTOP), 0);
  run.pump(kStallS);
  const std::int64_t cont_ns = now_ns();
  ASSERT_EQ(::kill(tracker, SIGCONT), 0);
  // Moving again, then the commands the tracker computed before the stall arrive late.
  ASSERT_TRUE(run.wait_until(
      [&] {
        return first_motion_after(by_stamp(run.monitor().snapshot().truth), cont_ns).has_value();
      },
      10))
      << run.context();
  for (std::size_t k = before.size() - kStale; k < before.size(); ++k) {
    run.probe().deliver(before[k].command);
    run.pump(0.1);  // one at a time: the writer keeps only the newest for retransmission
  }
  const int status = run.launch().wait(200);

  const std::vector<demo::TruthSample> truth = by_stamp(run.monitor().snapshot().truth);
  const double speed_before = max_speed(truth, stop_ns - 200'000'000, stop_ns);
  EXPECT_GT(speed_before, kMovingSpeed) << run.context();
  const auto still = still_from(truth, stop_ns, cont_ns);
  ASSERT_TRUE(still.has_value()) << "still moving at SIGCONT\n" << run.context();
  EXPECT_LE(seconds_between(stop_ns, *still), kStopBoundS) << run.context();
  const auto resumed = first_motion_after(truth, *still);
  ASSERT_TRUE(resumed.has_value());
  record("stop_after_sigstop_s", seconds_between(stop_ns, *still));
  record("moving_again_after_sigcont_s", seconds_between(cont_ns, *resumed));

  const auto plant = run.probe().last_status("plant");
  ASSERT_TRUE(plant.has_value());
  namespace k = plant_node::status_key;
  const std::string refused = std::string(k::kRefusedPrefix);
  // Only the delivered stale commands repeat a sequence number already accepted.
  EXPECT_EQ(count_in(*plant, refused + "old_sequence"), kStale) << run.context();
  EXPECT_GE(count_in(*plant, std::string(k::kDeadlineMisses)), 1u);
  EXPECT_GE(count_in(*plant, std::string(k::kSafeStops)), 1u);
  EXPECT_GE(count_in(*plant, std::string(k::kResumes)), 1u);
  // Stale commands of the tracker itself (computed before the stall, sent after it) are refused
  // for their timing; nothing but them and the replayed ones may be refused.
  const ::vtt::testing::RefusalCounts refused_by_reason =
      ::vtt::testing::refusal_counts(plant->values);
  ::vtt::testing::expect_only_timing_refusals(refused_by_reason, run.context(),
                                              {{"old_sequence", kStale}});
  for (const auto& [reason, n] : refused_by_reason) {
    record(("refused_" + reason).c_str(), static_cast<double>(n));
  }
  expect_goal_inside_tube(run, status);
}

}  // namespace
}  // namespace vtt::faults
