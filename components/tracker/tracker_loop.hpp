#pragma once
/// The tracker process's logic without DDS (tests drive it with explicit times): the newest tube
/// and pose in, one validated command per new pose out, the status counters.
///
/// Timing: a pose stamped t_p gives a command starting at t_s = max(t_p + control_period,
/// now + min_lead) (the command in force keeps running while this one is computed and sent;
/// transport latency and computation are inside the budget t_s - t_p). No command is computed
/// twice from one pose. When no pose arrived for pose_timeout_s the loop stops commanding: the
/// plant brakes when its command deadline passes or the last command expires, both of which the
/// last validation covered (say so: state text and log line).
///
/// A new tube (another plan_id) is accepted only if the newest pose lies inside one of its boxes;
/// otherwise it is refused with the reason and the old one is kept.
///
/// A tracker started in the middle of a run (respawned after a crash) gets the tube (transient
/// local) with the robot anywhere along it: the first pose is located by a search of the whole
/// tube, not only near its first box, before the first cycle.
///
/// A missed pose deadline (DDS) is counted and said once per silence (a warning), until a pose
/// arrives again.
///
/// Not thread-safe: the node calls it under one mutex (tracker_node.hpp). The rviz markers of a
/// cycle are built by take_markers(), not by tick(), so that a caller can send the command first
/// (building them first adds to the pose-to-command latency: BENCHMARKS.md, "command from the
/// pose callback").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/tracking/tracker.hpp"
#include "dds/messages/vtt_msgs.hpp"
#include "tracker/node_settings.hpp"

namespace vtt::tracker_node {

struct TickOutput {
  std::optional<msg::Command> command;
  std::vector<std::string> log;       ///< information
  std::vector<std::string> warnings;  ///< problems
};

struct LoopCounters {
  std::uint64_t commands = 0;
  std::uint64_t pose_deadline_misses = 0;
  std::uint64_t pose_timeouts = 0;
  std::uint64_t tubes_refused = 0;
  double last_cycle_us = 0.0;
};

class TrackerLoop {
 public:
  /// scenario: control and disturbance bounds (applied to settings.tracker). Times are ROS time
  /// in nanoseconds throughout (the core tracker's clock too).
  TrackerLoop(const NodeSettings& settings, const Scenario& scenario);

  /// A tube sample; returns a log line (accepted, ignored as the same plan, or refused: why).
  std::string on_tube(const msg::Tube& tube);
  /// A pose sample received at now_ns.
  void on_pose(const msg::StateEnclosure& pose, std::int64_t now_ns);
  /// The pose reader's deadline passed without a pose (DDS event).
  void on_pose_deadline_missed();

  /// True if the newest pose's command can still start one control period after the pose's
  /// stamp (now_ns + min_lead <= stamp + period). A pose that came late (a burst after a stall
  /// of the machine or the plant) is left to a later tick, which acts on the newest pose only.
  bool pose_in_time(std::int64_t now_ns) const;
  /// Runs one cycle if a new pose is there (see the file comment).
  TickOutput tick(std::int64_t now_ns);
  /// The rviz markers of the newest cycle not taken yet (stamped with that cycle's time), or
  /// nothing. The spline shown is the tracker's current one.
  std::optional<msg::MarkerArray> take_markers();

  /// /diagnostics status named `node_name`.
  msg::DiagnosticArray status(const std::string& node_name, std::int64_t stamp_ns) const;

  bool arrived() const { return tracker_ && tracker_->arrived(); }
  const std::string& state_text() const { return state_; }
  const LoopCounters& counters() const { return counters_; }
  const tracking::Tracker* tracker() const { return tracker_ ? &*tracker_ : nullptr; }

 private:
  /// Before the first cycle of a tracker: finds the robot's box in the whole tube.
  void restart_after_arrival(TickOutput& out);
  void locate_first_pose(const StateBox& pose, TickOutput& out);
  /// The once-per-silence warning of a missed pose deadline.
  void warn_deadline_missed(TickOutput& out);

  NodeSettings settings_;
  std::optional<tracking::Tracker> tracker_;
  std::uint64_t plan_id_ = 0;
  StateBox goal_;
  bool located_ = false;          // the first pose was searched for in the whole tube
  bool deadline_missed_ = false;  // since the last pose
  bool deadline_warned_ = false;
  std::string last_refusal_;
  std::optional<msg::StateEnclosure> pose_;
  std::int64_t pose_received_ns_ = 0;
  std::uint64_t processed_seq_ = 0;
  bool processed_any_ = false;
  bool timed_out_ = false;
  std::int64_t last_start_ns_ = 0;
  std::string state_ = "waiting for a tube";
  struct CycleMarkers {  // what take_markers() needs of the newest cycle
    tracking::CycleReport report;
    StateBox pose;
    std::int64_t stamp_ns = 0;
  };
  std::optional<CycleMarkers> markers_due_;
  LoopCounters counters_;
};

}  // namespace vtt::tracker_node
