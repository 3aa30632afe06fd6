// The one model of a stop (core/model/stop_model.hpp), as the simulated plant and the tracker's
// proof both use it: under a stop command, and after a brake, the robot holds its pose exactly
// whatever the disturbance; the validated enclosure of a stop holds every simulated truth.
#include "core/model/stop_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "core/plant/dubins_plant.hpp"
#include "core/tracking/command_validator.hpp"

namespace vtt::plant {
namespace {

DisturbanceSource worst_turn(std::uint64_t seed) {
  // Always at the bounds, switching every 5 ms: the most a turn-rate error could turn a car.
  return DisturbanceSource(ActuationDisturbance{0.02, 0.02}, DisturbanceMode::kBangBang, seed,
                           0.005);
}

TEST(StopModel, TheStopCommandIsExactlyZeroSpeedAndTurnRate) {
  EXPECT_TRUE(is_stop_command(0.0, 0.0));
  EXPECT_TRUE(is_stop_command(-0.0, 0.0));
  EXPECT_FALSE(is_stop_command(0.0, 0.3));  // turning in place moves the heading
  EXPECT_FALSE(is_stop_command(1e-300, 0.0));
  EXPECT_TRUE(holds_pose(Interval(0.0), Interval(0.0)));
  EXPECT_FALSE(holds_pose(Interval(0.0, 0.5), Interval(0.0)));  // may move
  EXPECT_FALSE(holds_pose(Interval(0.0), Interval(-0.1, 0.1)));
}

TEST(StopModel, UnderAStopCommandThePlantHoldsItsPoseExactly) {
  // Before the contract the plant applied u = 0 + e under a stop and turned by up to 0.02 rad/s
  // while the tracker's prefix copied the pose box forward (issue 13, hole 1).
  const Eigen::Vector3d x0(1.0, 2.0, 0.3);
  DubinsPlant plant(x0, worst_turn(7));
  ASSERT_TRUE(plant.submit({0.5, 0.2, 0.0, 0.1}));  // moving first
  ASSERT_TRUE(plant.submit({0.0, 0.0, 0.1, 2.0}));  // then a long stop
  plant.advance_to(0.1);
  const Eigen::Vector3d at_stop = plant.state();
  EXPECT_NE(at_stop, x0);
  std::vector<Eigen::Vector3d> seen;
  plant.advance_to(
      2.1, [&](double, const Eigen::Vector3d& x) { seen.push_back(x); }, 0.01);
  ASSERT_GT(seen.size(), 100U);
  for (const Eigen::Vector3d& x : seen) EXPECT_EQ(x, at_stop);
  plant.advance_to(5.0);  // braked after the stop's horizon too
  EXPECT_EQ(plant.state(), at_stop);
}

TEST(StopModel, BrakeDropsTheCommandInForceAndEveryScheduledOne) {
  DubinsPlant plant(Eigen::Vector3d(0.0, 0.0, 0.0), worst_turn(3));
  ASSERT_TRUE(plant.submit({0.8, 0.5, 0.0, 1.0}));
  ASSERT_TRUE(plant.submit({0.8, -0.5, 1.0, 1.0}));
  plant.advance_to(0.3);
  const Eigen::Vector3d at_brake = plant.state();
  plant.brake();
  EXPECT_FALSE(plant.command_in_force().has_value());
  plant.advance_to(3.0);
  EXPECT_EQ(plant.state(), at_brake);
  // A command submitted after the brake runs as usual.
  ASSERT_TRUE(plant.submit({0.5, 0.0, 3.0, 0.2}));
  plant.advance_to(3.2);
  EXPECT_NE(plant.state(), at_brake);
}

TEST(StopModel, TheValidatedStopHoldsEverySimulatedStopFromTheCornersOfTheBox) {
  // The proof of a stop (the tracker's safe stop, or a prefix under stop commands) and the
  // simulated plant agree: from every corner of the box, under the worst turn-rate disturbance,
  // the truth at every instant of the stop is inside the validated enclosure.
  tracking::ValidatorSettings vs;
  tracking::CommandValidator validator(vs);
  StateBox start;
  start << Interval(1.0, 1.1), Interval(2.0, 2.1), Interval(0.3, 0.35);
  TubeBox all;
  all.state << Interval(-100, 100), Interval(-100, 100), Interval(-100, 100);
  all.time = Interval(0.0, 100.0);
  const std::array<TubeBox, 1> window = {all};
  tracking::SegmentCheck check;
  const auto stop = tracking::Segment::command(Interval(0.0), Interval(0.0), Interval(1.0));
  EXPECT_TRUE(stop.braked);
  validator.check(start, stop, window, check);
  ASSERT_TRUE(check.ok) << check.reason;
  int escapes = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d x0((corner & 1) ? start(0).upper() : start(0).lower(),
                             (corner & 2) ? start(1).upper() : start(1).lower(),
                             (corner & 4) ? start(2).upper() : start(2).lower());
    DubinsPlant plant(x0, worst_turn(static_cast<std::uint64_t>(corner) + 11));
    ASSERT_TRUE(plant.submit({0.0, 0.0, 0.0, 1.0}));
    plant.advance_to(
        1.0,
        [&](double t, const Eigen::Vector3d& x) {
          for (const tracking::TimedStateBox& b : check.steps) {
            if (!b.time.contains(t)) continue;
            for (int i = 0; i < 3; ++i) escapes += b.box(i).contains(x[i]) ? 0 : 1;
          }
        },
        0.001);
    for (int i = 0; i < 3; ++i) escapes += check.end(i).contains(plant.state()[i]) ? 0 : 1;
  }
  EXPECT_EQ(escapes, 0);
}

}  // namespace
}  // namespace vtt::plant
