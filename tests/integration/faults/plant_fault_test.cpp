// The plant dies (SIGKILL) while the robot moves. The plant is started by the test, not by the
// launch (whose plant has on_exit: shutdown, so its death would end the run). The tracker must
// say that poses stopped (a missed pose deadline in its status and log, then the pose timeout)
// and stop commanding: no command on /vtt/cmd later than its pose deadline plus a margin after
// the last pose; and it keeps running, ready for poses.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>

#include "fault_run.hpp"
#include "node/tracker_interface.hpp"

namespace vtt::faults {
namespace {

// config/tracker.yaml.
constexpr double kPoseDeadlineS = 0.04;  // pose_deadline_s
constexpr double kLoadMarginS = 0.15;    // a loaded 2-core machine (see tracker_fault_test.cpp)

TEST(PlantKilled, TrackerReportsTheMissedPoseDeadlineAndStopsCommanding) {
  FaultRun run(kMixed, {"plant:=false"});
  launch::testing::LauncherProcess plant(
      VTT_PLANT_EXE, {"--scenario", kSource + "/config/scenarios/reference.yaml", "--dds",
                      kMixed.plant, "--ros-args", "--params-file", kSource + "/config/plant.yaml"});
  ASSERT_TRUE(run.wait_moving(4.0)) << run.context() << plant.err();
  const std::size_t commands_before = run.probe().commands().size();
  const std::int64_t kill_ns = now_ns();
  ASSERT_EQ(::kill(plant.pid(), SIGKILL), 0);
  EXPECT_EQ(plant.wait(10), 128 + SIGKILL);
  run.pump(3.0);
  const std::string tracker_log = run.lines_of("tracker-2");
  const pid_t tracker = run.pid_of("tracker-2");
  EXPECT_TRUE(launch::testing::process_exists(tracker)) << "the tracker died with the plant";

  std::int64_t last_ns = 0;
  for (const SeenCommand& c : run.probe().commands()) last_ns = std::max(last_ns, c.arrival_ns);
  EXPECT_GT(commands_before, 100u);
  const double last_after_kill_s = seconds_between(kill_ns, last_ns);
  EXPECT_LE(last_after_kill_s, kPoseDeadlineS + kLoadMarginS) << tracker_log;
  const auto status = run.probe().last_status("tracker");
  ASSERT_TRUE(status.has_value());
  namespace k = tracker_node::status_key;
  EXPECT_GE(count_in(*status, std::string(k::kPoseDeadlineMisses)), 1u);
  EXPECT_GE(count_in(*status, std::string(k::kPoseTimeouts)), 1u);
  EXPECT_EQ(status->level, msg::DiagnosticStatus::kWarn);
  EXPECT_NE(status->message.find("no pose"), std::string::npos) << status->message;
  EXPECT_NE(tracker_log.find("pose deadline missed"), std::string::npos) << tracker_log;
  EXPECT_NE(tracker_log.find("not commanding"), std::string::npos) << tracker_log;
  std::printf("[faults] last command %.4f s after the plant's death (bound %.2f s); tracker: %s\n",
              last_after_kill_s, kPoseDeadlineS + kLoadMarginS, status->message.c_str());
  RecordProperty("last_command_after_kill_s", std::to_string(last_after_kill_s));

  run.launch().signal(SIGINT);
  EXPECT_EQ(run.launch().wait(30), 130) << run.context();
}

}  // namespace
}  // namespace vtt::faults
