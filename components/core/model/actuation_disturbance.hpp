#pragma once
/// The bounded actuation disturbance of the Dubins car, one type for every user: the scenario
/// declares it, the planner's propagators and the tracker's validator assume it, the plant
/// simulates it (the plant may apply a multiple of it in negative tests).
#include <string_view>

namespace vtt {

/// Applied v = v_cmd (1 + d) with |d| <= dv (relative, no unit); applied u = u_cmd + e with
/// |e| <= du [rad/s]. d and e may vary in time within their bounds.
struct ActuationDisturbance {
  double dv = 0.02;
  double du = 0.02;

  /// Throws std::invalid_argument, naming `user`, unless both bounds are finite and >= 0.
  void check(std::string_view user) const;

  friend bool operator==(const ActuationDisturbance&, const ActuationDisturbance&) = default;
};

}  // namespace vtt
