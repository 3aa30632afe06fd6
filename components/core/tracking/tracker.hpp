#pragma once
/// The validated tracker (paper, section 2, Algorithm 1, with the corrections of design.md).
///
/// One cycle, computed while the command in force still runs (the paper's future work): from the
/// pose enclosure at time t_p it prepares the command that will start at t_s > t_p.
///  1. Prefix: validated integration of the pose enclosure from t_p to t_s under the commands the
///     tracker sent that are in force then (the previous command keeps running during transport
///     and computation; both are part of the budget t_s - t_p). Gives the enclosure at t_s.
///  2. Goal: if that enclosure is inside the goal box, a validated stop ends the run.
///  3. The tube box the robot is in (TubeLocator: local search, cost independent of the tube).
///  4. The reference: a Hermite spline from the robot's flat output (ReferencePlanner), kept over
///     cycles and re-planned when it is nearly used up, the robot passed its target box, or the
///     robot is farther than replan_distance_m from it. (Re-planning every cycle from the robot's
///     own flat output, as Algorithm 1 literally does, would make z - z_d and z' - z_d' vanish
///     identically and reduce the feedback to its feedforward term.)
///  5. The control: endogenous dynamic feedback (FlatFeedback) at the reference point half a
///     control period after t_s.
///  6. The check: validated integration from the enclosure at t_s under exactly that command for
///     its whole horizon, with every disturbance of the declared bounds; every whole-step
///     enclosure must be inside the tube. After the horizon the plant brakes and holds its pose
///     (dubins_plant.hpp), so a command validated up to its horizon end keeps the robot in the
///     tube forever, whether or not another command follows.
///  Fallback chain when the check fails (each candidate validated the same way):
///   level 0 nominal command, level 1 the same command with shorter horizons, level 2 a spline to
///   the paper's alternative endpoint (intersection of the robot's box and the next) with the full
///   then the shorter horizons, level 3 a safe stop (v = u = 0) from t_s. If even the stop cannot
///   be validated, nothing is sent: the command in force was validated up to its own horizon end
///   and is followed by the plant's brake, so the robot stays in the tube (status kHolding).
///  Monitor: a pose that is disjoint from the validated enclosure of the command in force at its
///  time proves that the plant is outside the declared model (the true state lies in both if the
///  model holds). The tracker then tries one safe stop and halts: no validation can be trusted.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/tracking/command_validator.hpp"
#include "core/tracking/flat_feedback.hpp"
#include "core/tracking/reference_planner.hpp"
#include "core/tracking/tracker_settings.hpp"
#include "core/tracking/tube_locator.hpp"

namespace vtt::tracking {

/// Which candidate produced the command (kNone: nothing could be validated).
enum class FallbackLevel : int {
  kNominal = 0,
  kShorterHorizon = 1,
  kOtherEndpoint = 2,
  kSafeStop = 3,
  kNone = 4,
};
inline constexpr int kFallbackLevels = 4;  ///< levels 0..3 (those that can produce a command)

/// A validated command: what the plant must apply, and the proof.
struct TrackerCommand {
  std::uint64_t seq = 0;
  double v = 0.0;          ///< [m/s]
  double u = 0.0;          ///< [rad/s]
  double start_s = 0.0;    ///< absolute start time [s]
  double horizon_s = 0.0;  ///< [s]
  std::size_t target_box = 0;
  FallbackLevel level = FallbackLevel::kNominal;
  /// Whole-step enclosures from start to start + horizon, times relative to start_s.
  std::vector<TimedStateBox> enclosure;
};

enum class CycleStatus {
  kTracking,        ///< a moving command (levels 0-2) was validated
  kStopped,         ///< a safe stop (level 3) was validated
  kArrived,         ///< the enclosure at t_s is inside the goal; a validated stop was issued
  kFinished,        ///< arrived in an earlier cycle; nothing to do
  kHolding,         ///< nothing could be validated; nothing sent (the command in force ends safely)
  kPrefixInvalid,   ///< the pose under the commands in force is not proved inside the tube
  kLost,            ///< the enclosure at t_s is in no tube box of the search window
  kModelViolation,  ///< the pose contradicts the validated enclosure: the declared disturbance or
                    ///< sensor bounds do not hold; a safe stop was attempted, tracking is halted
  kHalted,          ///< halted after a model violation; nothing is sent
};
const char* to_string(CycleStatus s) noexcept;

struct CycleReport {
  CycleStatus status = CycleStatus::kHolding;
  std::optional<TrackerCommand> command;
  FallbackLevel level = FallbackLevel::kNone;
  std::size_t box = 0;  ///< the robot's tube box
  StateBox predicted;   ///< enclosure at t_s (if the prefix was validated)
  /// The spline's reference point of the last moving candidate tried; none when no moving
  /// command was tried (lost, arrived, model violation, a stop without a tube box).
  std::optional<FlatReference> reference;
  std::string reason;  ///< why the levels failed (first failing candidate)
};

struct TrackerCounters {
  std::uint64_t cycles = 0;
  /// Candidates rejected by the validated check, per level 0..3.
  std::array<std::uint64_t, kFallbackLevels> validation_failures{};
  /// Cycles that ended at each level 0..3, and [4] with nothing sent.
  std::array<std::uint64_t, kFallbackLevels + 1> commands_by_level{};
  std::uint64_t spline_check_failures = 0;  ///< spline enclosure outside even at the alternative
  std::uint64_t replans = 0;
  std::uint64_t prefix_failures = 0;
  std::uint64_t lost = 0;
  /// Poses disjoint from the validated enclosure of the command in force at their time: proof
  /// that the plant left the declared model (disturbance beyond its bounds, or a lying sensor).
  std::uint64_t model_violations = 0;
};

class Tracker {
 public:
  /// Throws std::invalid_argument for bad settings, an empty tube or an empty goal.
  Tracker(const TrackerSettings& settings, Tube tube, const StateBox& goal);

  /// One control cycle (see the file comment). pose_time_s <= start_s, both finite
  /// (std::invalid_argument otherwise). A returned command is recorded as in force from its start
  /// (call command_not_sent() if it could not be sent).
  CycleReport cycle(const StateBox& pose, double pose_time_s, double start_s);

  /// Forgets the last returned command (it never reached the plant).
  void command_not_sent();

  /// Switches to a new tube if `current` (an enclosure of the robot now) lies in one of its
  /// boxes; otherwise keeps the old one and returns the reason for refusing.
  std::optional<std::string> replace_tube(Tube tube, const StateBox& goal, const StateBox& current);

  bool arrived() const noexcept { return arrived_; }
  /// True after a model violation (see CycleStatus::kModelViolation).
  bool halted() const noexcept { return halted_; }
  const Tube& tube() const noexcept { return tube_; }
  const StateBox& goal() const noexcept { return goal_; }
  const TrackerCounters& counters() const noexcept { return counters_; }
  const TrackerSettings& settings() const noexcept { return settings_; }
  const std::optional<SplinePlan>& spline() const noexcept { return spline_; }

 private:
  struct Sent {
    double v, u, start_s, horizon_s;
    std::vector<TimedStateBox> enclosure;  // times relative to start_s
  };

  bool validate_prefix(const StateBox& pose, double t_p, double t_s, StateBox& at_start);
  void build_prefix(double t_p, double t_s);
  const Sent* in_force(double t, bool left_limit) const;
  std::span<const TubeBox> window(std::size_t lo_box, std::size_t hi_box) const;
  bool try_command(const StateBox& e, double t_s, double v, double u, double horizon,
                   std::size_t target, FallbackLevel level, CycleReport& report);
  bool try_moving(const SplinePlan& plan, const FlatState& x, const StateBox& e, double t_s,
                  bool with_full, FallbackLevel first, CycleReport& report);
  bool needs_replan(const FlatState& x, double t_s, std::size_t box) const;
  void record(CycleReport& report);
  bool contradicts_enclosure(const StateBox& pose, double t_p) const;
  void halt_on_model_violation(const StateBox& pose, double t_p, double t_s, CycleReport& report);
  /// Lookup, spline, control and the fallback chain from the enclosure e at start_s.
  void track_or_stop(const StateBox& e, double start_s, CycleReport& report);

  TrackerSettings settings_;
  Tube tube_;
  StateBox goal_;
  FlatFeedback feedback_;
  ReferencePlanner planner_;
  TubeLocator locator_;
  CommandValidator validator_;
  std::optional<SplinePlan> spline_;
  std::vector<Sent> sent_;  // the last few commands, by start time
  std::vector<Segment> prefix_;
  SegmentCheck check_;
  std::vector<TimedStateBox> candidate_enclosure_;  // of the command being returned
  TrackerCounters counters_;
  std::uint64_t next_seq_ = 1;
  bool arrived_ = false;
  bool halted_ = false;
};

}  // namespace vtt::tracking
