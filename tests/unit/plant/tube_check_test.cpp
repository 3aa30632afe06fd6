// The plant's own check of every command against the tube (tube_check.hpp), with commands built
// by the core: one from the tracker's own pipeline (accepted), one whose claimed enclosure
// leaves the tube (rule a), one whose claim is a lie while its controls drive out of the tube
// (rule b); the prefix under the plant's own schedule; no tube; a new plan id.
//
// Mutation sanity: each rule has a test that passes only if that rule refuses (the command it
// sends passes every other rule), so disabling either rule fails a test here.
#include "plant/tube_check.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "command_helpers.hpp"
#include "corridor_tube.hpp"
#include "node/tube_message.hpp"
#include "plant/command_gate.hpp"
#include "tracker/tracker_messages.hpp"

namespace vtt::plant_node {
namespace {

using testing::corridor_spec;
using testing::kEpoch;
using testing::kMs;

constexpr double kHalfPi = std::numbers::pi / 2;

Tube corridor(std::uint64_t plan_id = 7) { return testing::corridor(plan_id); }

msg::Tube corridor_message(const Tube& tube) { return testing::corridor_message(tube, kEpoch); }

/// The scenario's bounds, as the plant process sets them (controller_settings).
GateLimits gate_limits() {
  GateLimits l;
  l.controls = {0.2, 1.0, -1.0, 1.0};
  l.tube.validator.disturbance = {0.02, 0.02};
  // The reference scenario's workspace and first obstacle, right of the corridor.
  l.tube.frame_id = "map";
  l.tube.workspace = PlanarBox(Interval(0, 10), Interval(0, 10));
  l.tube.obstacles = {PlanarBox(Interval(2.5, 3.5), Interval(0, 6))};
  return l;
}

/// The tracker process's settings on the same bounds (tracker_loop.cpp: uncertain prefix).
tracking::TrackerSettings tracker_settings() {
  tracking::TrackerSettings s;
  s.feedback.min_speed = 0.2;
  s.feedback.max_speed = 1.0;
  s.feedback.max_turn_rate = 1.0;
  s.validator.disturbance = {0.02, 0.02};
  s.uncertain_prefix = true;
  return s;
}

/// The plant's pose enclosure at the epoch: around (1, 1) heading up, not centred on it.
StateBox pose() {
  return {Interval(0.985, 1.025), Interval(0.99, 1.03), Interval(kHalfPi - 0.012, kHalfPi + 0.008)};
}

/// The command the tracker's own pipeline computes from pose() at the epoch, starting one control
/// period later, as the tracker process puts it on the wire.
msg::Command tracker_command() {
  const Tube tube = corridor();
  tracking::Tracker tracker(tracker_settings(), tube, plant::goal_at_end(corridor_spec(), 0.3));
  const tracking::CycleReport r = tracker.cycle(pose(), 0, 20'000'000);
  EXPECT_EQ(r.status, tracking::CycleStatus::kTracking) << r.reason;
  if (!r.command) return {};
  EXPECT_GT(r.command->v, 0.0);
  return tracker_node::command_message(*r.command, kEpoch + 20 * kMs, kEpoch + kMs, tube.plan_id,
                                       "map");
}

/// A gate that knows the corridor (plan 7).
struct Gate : CommandGate {
  Gate() : CommandGate(gate_limits()) {
    install_tube(prepare_tube(corridor_message(corridor())), pose());
  }
};

/// Received 2 ms after the pose at the epoch; nothing scheduled (braked until the start).
constexpr std::int64_t kNow = kEpoch + 2 * kMs;
const OwnMotion kOwn{pose(), kEpoch, {}};

TEST(TubeCheck, AcceptsTheTrackersOwnCommand) {
  Gate g;
  const msg::Command c = tracker_command();
  ASSERT_FALSE(c.enclosure.empty());
  const Verdict v = g.judge(c, kNow, kOwn);
  EXPECT_TRUE(v.accepted()) << to_string(*v.refusal) << ": " << v.detail;
  EXPECT_EQ(g.tube().cost().count, 1u);  // rule (b) ran
  // The tracker's stop command from the same pose passes too.
  msg::Command stop = c;
  stop.v = 0.0;
  stop.u = 0.0;
  EXPECT_TRUE(g.judge(stop, kNow, kOwn).accepted());
}

TEST(TubeCheck, RuleA_RefusesAClaimedEnclosureOutsideTheTube) {
  Gate g;
  msg::Command c = tracker_command();
  ASSERT_GE(c.enclosure.size(), 3u);
  // The controls are the tracker's (rule b alone would accept them); one claimed step lies
  // 0.3 m to the right, partly outside the corridor (x in [0.75, 1.25]).
  c.enclosure[2].box.x.lower += 0.3;
  c.enclosure[2].box.x.upper += 0.3;
  const Verdict v = g.judge(c, kNow, kOwn);
  ASSERT_EQ(v.refusal, Refusal::kClaimOutsideTube) << v.detail;
  EXPECT_NE(v.detail.find("claimed enclosure step 2"), std::string::npos) << v.detail;
  EXPECT_NE(v.detail.find("of plan 7"), std::string::npos) << v.detail;
  EXPECT_EQ(g.tube().cost().count, 0u);  // refused before the re-validation
}

TEST(TubeCheck, RuleB_RefusesControlsThatLeaveTheTubeWhateverTheClaim) {
  Gate g;
  msg::Command c = tracker_command();
  // The claim is the honest command's enclosure (inside the tube), stretched over a longer
  // horizon; the controls turn at the full rate: the heading leaves [pi/2 - 0.15, pi/2 + 0.15]
  // within 0.15 s.
  c.u = 1.0;
  c.v = 1.0;
  c.horizon = node::duration_from_ns(300 * kMs);
  c.enclosure.back().time.upper = 0.3 + 1e-6;
  const Verdict v = g.judge(c, kNow, kOwn);
  ASSERT_EQ(v.refusal, Refusal::kNotRevalidated) << v.detail;
  EXPECT_NE(v.detail.find("the command (v 1 m/s, u 1 rad/s"), std::string::npos) << v.detail;
  EXPECT_NE(v.detail.find("leaves the tube"), std::string::npos) << v.detail;
  // A smaller turn rate is still too much for the whole horizon.
  c.u = -0.7;
  EXPECT_EQ(g.judge(c, kNow, kOwn).refusal, Refusal::kNotRevalidated);
}

TEST(TubeCheck, RuleB_SimulatesThePlantsOwnScheduleUntilTheStart) {
  Gate g;
  const msg::Command c = tracker_command();
  // A command of the plant's own schedule, in force until 20 ms after the start of c, turns at
  // the full rate from the pose's time: by the start (20 ms) the heading is 0.02 rad off, fine;
  // but one in force for 0.3 s before the start drives out of the corridor.
  const std::int64_t start = node::to_ns(c.start);
  const ScheduledControl mild{kEpoch, start + 20 * kMs, 0.5, 1.0};
  EXPECT_TRUE(g.judge(c, kNow, {pose(), kEpoch, std::span(&mild, 1)}).accepted());
  msg::Command late = c;
  late.start = node::time_from_ns(start + 300 * kMs);
  const ScheduledControl hard{kEpoch, start + 400 * kMs, 1.0, 1.0};
  const Verdict v = g.judge(late, kNow, {pose(), kEpoch, std::span(&hard, 1)});
  ASSERT_EQ(v.refusal, Refusal::kNotRevalidated) << v.detail;
  EXPECT_NE(v.detail.find("a scheduled command"), std::string::npos) << v.detail;
  // A scheduled control that starts at the command's start is superseded by it: irrelevant.
  const ScheduledControl superseded{start, start + 400 * kMs, 1.0, 1.0};
  EXPECT_TRUE(g.judge(c, kNow, {pose(), kEpoch, std::span(&superseded, 1)}).accepted());
}

TEST(TubeCheck, RefusesEverythingWithoutATubeOrAPose) {
  CommandGate g(gate_limits());
  const msg::Command c = tracker_command();
  const Verdict v = g.judge(c, kNow, kOwn);
  EXPECT_EQ(v.refusal, Refusal::kNoTube);
  EXPECT_EQ(to_string(*v.refusal), "no_tube");
  // Installed before the plant has a pose: located at the first command instead.
  g.install_tube(g.prepare_tube(corridor_message(corridor())), std::nullopt);
  EXPECT_EQ(g.judge(c, kNow, {std::nullopt, 0, {}}).refusal, Refusal::kNotRevalidated);
  EXPECT_TRUE(g.judge(c, kNow, kOwn).accepted());
  // The plant's own pose outside every box: nothing can be proved.
  StateBox away = pose();
  away(0) = Interval(3.0, 3.04);
  const Verdict lost = g.judge(c, kNow, {away, kEpoch, {}});
  EXPECT_EQ(lost.refusal, Refusal::kNotRevalidated);
  EXPECT_NE(lost.detail.find("in no box of tube"), std::string::npos) << lost.detail;
}

TEST(TubeCheck, SwitchesCleanlyToANewPlanButRefusesTubesItCannotTrust) {
  Gate g;
  const msg::Command c = tracker_command();
  ASSERT_TRUE(g.judge(c, kNow, kOwn).accepted());
  auto install = [&g](const msg::Tube& t) { return g.install_tube(g.prepare_tube(t), pose()); };
  // Each refused with the reason, plan 7 kept and commands still accepted.
  plant::PolylineTubeSpec right = corridor_spec();
  right.waypoints = {{5.0, 1.0}, {5.0, 9.0}};
  Tube moved = plant::make_polyline_tube(right);
  moved.plan_id = 8;
  msg::Tube elsewhere = corridor_message(moved);
  elsewhere.initial = elsewhere.boxes[0].state;  // a tube from (5, 1): consistent, not ours
  EXPECT_EQ(install(elsewhere), "refused tube 8 (keeping plan 7): the plant's own pose " +
                                    box_text(pose()) + " is in none of its boxes");
  msg::Tube nan = corridor_message(corridor(9));
  nan.boxes[3].state.y.upper = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(install(nan).find("refused tube 9 (keeping plan 7): box 3 "), std::string::npos);
  msg::Tube obstacle = corridor_message(corridor(11));
  obstacle.boxes[20].state.x.upper = 2.6;  // y about 6: touches the obstacle x [2.5, 3.5] y [0, 6]
  const std::string through = install(obstacle);
  EXPECT_NE(through.find("refused tube 11 (keeping plan 7): box 20 "), std::string::npos)
      << through;
  EXPECT_NE(through.find("meets an obstacle"), std::string::npos) << through;
  msg::Tube odom = corridor_message(corridor(12));
  odom.header.frame_id = "odom";
  EXPECT_EQ(install(odom),
            "refused tube 12 (keeping plan 7): frame \"odom\" is not the plant's \"map\"");
  // The real tube's tail (the robot is in it, but a tube leads from its start box).
  msg::Tube tail = corridor_message(corridor(14));
  tail.boxes.erase(tail.boxes.begin());
  EXPECT_NE(install(tail).find("refused tube 14 (keeping plan 7): box 0 "), std::string::npos);
  EXPECT_EQ(g.tube().tubes_refused(), 5u);
  EXPECT_EQ(g.tube().plan_id(), 7u);
  EXPECT_TRUE(g.judge(c, kNow, kOwn).accepted());
  // A good new plan replaces it (the robot located by a search of the whole tube); the same
  // plan again changes nothing.
  const std::string boxes = std::to_string(corridor().boxes.size()) + " boxes";
  EXPECT_EQ(install(corridor_message(corridor(13))), "tube 13: " + boxes + " (replaces plan 7)");
  EXPECT_EQ(g.tube().plan_id(), 13u);
  EXPECT_TRUE(g.judge(c, kNow, kOwn).accepted());
  EXPECT_EQ(install(corridor_message(corridor(13))), "tube 13 again: kept");
}

}  // namespace
}  // namespace vtt::plant_node
