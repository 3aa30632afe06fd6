// Edge validation: every kind of malformed vtt message is rejected with a message naming the
// field and the offending value; well-formed ones pass.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dds/messages/limits.hpp"
#include "dds/messages/traits.hpp"
#include "sample_messages.hpp"

namespace vtt::msg {
namespace {

using ::testing::HasSubstr;
namespace t = test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string problem(const auto& m) { return validate(m).value_or("<accepted>"); }

TEST(Validate, AcceptsWellFormedMessages) {
  EXPECT_EQ(validate(t::tube(5)), std::nullopt);
  EXPECT_EQ(validate(t::state_enclosure()), std::nullopt);
  EXPECT_EQ(validate(t::command(4)), std::nullopt);
  EXPECT_EQ(validate(t::state_stamped()), std::nullopt);
  EXPECT_EQ(validate(t::marker_array()), std::nullopt);  // no semantic constraints
}

TEST(Validate, TubeNamesInvertedIntervalWithValues) {
  Tube m = t::tube(15);
  m.boxes[12].state.x = {3, 2};
  EXPECT_EQ(problem(m), "boxes[12].state.x: lower 3 > upper 2");
}

TEST(Validate, TubeRejectsNaNAndInfinity) {
  Tube m = t::tube(3);
  m.boxes[1].flat.dz2.upper = kNaN;
  EXPECT_THAT(problem(m), HasSubstr("boxes[1].flat.dz2: NaN bound"));
  m = t::tube(3);
  m.obstacles[1].y.lower = -kInf;
  EXPECT_THAT(problem(m), HasSubstr("obstacles[1].y: infinite bound [-inf"));
  m = t::tube(3);
  m.initial.theta.upper = kInf;
  EXPECT_THAT(problem(m), HasSubstr("initial.theta: infinite bound"));
  m = t::tube(3);
  m.goal.x.upper = kInf;  // only the goal heading may be unbounded
  EXPECT_THAT(problem(m), HasSubstr("goal.x: infinite bound"));
  m = t::tube(3);
  m.goal.theta.lower = kNaN;
  EXPECT_THAT(problem(m), HasSubstr("goal.theta: NaN bound"));
}

TEST(Validate, TubeAcceptsAnyGoalHeading) {
  Tube m = t::tube(3);
  m.goal.theta = {-kInf, kInf};
  EXPECT_EQ(validate(m), std::nullopt);
}

TEST(Validate, TubeSizes) {
  EXPECT_THAT(problem(t::tube(0)), HasSubstr("boxes: 0 elements, expected 1 to 200000"));
  Tube m = t::tube(1);
  m.boxes.resize(kMaxTubeBoxes, m.boxes[0]);
  EXPECT_EQ(validate(m), std::nullopt);  // the largest allowed (well-formed copies)
  m.boxes.resize(kMaxTubeBoxes + 1, m.boxes[0]);
  EXPECT_THAT(problem(m), HasSubstr("boxes: 200001 elements, expected 1 to 200000"));
  m.boxes.resize(1'000'000, m.boxes[0]);  // the rogue test's huge tube
  EXPECT_THAT(problem(m), HasSubstr("boxes: 1000000 elements"));
  m = t::tube(1);
  m.obstacles.resize(kMaxTubeObstacles + 1, m.obstacles[0]);
  EXPECT_THAT(problem(m), HasSubstr("obstacles: 100001 elements"));
}

TEST(Validate, TubeBoxesMustChainInTime) {
  Tube m = t::tube(4);
  m.boxes[2].time = {m.boxes[1].time.upper + 0.01, m.boxes[1].time.upper + 1};  // a gap
  EXPECT_THAT(problem(m), HasSubstr("boxes[2].time"));
  EXPECT_THAT(problem(m), HasSubstr("without a gap"));
  m = t::tube(4);
  m.boxes[3].time = {m.boxes[2].time.lower - 0.1, m.boxes[2].time.upper};  // goes back in time
  EXPECT_THAT(problem(m), HasSubstr("boxes[3].time"));
}

TEST(Validate, TimeNanosecondsMustBeNormalised) {
  Tube m = t::tube(1);
  m.header.stamp.nanosec = 1'000'000'000U;
  EXPECT_EQ(problem(m), "header.stamp.nanosec: 1000000000 is not below 10^9");
  Command c = t::command(2);
  c.start.nanosec = 2'000'000'000U;
  EXPECT_THAT(problem(c), HasSubstr("start.nanosec: 2000000000"));
}

// Found by tests/fuzz (the messages target): Fast DDS decodes a frame_id with NULs, which other
// readers would cut short and no writer can send again.
TEST(Validate, FrameIdMustNotHoldANul) {
  StateEnclosure m = t::state_enclosure();
  m.header.frame_id = std::string("map\0odom", 8);
  EXPECT_EQ(problem(m), "header.frame_id: NUL character at 3 of 8");
  Tube tube = t::tube(1);
  tube.header.frame_id = std::string(4, '\0');
  EXPECT_THAT(problem(tube), HasSubstr("header.frame_id: NUL character at 0"));
  Command c = t::command(2);
  c.header.frame_id.push_back('\0');
  EXPECT_THAT(problem(c), HasSubstr("header.frame_id"));
  StateStamped s = t::state_stamped();
  s.header.frame_id = std::string(1, '\0');
  EXPECT_THAT(problem(s), HasSubstr("header.frame_id"));
}

TEST(Validate, StateEnclosure) {
  StateEnclosure m = t::state_enclosure();
  m.box.theta = {0.5, 0.4};
  EXPECT_EQ(problem(m), "box.theta: lower 0.5 > upper 0.40000000000000002");
  m = t::state_enclosure();
  m.box.y.lower = kNaN;
  EXPECT_THAT(problem(m), HasSubstr("box.y: NaN bound [nan"));
}

TEST(Validate, CommandControlsMustBeFinite) {
  Command m = t::command(3);
  m.v = kNaN;
  EXPECT_EQ(problem(m), "v: nan is not a finite number");
  m = t::command(3);
  m.u = -kInf;
  EXPECT_EQ(problem(m), "u: -inf is not a finite number");
}

TEST(Validate, CommandHorizonMustBePositive) {
  Command m = t::command(3);
  m.horizon = {0, 0};
  EXPECT_THAT(problem(m), HasSubstr("horizon: 0 s 0 ns is not positive"));
  m.horizon = {-1, 500};
  EXPECT_THAT(problem(m), HasSubstr("horizon: -1 s"));
}

TEST(Validate, CommandEnclosureSizes) {
  Command m = t::command(1);
  m.enclosure.clear();
  EXPECT_THAT(problem(m), HasSubstr("enclosure: 0 elements"));
  m = t::command(1);
  m.enclosure.resize(kMaxCommandEnclosureSteps + 1, m.enclosure[0]);
  EXPECT_THAT(problem(m), HasSubstr("enclosure: 100001 elements"));
}

TEST(Validate, CommandEnclosureMustCoverTheHorizon) {
  Command m = t::command(4);
  m.horizon = {0, 100'000'001U};  // 1 ns longer than the enclosure (which ends at 0.1 s)
  EXPECT_THAT(problem(m), HasSubstr("not the whole horizon [0, 0 s 100000001 ns]"));
  m = t::command(4);
  m.enclosure.front().time.lower = 1e-12;  // must start at (or before) the command's start
  EXPECT_THAT(problem(m), HasSubstr("enclosure: covers [9.9999999999999998e-13, "));
  m = t::command(4);
  m.enclosure[2].box.x = {2, 1};
  EXPECT_THAT(problem(m), HasSubstr("enclosure[2].box.x: lower 2 > upper 1"));
}

TEST(Validate, CoverageIsDecidedExactly) {
  // 0.5 s is a double: an enclosure ending at exactly 0.5 covers a 500 000 000 ns horizon, and
  // one ending a single ulp earlier does not.
  Command m = t::command(1);
  m.enclosure = {{{0, 0.5}, t::state_box(1, 2, 3)}};
  m.horizon = {0, 500'000'000U};
  EXPECT_EQ(validate(m), std::nullopt);
  m.enclosure[0].time.upper = std::nextafter(0.5, 0.0);
  EXPECT_THAT(problem(m), HasSubstr("not the whole horizon"));
  // 0.1 is not a double: the double nearest 0.1 is above it and covers 100 000 000 ns, the one
  // below does not.
  m.enclosure = {{{0, 0.1}, t::state_box(1, 2, 3)}};
  m.horizon = {0, 100'000'000U};
  EXPECT_EQ(validate(m), std::nullopt);
  m.enclosure[0].time.upper = std::nextafter(0.1, 0.0);
  EXPECT_THAT(problem(m), HasSubstr("not the whole horizon"));
  // Whole seconds.
  m.enclosure = {{{0, 3.0}, t::state_box(1, 2, 3)}};
  m.horizon = {3, 0};
  EXPECT_EQ(validate(m), std::nullopt);
  m.horizon = {3, 1};
  EXPECT_THAT(problem(m), HasSubstr("not the whole horizon"));
}

TEST(Validate, StateStampedMustBeFinite) {
  StateStamped m = t::state_stamped();
  m.theta = kInf;
  EXPECT_EQ(problem(m), "theta: inf is not a finite number");
}

}  // namespace
}  // namespace vtt::msg

namespace vtt::msg {
namespace {

OccupancyGrid small_map() {
  OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = 0.05F;
  m.info.width = 3;
  m.info.height = 2;
  m.data = {0, 100, -1, 0, 0, 100};
  return m;
}

TEST(Validate, OccupancyGridNamesTheFieldAndTheValue) {
  EXPECT_EQ(validate(small_map()), std::nullopt);
  OccupancyGrid short_data = small_map();
  short_data.data.pop_back();
  EXPECT_EQ(validate(short_data), "data: 5 cells for a 3 x 2 map");
  OccupancyGrid zero = small_map();
  zero.info.resolution = 0.0F;
  EXPECT_EQ(validate(zero), "info.resolution: 0 is not a finite number > 0");
  OccupancyGrid nan = small_map();
  nan.info.origin.position.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validate(nan), "info.origin.position.y: nan is not a finite number");
  OccupancyGrid huge = small_map();
  huge.info.width = 100'000;
  huge.info.height = 100'000;
  EXPECT_EQ(validate(huge), "info: 100000 x 100000 cells exceed the limit of 100000000");
}

}  // namespace
}  // namespace vtt::msg
