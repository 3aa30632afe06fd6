// PlantController with explicit times: the true state under commands against the closed-form
// flow, the brake, the safe stop at once on silence, the refusal after a cancelled window, the
// pose enclosure, and the goal.
#include "plant/plant_controller.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "command_helpers.hpp"
#include "core/interval/box.hpp"
#include "core/model/dubins_car.hpp"

namespace vtt::plant_node {
namespace {

using testing::kEpoch;
using testing::kMs;
using testing::make_command;

ControllerSettings settings(plant::DisturbanceMode mode = plant::DisturbanceMode::kNone) {
  ControllerSettings s;
  s.gate.controls = {0.2, 1.0, -1.0, 1.0};
  s.disturbance = {0.02, 0.02};
  s.disturbance_mode = mode;
  s.sensor = {0.02, 0.02, 0.01};
  s.goal = StateBox(Interval(8, 9.5), Interval(0.5, 2.5), Interval::entire());
  s.x0 = Eigen::Vector3d(1.0, 1.0, 1.57);
  return s;
}

double distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); }

/// Ready for commands, as the process is after its first tick: a tube (the wide one, so that the
/// tube rules refuse nothing here; tube_check_test.cpp tests them) and a first pose measured.
/// The events of this set-up are dropped.
void make_ready(PlantController& p) {
  p.on_tube(testing::wide_tube(), kEpoch);
  p.measure();
  p.take_events();
}

TEST(PlantController, HoldsItsPoseUntilACommandArrives) {
  PlantController p(settings(plant::DisturbanceMode::kUniform), kEpoch);
  p.advance(kEpoch + 3000 * kMs);
  EXPECT_EQ(p.true_state(), settings().x0);
  EXPECT_EQ(p.state_text(), "waiting for commands");
}

TEST(PlantController, FollowsTheClosedFormFlowInsideTheWindowThenBrakes) {
  PlantController p(settings(), kEpoch);
  make_ready(p);
  const std::int64_t start = kEpoch + 100 * kMs;
  ASSERT_TRUE(p.on_command(make_command(1, 0.8, 0.5, start, 100 * kMs, kEpoch), kEpoch).accepted());
  p.advance(start);
  EXPECT_EQ(p.true_state(), settings().x0);  // not before its start
  p.advance(start + 60 * kMs);
  EXPECT_TRUE(p.commanded());
  const Eigen::Vector3d x0 = settings().x0;
  EXPECT_LT(distance(p.true_state(), DubinsCar::flow<double>(x0, 0.8, 0.5, 0.06)), 1e-12);
  p.advance(start + 400 * kMs);
  EXPECT_FALSE(p.commanded());
  EXPECT_LT(distance(p.true_state(), DubinsCar::flow<double>(x0, 0.8, 0.5, 0.1)), 1e-12);
  EXPECT_EQ(p.counters().safe_stops, 1u);  // expired with no successor
  const auto events = p.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_FALSE(events[0].warning);
  EXPECT_TRUE(events[1].warning);
  EXPECT_NE(events[1].text.find("safe stop"), std::string::npos) << events[1].text;
}

TEST(PlantController, DisturbedMotionStaysWithinTheBoundsOfTheDisturbance) {
  // |d| <= 0.02 on the speed: after 1 s at 0.5 m/s straight ahead the distance travelled is in
  // [0.49, 0.51] and, with |e| <= 0.02 rad/s, the heading within 0.02 rad of its start.
  PlantController p(settings(plant::DisturbanceMode::kUniform), kEpoch);
  make_ready(p);
  for (int k = 0; k < 10; ++k) {
    // Each arrives 10 ms before it starts, while its predecessor still runs: no gap.
    const std::int64_t start = kEpoch + std::int64_t{k} * 100 * kMs;
    const std::int64_t now = k == 0 ? start : start - 10 * kMs;
    ASSERT_TRUE(p.on_command(make_command(k + 1, 0.5, 0.0, start, 100 * kMs, now), now).accepted());
  }
  p.advance(kEpoch + 1000 * kMs);
  const Eigen::Vector3d x = p.true_state();
  const double travelled = std::hypot(x[0] - 1.0, x[1] - 1.0);
  EXPECT_GE(travelled, 0.49);
  EXPECT_LE(travelled, 0.51);
  EXPECT_LE(std::abs(x[2] - 1.57), 0.02);
  EXPECT_GT(std::abs(travelled - 0.5), 0.0);  // the disturbance did act
  EXPECT_EQ(p.counters().safe_stops, 1u);
}

TEST(PlantController, BrakesAtOnceOnSilenceAndRefusesTheCancelledWindow) {
  PlantController p(settings(), kEpoch);
  make_ready(p);
  ASSERT_TRUE(
      p.on_command(make_command(1, 0.8, 0.0, kEpoch, 100 * kMs, kEpoch), kEpoch).accepted());
  ASSERT_TRUE(p.on_command(make_command(2, 0.8, 0.0, kEpoch + 20 * kMs, 100 * kMs, kEpoch + kMs),
                           kEpoch + kMs)
                  .accepted());
  p.on_silence(Silence::kDeadlineMissed, kEpoch + 50 * kMs);
  const Eigen::Vector3d held = p.true_state();
  EXPECT_LT(distance(held, DubinsCar::flow<double>(settings().x0, 0.8, 0.0, 0.05)), 1e-9);
  EXPECT_EQ(p.counters().deadline_misses, 1u);
  EXPECT_EQ(p.counters().safe_stops, 1u);
  EXPECT_NE(p.state_text().find("deadline missed"), std::string::npos) << p.state_text();
  // The cancelled window of seq 2 ended at 120 ms: a command starting before it is refused
  // (say, one computed before a stall), one starting at or after it is accepted.
  EXPECT_EQ(p.on_command(make_command(3, 0.8, 0, kEpoch + 100 * kMs, 100 * kMs, kEpoch + 90 * kMs),
                         kEpoch + 90 * kMs)
                .refusal,
            Refusal::kCancelled);
  p.advance(kEpoch + 500 * kMs);
  EXPECT_LT(distance(p.true_state(), held), 1e-12);  // stopped at once, not at 120 ms
  EXPECT_TRUE(
      p.on_command(make_command(4, 0.8, 0, kEpoch + 600 * kMs, 100 * kMs, kEpoch + 550 * kMs),
                   kEpoch + 550 * kMs)
          .accepted());
  p.advance(kEpoch + 650 * kMs);
  EXPECT_EQ(p.counters().resumes, 1u);
  EXPECT_EQ(p.state_text(), "moving");
}

TEST(PlantController, SilenceAfterTheStopCommandIsNotAFault) {
  PlantController p(settings(), kEpoch);
  make_ready(p);
  ASSERT_TRUE(
      p.on_command(make_command(1, 0.8, 0.0, kEpoch, 100 * kMs, kEpoch), kEpoch).accepted());
  ASSERT_TRUE(p.on_command(make_command(2, 0.0, 0.0, kEpoch + 20 * kMs, 40 * kMs, kEpoch + kMs),
                           kEpoch + kMs)
                  .accepted());
  p.on_silence(Silence::kDeadlineMissed, kEpoch + 51 * kMs);  // during the stop command
  p.on_silence(Silence::kTrackerGone, kEpoch + 200 * kMs);
  EXPECT_EQ(p.counters().deadline_misses, 0u);
  EXPECT_EQ(p.counters().tracker_lost, 0u);
  EXPECT_EQ(p.counters().idle_silences, 2u);
  EXPECT_EQ(p.counters().safe_stops, 0u);
}

TEST(PlantController, CountsRefusalsByReason) {
  PlantController p(settings(), kEpoch);
  make_ready(p);
  const std::int64_t now = kEpoch + 1000 * kMs;
  p.on_command(make_command(1, 0.5, 0, now - 10 * kMs, 100 * kMs, now), now);   // late
  p.on_command(make_command(2, 0.5, 0, now - 200 * kMs, 100 * kMs, now), now);  // expired
  p.on_command(make_command(3, 5.0, 0, now + 10 * kMs, 100 * kMs, now), now);   // out of bounds
  p.on_malformed_command("v: nan is not a finite number");
  p.on_malformed_command("enclosure: 0 elements, expected 1 to 100000");
  const PlantCounters& c = p.counters();
  EXPECT_EQ(c.received, 5u);
  EXPECT_EQ(c.accepted, 0u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kLate)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kExpired)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kOutOfBounds)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kNonFinite)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kMalformed)], 1u);
  EXPECT_EQ(c.refused_total(), 5u);
  p.advance(now + 1000 * kMs);
  EXPECT_EQ(p.true_state(), settings().x0);  // nothing was applied
}

TEST(PlantController, ACommandBeforeTheTubeWaitsForItUntilItsStart) {
  PlantController p(settings(), kEpoch);
  p.measure();
  // Two commands before any tube: the older one is refused, the newer one waits.
  EXPECT_EQ(
      p.on_command(make_command(1, 0.5, 0, kEpoch + 20 * kMs, 100 * kMs, kEpoch), kEpoch).refusal,
      Refusal::kNoTube);
  EXPECT_EQ(p.on_command(make_command(2, 0.5, 0, kEpoch + 30 * kMs, 100 * kMs, kEpoch + kMs),
                         kEpoch + kMs)
                .refusal,
            Refusal::kNoTube);
  EXPECT_EQ(p.counters().refused[static_cast<int>(Refusal::kNoTube)], 1u);
  EXPECT_EQ(p.counters().accepted, 0u);
  // The tube arrives before the newer one's start: it is judged by every rule, and applied.
  p.on_tube(testing::wide_tube(), kEpoch + 10 * kMs);
  EXPECT_EQ(p.counters().accepted, 1u);
  EXPECT_EQ(p.counters().refused_total(), 1u);
  p.advance(kEpoch + 60 * kMs);
  EXPECT_TRUE(p.commanded());
  EXPECT_GT(distance(p.true_state(), settings().x0), 0.01);

  // Without a tube until after its start, the waiting command is refused at its start.
  PlantController q(settings(), kEpoch);
  q.measure();
  q.on_command(make_command(1, 0.5, 0, kEpoch + 20 * kMs, 100 * kMs, kEpoch), kEpoch);
  q.advance(kEpoch + 19 * kMs);
  EXPECT_EQ(q.counters().refused_total(), 0u);
  q.advance(kEpoch + 21 * kMs);
  EXPECT_EQ(q.counters().refused[static_cast<int>(Refusal::kNoTube)], 1u);
  EXPECT_NE(q.last_refusal().find("no tube received before its start"), std::string::npos);
  q.on_tube(testing::wide_tube(), kEpoch + 30 * kMs);
  q.advance(kEpoch + 200 * kMs);
  EXPECT_EQ(q.true_state(), settings().x0);
  EXPECT_EQ(q.counters().accepted, 0u);
}

TEST(PlantController, PoseEnclosureContainsTheTruthButIsNotCentredOnIt) {
  PlantController p(settings(plant::DisturbanceMode::kUniform), kEpoch);
  double largest_offset = 0.0;
  for (int k = 0; k < 200; ++k) {
    const StateBox e = p.measure();
    ASSERT_TRUE(contains(e, p.true_state()));
    EXPECT_NEAR(e(0).width(), 0.04, 1e-12);
    largest_offset = std::max(largest_offset, std::abs(mid(e)[0] - p.true_state()[0]));
  }
  EXPECT_GT(largest_offset, 0.01);
}

TEST(PlantController, ReachesTheGoalOnlyWhenBrakedInsideIt) {
  // The start (1, 1) is not in the goal (its pose enclosure reaches below y = 1.005); 0.1 s at
  // 0.5 m/s straight up (no disturbance) brings the whole enclosure (half-width 0.02) inside.
  ControllerSettings s = settings();
  s.goal = StateBox(Interval(0, 2), Interval(1.005, 3), Interval::entire());
  PlantController p(s, kEpoch);
  make_ready(p);
  ASSERT_FALSE(p.goal_reached());
  ASSERT_TRUE(p.on_command(make_command(1, 0.5, 0, kEpoch, 100 * kMs, kEpoch), kEpoch).accepted());
  p.advance(kEpoch + 50 * kMs);
  p.measure();
  EXPECT_FALSE(p.goal_reached());  // inside, but moving
  p.advance(kEpoch + 150 * kMs);
  p.measure();
  EXPECT_TRUE(p.goal_reached());
  EXPECT_EQ(p.state_text(), "goal reached");
  EXPECT_EQ(p.on_command(make_command(2, 0.5, 0, kEpoch + 200 * kMs, 100 * kMs, kEpoch + 150 * kMs),
                         kEpoch + 150 * kMs)
                .refusal,
            Refusal::kFinished);
}

}  // namespace
}  // namespace vtt::plant_node

namespace vtt::plant_node {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// after_goal: wait. At the goal the plant refuses commands (the run to that goal is over); the
// next tube it adopts brings its goal, and the robot moves again towards it.
TEST(PlantController, GoalFromTubeTakesTheNextTubesGoalAfterArriving) {
  ControllerSettings s = settings();
  s.goal_from_tube = true;
  PlantController p(s, kEpoch);
  msg::Tube first = testing::wide_tube(1);
  first.goal = {{0, 2}, {1.005, 3}, {-kInf, kInf}};
  p.on_tube(first, kEpoch);
  p.measure();
  p.take_events();
  EXPECT_EQ(p.settings().goal(1).lower(), 1.005);  // the tube's goal, not the scenario's
  ASSERT_TRUE(p.on_command(make_command(1, 0.5, 0, kEpoch, 100 * kMs, kEpoch), kEpoch).accepted());
  p.advance(kEpoch + 150 * kMs);
  p.measure();
  ASSERT_TRUE(p.goal_reached());
  p.on_tube(first, kEpoch + 160 * kMs);  // the same plan again: nothing changes
  EXPECT_TRUE(p.goal_reached());
  msg::Tube second = testing::wide_tube(2);
  second.goal = {{5, 6}, {5, 6}, {-kInf, kInf}};
  p.on_tube(second, kEpoch + 170 * kMs);
  EXPECT_FALSE(p.goal_reached());
  EXPECT_EQ(p.settings().goal(0).lower(), 5.0);
  EXPECT_EQ(p.state_text(), "waiting for commands");
  EXPECT_TRUE(
      p.on_command(make_command(2, 0.5, 0, kEpoch + 200 * kMs, 100 * kMs, kEpoch + 170 * kMs),
                   kEpoch + 170 * kMs)
          .accepted());
}

TEST(PlantController, WithoutGoalFromTubeTheScenariosGoalStays) {
  PlantController p(settings(), kEpoch);
  msg::Tube t = testing::wide_tube(1);
  t.goal = {{5, 6}, {5, 6}, {-kInf, kInf}};
  p.on_tube(t, kEpoch);
  EXPECT_EQ(p.settings().goal(0).lower(), 8.0);
}

}  // namespace
}  // namespace vtt::plant_node
