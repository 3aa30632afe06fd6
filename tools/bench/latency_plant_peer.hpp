#pragma once
// The benchmark's plant: a DDS peer that publishes a pose enclosure (vtt_msgs/StateEnclosure on
// /vtt/pose, the real topic and QoS) every control period and times how long the command for
// that pose (vtt_msgs/Command on /vtt/cmd) takes to come back. With `simulate` it is a plant:
// the robot (core DubinsPlant, the scenario's disturbance and sensor bounds) follows the commands
// along a long straight tube it publishes on /vtt/tube, so the tracker does its real work every
// cycle. Without it (the ping-pong echo) the pose stays put.
//
// Matching: the tracker starts the command for a pose stamped t_p at max(t_p + T, now + lead)
// (components/tracker/tracker_loop.hpp), so an answer in time has start == t_p + T exactly; the
// echo does the same. A pose counts as a deadline miss when no command with that start arrives
// before the start itself (system clock): the plant could not have applied it as validated.
//
// Paired ping-pong (`paired_echo_prefix`): half a period after every pose to the tracker, the
// same pose goes to an echo on <prefix>/pose, whose answer comes back on <prefix>/cmd. Both
// round trips are then measured in the same seconds, under the same load and the same stalls of
// the machine, which a ping-pong measured before or after the tracker is not.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/plant/dubins_plant.hpp"
#include "core/plant/pose_sensor.hpp"
#include "core/scenario/scenario.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"

namespace vtt::bench {

struct PeerSettings {
  dds::ParticipantOptions participant;
  std::string qos_file;    ///< profiles "pose", "command", "tube", "status"
  double period_s = 0.01;  ///< pose period = control period T [s]
  bool simulate = true;
  Scenario scenario;          ///< disturbance and sensor bounds (simulate)
  double tube_length_m = 20;  ///< straight tube along +x from the origin (simulate)
  std::uint64_t seed = 1;
  std::string paired_echo_prefix;  ///< non-empty: the paired ping-pong, e.g. "/vtt_bench"
};

struct PeerResult {
  std::uint64_t poses = 0;      ///< poses sent in the measured window
  std::uint64_t answered = 0;   ///< ... whose command arrived before its start
  std::uint64_t misses = 0;     ///< ... whose command came late or never
  std::uint64_t unmatched = 0;  ///< commands whose start matched no pose (late tracker cycle)
  /// Requested-deadline-missed events of this peer's own /vtt/cmd reader, whose deadline is one
  /// period (the least DDS matches with the tracker's offer), so any jitter fires one: a DDS-level
  /// count beside `misses`, not the benchmark's deadline miss (a command after its start).
  std::uint64_t deadline_events = 0;
  std::uint64_t refused_by_plant = 0;        ///< commands the simulated plant could not apply
  std::uint64_t late_wakeups = 0;            ///< pose periods this peer itself woke up too late for
  std::vector<double> latency_us;            ///< per answered pose: write -> command callback
  std::vector<double> tracker_cycle_us;      ///< the tracker's last_cycle_us, per status message
  std::size_t enclosure_steps = 0;           ///< of the last command (sizes the ping-pong)
  double distance_m = 0;                     ///< robot's x at the end (simulate)
  std::uint64_t longest_miss_run = 0;        ///< most consecutive missed poses (a stall vs jitter)
  std::vector<std::int64_t> missed_sent_ns;  ///< steady-clock send time of each missed pose
  // The paired ping-pong (PeerSettings::paired_echo_prefix), over the same measured window.
  std::uint64_t paired_poses = 0;
  std::uint64_t paired_misses = 0;        ///< echo answers that came after their start, or never
  std::vector<double> paired_latency_us;  ///< per answered paired pose: write -> answer
};

class PlantPeer {
 public:
  /// Creates the participant and endpoints; with `simulate`, publishes the tube. Throws
  /// std::runtime_error when DDS refuses.
  explicit PlantPeer(const PeerSettings& settings);
  ~PlantPeer();
  PlantPeer(const PlantPeer&) = delete;
  PlantPeer& operator=(const PlantPeer&) = delete;

  /// Sends poses until a (new) command comes back (and, paired, a new echo answer) or
  /// `timeout_s` passes; true if they came.
  bool wait_for_answer(double timeout_s);
  /// Sends poses for warmup_s (not counted), then measures for duration_s; `each_second` is
  /// called about once a second of the measured window with the elapsed seconds. Each run
  /// starts its counts afresh.
  PeerResult run(double warmup_s, double duration_s,
                 const std::function<void(double)>& each_second);

 private:
  void send_pose(bool counted);
  void send_paired_pose(bool counted);
  void on_command(const msg::Command& c);
  void on_paired_command(const msg::Command& c);
  bool answered_since(std::uint64_t answers, std::uint64_t paired_answers);
  void on_status(const msg::DiagnosticArray& a);
  void publish_tube();

  PeerSettings settings_;
  std::int64_t epoch_ns_;
  std::int64_t period_ns_;
  std::mutex mutex_;  // guards everything below (command/status callbacks vs the pose loop)
  plant::DubinsPlant plant_;
  plant::PoseSensor sensor_;
  std::uint64_t seq_ = 0;
  struct Pending {
    std::int64_t sent_steady_ns;
    std::int64_t index;  // among the counted poses; -1: not counted
  };
  void settle(const Pending& p, bool miss);  // counts a counted pose's outcome
  std::map<std::int64_t, Pending> pending_;  // by pose stamp [ns since the Unix epoch]
  PeerResult result_;
  std::vector<char> missed_;   // per counted pose, in send order
  std::uint64_t answers_ = 0;  // all answered poses, counted or not
  bool counting_ = false;
  struct PairedPending {
    std::int64_t sent_steady_ns;
    bool counted;
  };
  std::map<std::int64_t, PairedPending> paired_pending_;  // by pose stamp, as pending_
  std::uint64_t paired_answers_ = 0;
  dds::QosProfiles qos_;
  dds::Participant participant_;
  dds::Writer<msg::StateEnclosure> pose_;
  std::optional<dds::Writer<msg::Tube>> tube_;
  std::optional<dds::Writer<msg::StateEnclosure>> paired_pose_;
  // Last: destroyed first, so no callback runs while the rest is torn down.
  std::optional<dds::Reader<msg::Command>> command_;
  std::optional<dds::Reader<msg::DiagnosticArray>> status_;
  std::optional<dds::Reader<msg::Command>> paired_command_;
};

}  // namespace vtt::bench
