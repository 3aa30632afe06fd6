#pragma once
/// What a stop, a brake and a hold do: the one contract that the tracker's proof, the plant's
/// re-check and the simulated plant all follow (design.md, "One model of what a stop ... do").
///
/// - A stop command is v = 0 and u = 0, exactly. While it is in force the robot is braked.
/// - Braked (a stop command in force, no command in force, or the plant's brake on silence): the
///   robot holds its pose exactly and no disturbance acts. A robot that may still turn at rest
///   would need u = 0 + e integrated instead; this contract is what makes "braked" a pose box
///   copied forward in every proof.
/// - Any other command moves the robot under the model's disturbances (v (1 + d), u + e), also a
///   command with v = 0 and u != 0 (turning in place).
#include "core/interval/interval.hpp"

namespace vtt {

/// True for the stop command (v = u = 0): the robot is braked while it is in force.
constexpr bool is_stop_command(double v, double u) noexcept { return v == 0.0 && u == 0.0; }

/// True when every command (v, u) in the boxes is the stop command, so the robot surely holds its
/// pose. An interval command that merely contains 0 is not a hold.
inline bool holds_pose(const Interval& v, const Interval& u) noexcept {
  return v == Interval(0.0) && u == Interval(0.0);
}

}  // namespace vtt
