// The tracker process's loop (components/tracker/tracker_loop.hpp) against the in-process plant,
// with explicit nanosecond times and the wire messages, without DDS: it drives the robot to the
// goal, stops commanding when poses stop, and refuses tubes it cannot switch to safely.
#include "tracker/tracker_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/plant/dubins_plant.hpp"
#include "core/plant/polyline_tube.hpp"
#include "core/plant/pose_sensor.hpp"
#include "node/wire_time.hpp"

namespace vtt::tracker_node {
namespace {

constexpr std::int64_t kEpoch = 1'700'000'000'000'000'000;  // ns
constexpr std::int64_t kPeriod = 20'000'000;                // 20 ms

msg::Interval wire(const Interval& i) { return {i.lower(), i.upper()}; }

msg::Tube tube_message(const plant::PolylineTubeSpec& spec, std::uint64_t plan_id) {
  const Tube t = plant::make_polyline_tube(spec);
  msg::Tube m;
  m.plan_id = plan_id;
  const StateBox g = plant::goal_at_end(spec, 0.25);
  m.goal = {wire(g(0)), wire(g(1)), wire(g(2))};
  for (const TubeBox& b : t.boxes) {
    m.boxes.push_back({wire(b.time),
                       {wire(b.state(0)), wire(b.state(1)), wire(b.state(2))},
                       {wire(b.flat(0)), wire(b.flat(1)), wire(b.flat(2)), wire(b.flat(3))}});
  }
  return m;
}

plant::PolylineTubeSpec corridor(double x) {
  plant::PolylineTubeSpec s;
  s.waypoints = {{x, 1.0}, {x, 3.0}};
  return s;
}

NodeSettings settings() {
  NodeSettings s;
  s.scenario_file = "unused";
  s.qos_file = "unused";
  return s;
}

Scenario scenario() {
  Scenario s;
  s.controls = {0.05, 1.0, -1.0, 1.0};
  return s;
}

msg::StateEnclosure pose_at(double x, double y, double theta, std::uint64_t seq, std::int64_t t) {
  msg::StateEnclosure pose;
  pose.header.stamp = node::time_from_ns(t);
  pose.seq = seq;
  pose.box = {{x - 0.02, x + 0.02}, {y - 0.02, y + 0.02}, {theta - 0.01, theta + 0.01}};
  return pose;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns - kEpoch) * 1e-9; }

TEST(TrackerLoop, DrivesThePlantToTheGoalThenStopsCommandingWhenPosesStop) {
  TrackerLoop loop(settings(), scenario());
  EXPECT_NE(loop.on_tube(tube_message(corridor(1.0), 7)).find('7'), std::string::npos);
  plant::DubinsPlant p(
      Eigen::Vector3d(1.0, 1.0, 1.5707963),
      plant::DisturbanceSource({0.02, 0.02}, plant::DisturbanceMode::kBangBang, 3));
  plant::PoseSensor sensor({0.02, 0.02, 0.01}, 4);
  std::uint64_t seq = 0;
  std::int64_t now = kEpoch;
  int refused = 0;
  for (int k = 0; k < 3000 && !loop.arrived(); ++k, now += kPeriod) {
    p.advance_to(seconds(now));
    const StateBox b = sensor.measure(p.state());
    msg::StateEnclosure pose;
    pose.header.stamp = node::time_from_ns(now);
    pose.seq = ++seq;
    pose.box = {wire(b(0)), wire(b(1)), wire(b(2))};
    loop.on_pose(pose, now + 1'000'000);  // received 1 ms later
    const TickOutput out = loop.tick(now + 2'000'000);
    EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
    if (out.command) {
      const msg::Command& c = *out.command;
      EXPECT_EQ(c.plan_id, 7U);
      ASSERT_FALSE(c.enclosure.empty());
      EXPECT_EQ(c.enclosure.front().time.lower, 0.0);
      EXPECT_EQ(node::seconds_to_ns(c.enclosure.back().time.upper), node::to_ns(c.horizon));
      EXPECT_GT(node::to_ns(c.start), now + 2'000'000);  // it can still arrive in time
      refused += p.submit({c.v, c.u, seconds(node::to_ns(c.start)),
                           static_cast<double>(node::to_ns(c.horizon)) * 1e-9})
                     ? 0
                     : 1;
    }
  }
  EXPECT_TRUE(loop.arrived()) << loop.state_text();
  EXPECT_EQ(refused, 0);
  EXPECT_GT(loop.counters().commands, 100U);
  // Poses stop after the goal (the plant has finished): said once, not warned, no trouble.
  TickOutput silent = loop.tick(now + 200'000'000);
  EXPECT_FALSE(silent.command.has_value());
  EXPECT_TRUE(silent.warnings.empty()) << silent.warnings.front();
  ASSERT_EQ(silent.log.size(), 1U);
  EXPECT_NE(silent.log.front().find("the plant has finished"), std::string::npos);
  EXPECT_TRUE(loop.tick(now + 300'000'000).log.empty());
  EXPECT_EQ(loop.counters().pose_timeouts, 1U);
  EXPECT_EQ(loop.status("/tracker", now).status.at(0).level, msg::DiagnosticStatus::kOk);

  const auto said = [](const TickOutput& o, const std::string& what) {
    return std::any_of(o.log.begin(), o.log.end(),
                       [&](const std::string& l) { return l.find(what) != std::string::npos; });
  };
  // The same robot at the goal, its pose box sticking out of it (the sensor's error): nothing new.
  const StateBox goal = plant::goal_at_end(corridor(1.0), 0.25);
  now += 400'000'000;
  loop.on_pose(pose_at(1.0, goal(1).upper() - 0.01, 1.5707963, 1, now), now + 1'000'000);
  EXPECT_FALSE(said(loop.tick(now + 2'000'000), "tracking the tube again"));
  EXPECT_TRUE(loop.arrived());

  // A new plant at the start (poses clear of the goal): the tube is tracked again.
  now += 400'000'000;
  loop.on_pose(pose_at(1.0, 1.0, 1.5707963, 2, now), now + 1'000'000);
  const TickOutput again = loop.tick(now + 2'000'000);
  EXPECT_TRUE(said(again, "tracking the tube again")) << loop.state_text();
  ASSERT_TRUE(again.command.has_value()) << loop.state_text();
  EXPECT_FALSE(loop.arrived());
  // It knows no command in force for restart_unknown_command_s (a stop until then), then drives.
  double v = again.command->v;
  for (std::uint64_t k = 3; k < 120 && v == 0.0; ++k) {
    now += kPeriod;
    loop.on_pose(pose_at(1.0, 1.0, 1.5707963, k, now), now + 1'000'000);
    const TickOutput o = loop.tick(now + 2'000'000);
    if (o.command) v = o.command->v;
  }
  EXPECT_GT(v, 0.0) << loop.state_text();
  // Its poses stop before the goal: the loop stops commanding and warns, once.
  const TickOutput lost = loop.tick(now + 200'000'000);
  ASSERT_EQ(lost.warnings.size(), 1U);
  EXPECT_NE(lost.warnings.front().find("not commanding"), std::string::npos);
  EXPECT_EQ(loop.status("/tracker", now).status.at(0).level, msg::DiagnosticStatus::kWarn);
}

TEST(TrackerLoop, RefusesATubeTheRobotIsNotInAndAMalformedOne) {
  TrackerLoop loop(settings(), scenario());
  loop.on_tube(tube_message(corridor(1.0), 1));
  msg::StateEnclosure pose;
  pose.header.stamp = node::time_from_ns(kEpoch);
  pose.seq = 1;
  pose.box = {{0.98, 1.02}, {1.48, 1.52}, {1.56, 1.58}};
  loop.on_pose(pose, kEpoch);
  const std::string far = loop.on_tube(tube_message(corridor(5.0), 2));
  EXPECT_NE(far.find("refused"), std::string::npos) << far;
  EXPECT_NE(far.find("not inside"), std::string::npos) << far;
  msg::Tube bad = tube_message(corridor(1.0), 3);
  bad.boxes[4].state.x = {2.0, 1.0};  // empty interval
  const std::string malformed = loop.on_tube(bad);
  EXPECT_NE(malformed.find("tube box 4"), std::string::npos) << malformed;
  EXPECT_EQ(loop.counters().tubes_refused, 2U);
  const std::string near = loop.on_tube(tube_message(corridor(1.05), 4));
  EXPECT_NE(near.find("switched"), std::string::npos) << near;
  EXPECT_TRUE(loop.tick(kEpoch + 1'000'000).command.has_value());
}

// A tracker respawned in the middle of a run: the robot is far along the tube, beyond the
// locator's window from the first box; the first pose is searched for in the whole tube.
TEST(TrackerLoop, ATrackerStartedMidRunLocatesTheRobotAlongTheWholeTube) {
  plant::PolylineTubeSpec spec;
  spec.waypoints = {{1.0, 1.0}, {1.0, 9.0}};
  TrackerLoop loop(settings(), scenario());
  const msg::Tube tube = tube_message(spec, 5);
  ASSERT_GT(tube.boxes.size(), 40U);  // far beyond the locator's window of 16 boxes
  loop.on_tube(tube);
  loop.on_pose(pose_at(1.0, 7.0, 1.5707963, 1, kEpoch), kEpoch);
  const TickOutput out = loop.tick(kEpoch + 1'000'000);
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  ASSERT_TRUE(out.command.has_value()) << loop.state_text();
  EXPECT_GT(out.command->target_box, 20U);
}

// Poses stop: the missed deadline is said once per silence, and again after poses came back.
TEST(TrackerLoop, SaysAMissedPoseDeadlineOncePerSilence) {
  TrackerLoop loop(settings(), scenario());
  loop.on_pose_deadline_missed();  // before any pose: no stream has fallen silent
  loop.on_tube(tube_message(corridor(1.0), 1));
  EXPECT_TRUE(loop.tick(kEpoch).warnings.empty());
  loop.on_pose(pose_at(1.0, 1.5, 1.5707963, 1, kEpoch), kEpoch);
  EXPECT_TRUE(loop.tick(kEpoch + 1'000'000).warnings.empty());
  loop.on_pose_deadline_missed();
  loop.on_pose_deadline_missed();
  const TickOutput first = loop.tick(kEpoch + 50'000'000);
  ASSERT_EQ(first.warnings.size(), 1U);
  EXPECT_NE(first.warnings.front().find("pose deadline missed"), std::string::npos);
  EXPECT_NE(first.warnings.front().find("3 misses"), std::string::npos) << first.warnings.front();
  EXPECT_TRUE(loop.tick(kEpoch + 60'000'000).warnings.empty());
  loop.on_pose(pose_at(1.0, 1.5, 1.5707963, 2, kEpoch + 60'000'000), kEpoch + 61'000'000);
  EXPECT_TRUE(loop.tick(kEpoch + 62'000'000).warnings.empty());
  loop.on_pose_deadline_missed();
  EXPECT_EQ(loop.tick(kEpoch + 110'000'000).warnings.size(), 1U);
  EXPECT_EQ(loop.counters().pose_deadline_misses, 4U);
}

// The node runs a pose's cycle in the pose callback, at the pose's arrival, rather than at the
// run loop's next tick (tracker_node.hpp): the command must not depend on which of the two runs
// it. Two loops get the same poses; one ticks at each arrival, the other 0.9 ms later, and each
// command is the same but for its header stamp (the time it was made). The markers of a cycle
// come once, after it, built on demand.
TEST(TrackerLoop, ACommandMadeAtThePosesArrivalIsTheOneTheLoopWouldMakeLater) {
  TrackerLoop at_arrival(settings(), scenario());
  TrackerLoop later(settings(), scenario());
  at_arrival.on_tube(tube_message(corridor(1.0), 3));
  later.on_tube(tube_message(corridor(1.0), 3));
  EXPECT_FALSE(at_arrival.take_markers().has_value());  // no cycle yet
  plant::DubinsPlant p(Eigen::Vector3d(1.0, 1.0, 1.5707963),
                       plant::DisturbanceSource({0.02, 0.02}, plant::DisturbanceMode::kUniform, 5));
  plant::PoseSensor sensor({0.02, 0.02, 0.01}, 6);
  std::int64_t now = kEpoch;
  int compared = 0;
  for (std::uint64_t seq = 1; seq <= 60; ++seq, now += kPeriod) {
    p.advance_to(seconds(now));
    const StateBox b = sensor.measure(p.state());
    msg::StateEnclosure pose;
    pose.header.stamp = node::time_from_ns(now);
    pose.seq = seq;
    pose.box = {wire(b(0)), wire(b(1)), wire(b(2))};
    const std::int64_t arrival = now + 300'000;
    at_arrival.on_pose(pose, arrival);
    later.on_pose(pose, arrival);
    ASSERT_TRUE(at_arrival.pose_in_time(arrival));
    EXPECT_FALSE(at_arrival.pose_in_time(now + kPeriod - 1'000'000));  // min_lead_s 2 ms
    const TickOutput a = at_arrival.tick(arrival);
    const TickOutput l = later.tick(arrival + 900'000);
    EXPECT_FALSE(at_arrival.tick(arrival + 900'000).command.has_value());  // one per pose
    ASSERT_EQ(a.command.has_value(), l.command.has_value()) << seq;
    const std::optional<msg::MarkerArray> m = at_arrival.take_markers();
    ASSERT_TRUE(m.has_value()) << seq;
    EXPECT_EQ(m->markers.front().action, msg::Marker::kDeleteall);
    EXPECT_EQ(node::to_ns(m->markers.front().header.stamp), arrival);
    EXPECT_FALSE(at_arrival.take_markers().has_value());  // taken
    if (!a.command) continue;
    msg::Command c = *l.command;
    EXPECT_EQ(node::to_ns(a.command->header.stamp), arrival);
    EXPECT_EQ(node::to_ns(c.header.stamp), arrival + 900'000);
    EXPECT_EQ(node::to_ns(c.start), now + kPeriod);  // both in time
    c.header.stamp = a.command->header.stamp;
    EXPECT_EQ(*a.command, c) << "pose " << seq;
    ++compared;
    p.submit({c.v, c.u, seconds(node::to_ns(c.start)),
              static_cast<double>(node::to_ns(c.horizon)) * 1e-9});
  }
  EXPECT_GT(compared, 50);
  EXPECT_EQ(at_arrival.counters().commands, later.counters().commands);
}

}  // namespace
}  // namespace vtt::tracker_node
