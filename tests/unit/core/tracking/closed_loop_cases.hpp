#pragma once
// Shared pieces of the closed-loop tests: start states in the reference scenario's start box,
// the disturbance modes cycled through, and the assertion of a good run.
#include <gtest/gtest.h>

#include <array>
#include <numbers>
#include <random>

#include "core/plant/closed_loop.hpp"

namespace vtt::test {

/// A start state drawn uniformly in the reference scenario's start box
/// (x, y in [0.9, 1.1], theta in [pi/2 - 0.05, pi/2 + 0.05]).
inline Eigen::Vector3d start_state(std::mt19937_64& rng) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  std::uniform_real_distribution<double> xy(0.9, 1.1), th(kHalfPi - 0.05, kHalfPi + 0.05);
  const double x = xy(rng);
  const double y = xy(rng);
  return {x, y, th(rng)};
}

/// The 8 corners of the start box (the extreme start states).
inline std::array<Eigen::Vector3d, 8> start_corners() {
  constexpr double kHalfPi = std::numbers::pi / 2;
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[static_cast<std::size_t>(i)] = {(i & 1) ? 1.1 : 0.9, (i & 2) ? 1.1 : 0.9,
                                      (i & 4) ? kHalfPi + 0.05 : kHalfPi - 0.05};
  }
  return c;
}

/// The worst case (at the bounds, switching at random times, pushing away from the tube box
/// centre: the plant's default), random corners (always at the bounds), the adversary (the
/// corner that pushes towards the tube's boundary, every 5 ms) and uniform inside the bounds.
inline plant::DisturbanceMode mode_for(int run) {
  constexpr std::array<plant::DisturbanceMode, 4> kModes = {
      plant::DisturbanceMode::kWorstCase, plant::DisturbanceMode::kBangBang,
      plant::DisturbanceMode::kAdversarial, plant::DisturbanceMode::kUniform};
  return kModes[static_cast<std::size_t>(run % 4)];
}

/// Every run must reach the goal with zero exits from the tube on the fine grid.
inline void expect_good_run(const plant::ClosedLoopResult& r, const Eigen::Vector3d& x0) {
  EXPECT_EQ(r.exits, 0U) << "x0 (" << x0.transpose() << "): " << plant::summary(r);
  EXPECT_TRUE(r.arrived) << "x0 (" << x0.transpose() << "): " << plant::summary(r);
  EXPECT_TRUE(r.final_state_in_goal) << plant::summary(r);
  EXPECT_EQ(r.rejected_commands, 0U);
  EXPECT_EQ(r.counters.model_violations, 0U) << plant::summary(r);
  EXPECT_GT(r.grid_points, r.cycles * 10);  // the grid is fine: >= 10 points per control period
}

}  // namespace vtt::test
