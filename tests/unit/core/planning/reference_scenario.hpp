#pragma once
// The reference scenario of issue 4, written out in code so that the core tests need no file
// (tests/unit/scenario checks that config/scenarios/reference.yaml loads to exactly this).
#include <numbers>

#include "core/scenario/scenario.hpp"

namespace vtt::test {

inline PlanarBox planar(double x0, double x1, double y0, double y1) {
  PlanarBox b;
  b << Interval(x0, x1), Interval(y0, y1);
  return b;
}

inline StateBox state(Interval x, Interval y, Interval theta) {
  StateBox b;
  b << x, y, theta;
  return b;
}

inline Scenario reference_scenario() {
  constexpr double kPi = std::numbers::pi;
  Scenario s;
  s.name = "reference";
  s.workspace = planar(0, 10, 0, 10);
  s.obstacles = {planar(2.5, 3.5, 0, 6), planar(5.5, 6.5, 4, 10)};
  s.initial = state({0.9, 1.1}, {0.9, 1.1}, {kPi / 2 - 0.05, kPi / 2 + 0.05});
  s.goal = state({8, 9.5}, {0.5, 2.5}, Interval::entire());
  s.controls = {0.2, 1.0, -1.0, 1.0};
  s.disturbance = {0.02, 0.02};
  s.sensor = {0.02, 0.02, 0.01};
  return s;  // tracking margin and planner parameters: the struct defaults
}

}  // namespace vtt::test
