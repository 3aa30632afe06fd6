// Negative tests: a bad command is caught by the validated check, the fallback chain ends in a
// safe stop inside the tube, and a plant outside its declared model is detected.
#include <gtest/gtest.h>

#include <span>

#include "closed_loop_cases.hpp"
#include "core/interval/duration.hpp"
#include "core/plant/polyline_tube.hpp"
#include "core/tracking/command_validator.hpp"
#include "core/tracking/tracker.hpp"

namespace vtt::plant {
namespace {

PolylineTubeSpec corridor() {
  PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 4.0}};
  return s;
}

StateBox pose_box(double x, double y, double th) {
  StateBox b;
  b << Interval(x - 0.02, x + 0.02), Interval(y - 0.02, y + 0.02), Interval(th - 0.01, th + 0.01);
  return b;
}

TEST(NegativeValidation, ACommandIntoTheWallIsRejectedAndAShortOneAccepted) {
  const Tube tube = make_polyline_tube(corridor());  // x in [0.7, 1.3]
  tracking::CommandValidator v(tracking::ValidatorSettings{});
  tracking::SegmentCheck check;
  const StateBox start = pose_box(1.2, 2.0, 1.5707963);  // 10 cm from the right wall, heading north
  const auto into_wall = tracking::Segment::command(Interval(0.5), Interval(-1.0), Interval(1.0));
  v.check(start, into_wall, tube.boxes, check);
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.reason.find("leaves the tube"), std::string::npos) << check.reason;
  // The same control for 40 ms cannot reach the wall: the check is not a blanket refusal.
  v.check(start, tracking::Segment::command(Interval(0.5), Interval(-1.0), Interval(0.04)),
          tube.boxes, check);
  EXPECT_TRUE(check.ok) << check.reason;
  // Sound against the closed-form flow: the end box holds the corners' end states.
  const Eigen::Vector3d x0(1.2, 2.0, 1.5707963);
  for (double d : {-0.02, 0.02}) {
    for (double e : {-0.02, 0.02}) {
      const Eigen::Vector3d x = DubinsCar::flow<double>(x0, 0.5 * (1 + d), -1.0 + e, 0.04);
      EXPECT_TRUE(contains(check.end, x));
    }
  }
}

TEST(NegativeValidation, DeadEndTubeEndsInAValidatedStopInsideTheTube) {
  // The goal lies beyond the end of the tube: every command that would leave the tube is
  // rejected, the chain falls back to a stop, and the robot never leaves the tube.
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  StateBox goal;
  goal << Interval(0.8, 1.2), Interval(5.0, 5.5), Interval::entire();
  ClosedLoopSettings cs;
  cs.mode = DisturbanceMode::kAdversarial;
  cs.max_time_s = 25.0;
  const Eigen::Vector3d x0(1.0, 1.0, 1.5707963);
  const ClosedLoopResult r = run_closed_loop({}, tube, goal, x0, cs);
  EXPECT_FALSE(r.arrived);
  EXPECT_EQ(r.exits, 0U) << summary(r);
  EXPECT_GT(r.counters.validation_failures[0], 0U) << summary(r);
  EXPECT_GT(r.counters.commands_by_level[3], 0U) << summary(r);  // safe stops
  EXPECT_GT(r.final_state[1], 3.5);  // it drove to the end of the tube before stopping
  std::size_t hint = tube.boxes.size() - 1;
  EXPECT_GT(tube_margin(tube, r.final_state, tracking::CoverDims::kPose, hint), 0.0);
}

TEST(NegativeValidation, DisturbanceBeyondTheDeclaredBoundsIsDetected) {
  // The plant's turn-rate disturbance is 25 times the declared bound, adversarial: the pose soon
  // contradicts a validated enclosure, the tracker says so, stops and halts.
  const PolylineTubeSpec spec = corridor();
  const Tube tube = make_polyline_tube(spec);
  ClosedLoopSettings cs;
  cs.mode = DisturbanceMode::kAdversarial;
  cs.disturbance = {0.3, 0.5};
  cs.max_time_s = 15.0;
  const Eigen::Vector3d x0(1.0, 1.0, 1.5707963);
  const ClosedLoopResult r = run_closed_loop({}, tube, goal_at_end(spec, 0.25), x0, cs);
  EXPECT_GT(r.counters.model_violations, 0U) << summary(r);
  EXPECT_FALSE(r.arrived);
  std::printf("beyond bounds: %s\n", summary(r).c_str());
}

TEST(TrackerCommand, EnclosureCoversExactlyItsWindowRelativeToTheStart) {
  // The wire contract (vtt_msgs/Command, the plant's gate): step times relative to the start,
  // consecutive, from exactly 0 to the horizon (the first double at or after its exact ns).
  tracking::Tracker t({}, make_polyline_tube(corridor()), goal_at_end(corridor(), 0.25));
  const tracking::CycleReport r =
      t.cycle(pose_box(1.0, 1.5, 1.5707963), 1'234'560'000'000, 1'234'580'000'000);
  ASSERT_TRUE(r.command.has_value()) << r.reason;
  const auto& e = r.command->enclosure;
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e.front().time.lower(), 0.0);
  EXPECT_EQ(e.back().time.upper(), seconds_of_ns(r.command->horizon_ns).upper());
  EXPECT_GE(e.back().time.upper() * 1e9, static_cast<double>(r.command->horizon_ns));
  for (std::size_t k = 1; k < e.size(); ++k) EXPECT_EQ(e[k].time.lower(), e[k - 1].time.upper());
}

TEST(NegativeValidation, TrackerRefusesATubeTheRobotIsNotIn) {
  const Tube tube = make_polyline_tube(corridor());
  tracking::Tracker t({}, tube, goal_at_end(corridor(), 0.25));
  PolylineTubeSpec other = corridor();
  other.waypoints = {{5.0, 1.0}, {5.0, 4.0}};
  const auto refusal = t.replace_tube(make_polyline_tube(other), goal_at_end(other, 0.25),
                                      pose_box(1.0, 1.0, 1.5707963));
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("not inside"), std::string::npos);
  EXPECT_FALSE(t.replace_tube(tube, goal_at_end(corridor(), 0.25), pose_box(1.0, 2.0, 1.5707963))
                   .has_value());
}

}  // namespace
}  // namespace vtt::plant
