#pragma once
/// The tube: the planner's result and the tracker's input, in the core's own types.
/// (The wire form is vtt::msg::Tube; nodes convert at the edge.)
#include <cstdint>
#include <vector>

#include "core/interval/box.hpp"
#include "core/interval/interval.hpp"

namespace vtt {

/// State box of the Dubins car: (x [m], y [m], theta [rad]).
using StateBox = IBox<3>;
/// Axis-aligned box in the plane (workspace, obstacles, goal position): (x [m], y [m]).
using PlanarBox = IBox<2>;
/// Flat-output box: (z1, z2, z1', z2') = (x, y, v cos theta, v sin theta).
using FlatBox = IBox<4>;

/// One tube element: for every t in `time` (seconds since the tube's time origin) the state is
/// guaranteed to lie in `state`, and `state`'s (x, y) projection misses every obstacle.
struct TubeBox {
  Interval time;
  StateBox state;
  FlatBox flat;
};

/// Time-ordered, consecutive boxes overlap, the first contains the initial box,
/// the last lies inside the goal.
struct Tube {
  std::uint64_t plan_id = 0;
  std::vector<TubeBox> boxes;
};

}  // namespace vtt
