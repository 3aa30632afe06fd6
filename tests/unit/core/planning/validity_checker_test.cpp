#include "core/planning/validity_checker.hpp"

#include <gtest/gtest.h>

#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

using test::planar;
using test::state;

class BoxWorld : public ::testing::Test {
 protected:
  BoxWorldValidityChecker checker_{planar(0, 10, 0, 10), {planar(2.5, 3.5, 0, 6)}};
};

TEST_F(BoxWorld, FreeBoxIsValid) {
  EXPECT_TRUE(checker_.is_valid(state({1, 2}, {1, 2}, Interval::entire())));
  EXPECT_TRUE(checker_.is_valid(state({2.5, 3.5}, {6.01, 7}, {0, 1})));  // above the obstacle
}

TEST_F(BoxWorld, TouchingTheObstacleIsACollision) {
  // Closed boxes: sharing the edge x = 2.5 is not proved free.
  EXPECT_FALSE(checker_.is_valid(state({2.0, 2.5}, {1, 2}, {0, 1})));
  EXPECT_TRUE(checker_.is_valid(state({2.0, std::nextafter(2.5, 0.0)}, {1, 2}, {0, 1})));
  EXPECT_FALSE(checker_.is_valid(state({3, 4}, {5.9, 6.5}, {0, 1})));  // corner overlap
}

TEST_F(BoxWorld, LeavingTheWorkspaceIsInvalid) {
  EXPECT_FALSE(checker_.is_valid(state({-0.1, 0.5}, {1, 2}, {0, 1})));
  EXPECT_FALSE(checker_.is_valid(state({9, 10.1}, {1, 2}, {0, 1})));
  EXPECT_TRUE(checker_.is_valid(state({9, 10}, {0, 1}, {0, 1})));  // closed workspace
}

TEST_F(BoxWorld, EmptyOrUnboundedIsInvalid) {
  EXPECT_FALSE(checker_.is_valid(state(Interval::empty(), {1, 2}, {0, 1})));
  EXPECT_FALSE(checker_.is_valid(state(Interval::entire(), {1, 2}, {0, 1})));
}

}  // namespace
}  // namespace vtt::planning
