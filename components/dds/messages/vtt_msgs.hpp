#pragma once
/// Plain C++ mirrors of the vtt_msgs interface package (idl/vtt_msgs, msg files alongside).
/// Times inside a Tube are seconds relative to Tube.header.stamp; times inside a Command's
/// enclosure are seconds relative to Command.start. Lengths in metres, angles in radians.
#include <cstdint>
#include <vector>

#include "dds/messages/standard.hpp"

namespace vtt::msg {

/// A closed interval [lower, upper]; a valid one has lower <= upper and no NaN.
struct Interval {
  double lower = 0;
  double upper = 0;
  friend bool operator==(const Interval&, const Interval&) = default;
};

/// A box in the Dubins state space (x, y, theta).
struct StateBox {
  Interval x, y, theta;
  friend bool operator==(const StateBox&, const StateBox&) = default;
};

/// A box in the plane: workspace bounds and obstacles.
struct PlanarBox {
  Interval x, y;
  friend bool operator==(const PlanarBox&, const PlanarBox&) = default;
};

/// A box of the flat output z = (x, y) and its time derivative z' = (v cos theta, v sin theta).
struct FlatOutputBox {
  Interval z1, z2, dz1, dz2;
  friend bool operator==(const FlatOutputBox&, const FlatOutputBox&) = default;
};

/// One tube element: over the whole time interval the robot's state is in `state`.
struct TubeBox {
  Interval time;  ///< seconds since Tube.header.stamp
  StateBox state;
  FlatOutputBox flat;
  friend bool operator==(const TubeBox&, const TubeBox&) = default;
};

/// The planner's output: time-ordered, overlapping, obstacle-free boxes from initial to goal.
struct Tube {
  Header header;
  std::uint64_t plan_id = 0;
  PlanarBox workspace;
  std::vector<PlanarBox> obstacles;
  StateBox initial;
  StateBox goal;  ///< theta may be [-inf, inf]: any heading
  std::vector<TubeBox> boxes;
  friend bool operator==(const Tube&, const Tube&) = default;
};

/// The pose message: a box guaranteed to contain the robot's true state at header.stamp.
struct StateEnclosure {
  Header header;
  std::uint64_t seq = 0;
  StateBox box;
  friend bool operator==(const StateEnclosure&, const StateEnclosure&) = default;
};

/// A state box over a time interval (seconds relative to the owning message's time origin).
struct TimedStateBox {
  Interval time;
  StateBox box;
  friend bool operator==(const TimedStateBox&, const TimedStateBox&) = default;
};

/// A control to apply from `start` for `horizon`, with the validated enclosure of the robot over
/// that window (step by step, times relative to `start`) that justified sending it.
struct Command {
  Header header;
  std::uint64_t seq = 0;
  std::uint64_t plan_id = 0;
  double v = 0;  ///< m/s
  double u = 0;  ///< rad/s
  Time start;
  Duration horizon;
  std::uint32_t target_box = 0;
  std::vector<TimedStateBox> enclosure;
  friend bool operator==(const Command&, const Command&) = default;
};

/// Ground truth of the simulated plant, only on the debug topic (tests and figures).
struct StateStamped {
  Header header;
  double x = 0, y = 0, theta = 0;
  friend bool operator==(const StateStamped&, const StateStamped&) = default;
};

}  // namespace vtt::msg
