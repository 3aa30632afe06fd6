#pragma once
/// The plant's first line of defence: which received commands may be applied at all.
///
/// A command (v, u, start, horizon) is refused, for exactly one reason (the first that applies,
/// in this order), when it is
///  - kNonFinite: v or u is NaN or infinite (the transport's edge validation normally drops such
///    samples before they get here; this check does not rely on it);
///  - kOutOfBounds: v outside [v_min, v_max] (v = 0 exactly is the tracker's safe stop and is
///    allowed) or u outside [u_min, u_max] — the commanded bounds the planner and the tracker's
///    validation assumed;
///  - kBadHorizon: horizon <= 0 or longer than max_horizon (a long horizon would let one command
///    drive the robot open loop for a long time);
///  - kOldSequence: seq is not newer than the last accepted command's and its stamp is not later
///    either (a duplicate or replay). A lower seq with a later stamp is a restarted tracker and is
///    accepted (its sequence starts again at 1);
///  - kExpired: its whole window [start, start + horizon] is already past;
///  - kLate: it should have started already (applying it late would run a control sequence other
///    than the one the tracker validated: dubins_plant.hpp);
///  - kTooEarly: it starts more than max_lead after now (the tracker validates from the newest
///    pose; a command far in the future was computed from a prediction the plant cannot check);
///  - kCancelled: it starts before the end of a window the plant cancelled by a safe stop
///    (the tracker may still believe the cancelled command runs; see PlantController).
/// Then the checks against the tube (defence in depth, tube_check.hpp):
///  - kNoTube: no tube received yet (nothing to check the command against);
///  - kClaimOutsideTube: (a) a step of the claimed horizon enclosure is not inside the tube;
///  - kNotRevalidated: (b) the plant's own validated simulation of the command, from its own
///    latest pose enclosure, leaves the tube (or the plant has no pose enclosure yet, or its pose
///    is in no tube box).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/scenario/scenario.hpp"
#include "dds/messages/vtt_msgs.hpp"
#include "node/plant_interface.hpp"
#include "plant/tube_check.hpp"

namespace vtt::plant_node {

struct GateLimits {
  ControlBounds controls;  ///< commanded bounds [m/s], [rad/s]
  std::int64_t max_horizon_ns = 500'000'000;
  std::int64_t max_lead_ns = 500'000'000;
  TubeCheckSettings tube;  ///< disturbance bounds, containment, window (rules a and b)
};

/// The verdict on one command: accepted, or refused with the reason and a readable explanation
/// that names the offending values.
struct Verdict {
  std::optional<Refusal> refusal;
  std::string detail;
  bool accepted() const { return !refusal.has_value(); }
};

class CommandGate {
 public:
  /// Throws std::invalid_argument for inconsistent limits (v_min > v_max, v_min < 0, ...).
  explicit CommandGate(GateLimits limits);

  /// Judges `c` at time now_ns (ns since the epoch) by every rule, `own` being what the plant
  /// knows of its own motion (rule b). Changes no sequence or cancellation state (only the tube
  /// locator's position and the cost figures).
  Verdict judge(const msg::Command& c, std::int64_t now_ns, const OwnMotion& own);
  /// A tube sample converted and checked (TubeCheck::prepare: reads only the settings, so it
  /// may run concurrently with the other calls).
  PreparedTube prepare_tube(const msg::Tube& tube) const { return tube_.prepare(tube); }
  /// A tube to check the commands against, given the plant's own latest pose
  /// (TubeCheck::install); returns a log line.
  std::string install_tube(PreparedTube tube, const std::optional<StateBox>& own_pose) {
    return tube_.install(std::move(tube), own_pose);
  }
  /// A malformed tube sample (TubeCheck::on_malformed_tube); returns a log line.
  std::string refuse_tube(const std::string& reason) { return tube_.on_malformed_tube(reason); }
  /// Records `c` as accepted (the sequence check compares with it from now on).
  void accept(const msg::Command& c);
  /// Refuse every command that starts before `until_ns` (a window cancelled by a safe stop).
  void cancel_until(std::int64_t until_ns);

  const GateLimits& limits() const { return limits_; }
  const TubeCheck& tube() const { return tube_; }

 private:
  /// The rules before the tube's (kNonFinite .. kCancelled).
  Verdict judge_timing_and_bounds(const msg::Command& c, std::int64_t now_ns) const;
  Verdict judge_against_tube(const msg::Command& c, const OwnMotion& own);

  GateLimits limits_;
  TubeCheck tube_;
  bool have_last_ = false;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_stamp_ns_ = 0;
  std::int64_t cancelled_until_ns_ = 0;
};

}  // namespace vtt::plant_node
