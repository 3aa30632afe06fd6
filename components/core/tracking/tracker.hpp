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
///  Monitor (a set-membership observer): the estimate E, a box that holds the true state if the
///  declared model holds, is the previous pose's estimate carried forward by validated
///  integration under every command that may have been in force since (the same hull as the
///  uncertain prefix, or the exact commands in process), intersected with the new pose. An empty
///  intersection proves that the plant is outside the declared model (disturbance beyond its
///  bounds, or a lying sensor); so does, in process, a pose disjoint from the validated enclosure
///  of the command in force at its time. The tracker then tries one safe stop and halts: no
///  validation can be trusted. The proof itself starts from the pose, not from E, so that it
///  needs the model only from the pose on.
///  Commands remembered: every one that may still be in force, by time (its own end, or in
///  process also its successor's start), not by count.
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
  double v = 0.0;               ///< [m/s]
  double u = 0.0;               ///< [rad/s]
  std::int64_t start_ns = 0;    ///< absolute start time [ns], the caller's clock
  std::int64_t horizon_ns = 0;  ///< [ns]: the settings' horizon rounded down
  std::size_t target_box = 0;
  FallbackLevel level = FallbackLevel::kNominal;
  /// Whole-step enclosures from start to (at least) start + horizon, times [s] relative to the
  /// start.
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
  /// Poses that contradict the monitor's estimate (see the file comment): proof that the plant
  /// left the declared model (disturbance beyond its bounds, or a lying sensor).
  std::uint64_t model_violations = 0;
  /// Poses the monitor could not compare (integration from the estimate failed): it restarts
  /// from the pose.
  std::uint64_t monitor_restarts = 0;
};

class Tracker {
 public:
  /// Throws std::invalid_argument for bad settings, an empty tube or an empty goal.
  Tracker(const TrackerSettings& settings, Tube tube, const StateBox& goal);

  /// One control cycle (see the file comment) for the pose at pose_ns and a command starting at
  /// start_ns >= pose_ns (std::invalid_argument otherwise): times are exact nanoseconds of one
  /// clock (the plant's; every duration in the proof comes from their differences). A returned
  /// command is recorded as in force from its start (call command_not_sent() if it could not be
  /// sent).
  CycleReport cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns);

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
  /// The monitor's estimate: a box that holds the true state at time_ns if the model holds.
  struct Estimate {
    std::int64_t time_ns = 0;
    StateBox box;
  };
  /// None before the first pose.
  const std::optional<Estimate>& estimate() const noexcept { return estimate_; }
  /// Commands remembered as possibly in force (for tests: bounded by time, see the file comment).
  std::size_t remembered_commands() const noexcept { return sent_.size(); }

 private:
  struct Sent {
    double v, u;
    std::int64_t start_ns, end_ns;
    std::vector<TimedStateBox> enclosure;  // times relative to the start [s]
  };

  bool validate_prefix(const StateBox& pose, std::int64_t t_p, std::int64_t t_s,
                       StateBox& at_start);
  void build_prefix(std::int64_t t_p, std::int64_t t_s);
  const Sent* in_force(std::int64_t t, bool left_limit) const;
  /// Seconds since the first pose: the spline's time (a reference, not part of any proof).
  double spline_time(std::int64_t t_ns) const noexcept;
  std::span<const TubeBox> window(std::size_t lo_box, std::size_t hi_box) const;
  bool try_command(const StateBox& e, std::int64_t t_s, double v, double u, std::int64_t horizon_ns,
                   std::size_t target, FallbackLevel level, CycleReport& report);
  bool try_moving(const SplinePlan& plan, const FlatState& x, const StateBox& e, std::int64_t t_s,
                  bool with_full, FallbackLevel first, CycleReport& report);
  bool needs_replan(const FlatState& x, std::int64_t t_s, std::size_t box) const;
  void record(CycleReport& report);
  bool contradicts_enclosure(const StateBox& pose, std::int64_t t_p) const;
  /// Updates the estimate with the pose; true if they contradict (a model violation).
  bool contradicts_estimate(const StateBox& pose, std::int64_t t_p, std::string& why);
  /// Forgets the commands that cannot be in force at t or later.
  void forget_before(std::int64_t t);
  void halt_on_model_violation(const StateBox& pose, std::int64_t t_p, std::int64_t t_s,
                               CycleReport& report);
  /// Lookup, spline, control and the fallback chain from the enclosure e at start_ns.
  void track_or_stop(const StateBox& e, std::int64_t start_ns, CycleReport& report);

  TrackerSettings settings_;
  Tube tube_;
  StateBox goal_;
  FlatFeedback feedback_;
  ReferencePlanner planner_;
  TubeLocator locator_;
  CommandValidator validator_;
  std::optional<SplinePlan> spline_;
  std::vector<Sent> sent_;  // every command that may still be in force, by start time
  std::vector<Segment> prefix_;
  std::vector<std::int64_t> cuts_;
  std::optional<Estimate> estimate_;              // the monitor's
  std::optional<std::int64_t> unknown_until_ns_;  // an earlier instance's command may run until
  std::int64_t origin_ns_ = 0;                    // the first pose's time
  std::int64_t horizon_ns_;                       // the settings' horizons, rounded down
  std::int64_t stop_ns_;
  std::vector<std::int64_t> shorter_ns_;
  SegmentCheck check_;
  std::vector<TimedStateBox> candidate_enclosure_;  // of the command being returned
  TrackerCounters counters_;
  std::uint64_t next_seq_ = 1;
  bool arrived_ = false;
  bool halted_ = false;
  std::string halt_reason_;
};

}  // namespace vtt::tracking
