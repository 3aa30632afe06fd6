// check_tube must catch every broken promise: mutate a valid tube one way at a time.
#include "core/planning/tube_check.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

using test::planar;
using test::state;

TubeBox tube_box(double t0, double t1, double x0, double x1) {
  TubeBox b;
  b.time = Interval(t0, t1);
  b.state = state({x0, x1}, {0.5, 1.5}, {-0.1, 0.1});
  b.flat << b.state(0), b.state(1), Interval(0.9, 1.0), Interval(-0.1, 0.1);
  return b;
}

class TubeCheck : public ::testing::Test {
 protected:
  TubeCheck() {
    tube_.boxes = {tube_box(0, 1, 0.5, 2), tube_box(1, 2, 1.5, 3), tube_box(2, 2, 2.5, 3.5)};
  }
  std::vector<std::string> check() const { return check_tube(tube_, checker_, initial_, goal_); }
  static bool mentions(const std::vector<std::string>& issues, const std::string& what) {
    for (const std::string& s : issues) {
      if (s.find(what) != std::string::npos) return true;
    }
    return false;
  }

  BoxWorldValidityChecker checker_{planar(0, 10, 0, 10), {planar(5, 6, 0, 10)}};
  StateBox initial_ = state({0.9, 1.1}, {0.9, 1.1}, {-0.05, 0.05});
  StateBox goal_ = state({2.4, 4}, {0, 2}, Interval::entire());
  Tube tube_;
};

TEST_F(TubeCheck, ValidTubePasses) { EXPECT_TRUE(check().empty()) << check().front(); }

TEST_F(TubeCheck, DetectsEachViolation) {
  Tube good = tube_;
  tube_.boxes[1].state(0) = Interval(4.5, 5.2);  // into the obstacle, and no overlap with box 0
  EXPECT_TRUE(mentions(check(), "box 1: not proved obstacle-free"));
  EXPECT_TRUE(mentions(check(), "box 1: does not overlap"));
  tube_ = good;
  tube_.boxes[1].time = Interval(1.5, 2);
  EXPECT_TRUE(mentions(check(), "time gap"));
  tube_ = good;
  tube_.boxes[2].time = Interval(0.5, 0.5);
  EXPECT_TRUE(mentions(check(), "not sorted"));
  tube_ = good;
  tube_.boxes[0].state(1) = Interval(0.95, 1.5);
  tube_.boxes[0].flat(1) = tube_.boxes[0].state(1);
  EXPECT_TRUE(mentions(check(), "does not contain the initial box"));
  tube_ = good;
  tube_.boxes[2].state(0) = Interval(2.0, 3.5);
  tube_.boxes[2].flat(0) = tube_.boxes[2].state(0);
  EXPECT_TRUE(mentions(check(), "last box not inside the goal"));
  tube_ = good;
  tube_.boxes[0].flat(0) = Interval(0, 1);
  EXPECT_TRUE(mentions(check(), "flat output"));
  tube_ = good;
  tube_.boxes[0].time = Interval(0.1, 1);
  EXPECT_TRUE(mentions(check(), "start at t = 0"));
  tube_.boxes.clear();
  EXPECT_TRUE(mentions(check(), "no boxes"));
}

}  // namespace
}  // namespace vtt::planning
