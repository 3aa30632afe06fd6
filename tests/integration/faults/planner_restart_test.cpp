// The planner dies (SIGKILL) after publishing its tube while the robot follows it, and the
// launcher restarts it; the new planner publishes a tube with a new plan id (plan ids are the
// publication time). The tracker must stay consistent: either it keeps the old tube (refused,
// with the reason) or it switches once, cleanly: no command of the old plan after the first of
// the new one, and at every ground-truth sample the robot is inside the tube of the command in
// force (the old one until the last old command expired, the new one after the first new
// command started, either in between).
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <optional>

#include "../timing_rule.hpp"
#include "demo_monitor/run_summary.hpp"
#include "demo_monitor/tube_containment.hpp"
#include "fault_run.hpp"
#include "node/tracker_interface.hpp"
#include "node/wire_time.hpp"
#include "truth_motion.hpp"

namespace vtt::faults {
namespace {

struct PlanWindows {
  std::optional<std::int64_t> last_old_end_ns;     ///< end of the last old-plan command
  std::optional<std::int64_t> first_new_start_ns;  ///< start of the first new-plan command
  std::size_t old_after_new = 0;                   ///< old-plan commands after a new one
  std::size_t old_commands = 0, new_commands = 0;
};

PlanWindows plan_windows(const std::vector<SeenCommand>& commands, std::uint64_t old_plan,
                         std::uint64_t new_plan) {
  PlanWindows w;
  for (const SeenCommand& c : commands) {
    const std::int64_t start = node::to_ns(c.command.start);
    const std::int64_t end = start + node::to_ns(c.command.horizon);
    if (c.command.plan_id == old_plan) {
      ++w.old_commands;
      if (w.first_new_start_ns) ++w.old_after_new;
      w.last_old_end_ns = std::max(w.last_old_end_ns.value_or(end), end);
    } else if (c.command.plan_id == new_plan) {
      ++w.new_commands;
      if (!w.first_new_start_ns) w.first_new_start_ns = start;
    }
  }
  return w;
}

TEST(PlannerRestarted, TrackerKeepsOneConsistentTube) {
  FaultRun run(kMixed, {"respawn_planner:=true", "respawn_delay:=0.5"});
  ASSERT_TRUE(run.wait_moving(5.0)) << run.context();
  const pid_t planner = run.pid_of("planner-1");
  ASSERT_GT(planner, 0);
  ASSERT_EQ(::kill(planner, SIGKILL), 0);
  ASSERT_GT(run.pid_of("planner-1", 2, 30), 0) << run.context();
  ASSERT_TRUE(run.wait_until([&] { return run.probe().tubes().size() >= 2; }, 60))
      << "the restarted planner published no new tube\n"
      << run.context();
  const int status = run.launch().wait(200);

  const auto tubes = run.probe().tubes();
  ASSERT_EQ(tubes.size(), 2u) << run.context();
  const std::uint64_t old_plan = tubes.begin()->first;  // plan ids grow with time
  const std::uint64_t new_plan = tubes.rbegin()->first;
  const std::string tracker = run.lines_of("tracker-2");
  const bool switched =
      tracker.find("switched to tube " + std::to_string(new_plan)) != std::string::npos;
  const bool refused =
      tracker.find("refused tube " + std::to_string(new_plan)) != std::string::npos;
  EXPECT_TRUE(switched != refused) << "exactly one verdict on the new tube expected\n" << tracker;
  const PlanWindows w = plan_windows(run.probe().commands(), old_plan, new_plan);
  EXPECT_EQ(w.old_after_new, 0u) << "commands of both plans interleaved";
  EXPECT_GT(w.old_commands, 100u);
  if (switched) {
    EXPECT_GT(w.new_commands, 100u);
  } else {
    EXPECT_EQ(w.new_commands, 0u);
  }
  const auto last_tracker = run.probe().last_status("tracker");
  ASSERT_TRUE(last_tracker.has_value());
  EXPECT_EQ(count_in(*last_tracker, std::string(tracker_node::status_key::kPlanId)),
            switched ? new_plan : old_plan);

  // Each ground-truth sample inside the tube of the plan in force.
  demo::TubeContainment old_tube(tubes.at(old_plan));
  demo::TubeContainment new_tube(tubes.at(new_plan));
  std::size_t outside = 0, checked = 0;
  for (const demo::TruthSample& s : by_stamp(run.monitor().snapshot().truth)) {
    const bool old_in_force = !w.first_new_start_ns || s.stamp_ns < *w.first_new_start_ns;
    const bool new_in_force =
        w.first_new_start_ns && (!w.last_old_end_ns || s.stamp_ns >= *w.last_old_end_ns);
    const bool in_old = old_tube.locate(s.x, s.y, s.theta).box.has_value();
    const bool in_new = new_tube.locate(s.x, s.y, s.theta).box.has_value();
    const bool ok = old_in_force && !new_in_force   ? in_old
                    : new_in_force && !old_in_force ? in_new
                                                    : in_old || in_new;
    ++checked;
    if (!ok) ++outside;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(outside, 0u) << run.context();
  std::printf(
      "[faults] new tube %s; %zu old-plan and %zu new-plan commands; %zu/%zu truth samples inside "
      "the tube in force\n",
      switched ? "switched to" : "refused", w.old_commands, w.new_commands, checked - outside,
      checked);
  RecordProperty("switched", switched ? "true" : "false");
  // The plant checks commands against the tube too: no command may fail that check while the
  // two processes switch. Refusals for timing, and command deadline misses (the new planner's
  // search shares the two cores with the control loop), are reported (../timing_rule.hpp).
  const auto plant = run.probe().last_status("plant");
  ASSERT_TRUE(plant.has_value());
  ::vtt::testing::expect_only_timing_refusals(::vtt::testing::refusal_counts(plant->values),
                                              run.context());
  const demo::RunSummary s = demo::summarize(run.monitor().snapshot());
  ::vtt::testing::report_deadline_misses(s.command_deadline_misses, s.plant_max_pose_lateness_ms,
                                         "planner restart");
  EXPECT_EQ(status, 0) << run.context();
  EXPECT_TRUE(s.goal_reached) << run.context();
}

}  // namespace
}  // namespace vtt::faults
