#pragma once
/// The tracker process: TrackerLoop behind DDS (topics: tracker_topics.hpp).
///
/// Threads: the pose callback (a vendor delivery thread) runs the cycle for its pose and writes
/// the command at once, as a ping-pong echo answers from its callback: handing the pose to
/// another thread costs a wake-up (BENCHMARKS.md, "command from the pose callback"). run()
/// ticks the loop every millisecond for its own clock (pose timeout, a pose that came before
/// its tube or too late for a command one period after it, of which it takes the newest), the
/// stop flag and the status, and publishes markers, status and log lines; the
/// tube callback only hands the tube to the loop. One mutex (mutex_) guards the loop and the
/// intake, so the tracker's logic runs on one thread at a time whichever thread calls it, and
/// each thread sees the state the previous one left (the mutex orders them). Commands leave in
/// the order they were computed (hand-over-hand to write_mutex_, see send()).
#include <atomic>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "config/node_identity.hpp"
#include "core/scenario/scenario.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "ros2/graph/node_graph.hpp"
#include "tracker/node_settings.hpp"
#include "tracker/tracker_loop.hpp"
#include "tracker/tube_intake.hpp"

namespace vtt::tracker_node {

class TrackerNode {
 public:
  /// Creates the participant and every endpoint. Throws std::runtime_error when DDS refuses,
  /// vtt::config::ConfigError for a bad QoS file, std::invalid_argument for bad settings.
  TrackerNode(const dds::ParticipantOptions& participant, const config::NodeIdentity& identity,
              const NodeSettings& settings, const Scenario& scenario);
  ~TrackerNode();
  TrackerNode(const TrackerNode&) = delete;
  TrackerNode& operator=(const TrackerNode&) = delete;

  /// Runs until `stop` (exit 0) or max_run_time_s (exit 0 if the goal was reached, else 1).
  int run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err);

  /// The node's participant and graph, for endpoints made outside the class (its /rosout writer,
  /// ros2/graph/rosout_log.hpp).
  dds::Participant& participant() { return participant_; }
  ros2::NodeGraph& graph() { return graph_; }

 private:
  /// The loop's status plus the intake's keys. Precondition: mutex_ held.
  msg::DiagnosticArray status(std::int64_t now_ns) const;
  /// The pose callback: the loop's cycle for this pose, its command written before returning.
  void on_pose(const msg::StateEnclosure& pose);
  /// Writes `command` (if any) after the loop's lock is released, in the order of computation:
  /// takes write_mutex_ before releasing `loop_lock` (a lock on mutex_).
  void send(std::unique_lock<std::mutex>& loop_lock, const std::optional<msg::Command>& command);
  /// Moves a tick's log lines and warnings to pending_ for run() to print. Precondition: mutex_.
  void keep_log(TickOutput& tick);

  NodeSettings settings_;
  std::string node_name_;
  std::mutex mutex_;        // guards loop_, intake_, pending_, pending_warnings_ and failure_
  std::mutex write_mutex_;  // held while a command is written; taken before mutex_ is released
  TrackerLoop loop_;
  TubeIntake intake_;                          // refuses a tube before loop_ sees it
  std::vector<std::string> pending_;           // log lines from the callbacks
  std::vector<std::string> pending_warnings_;  // warnings from the callbacks
  std::optional<std::string> failure_;         // the pose callback failed: run() exits 1
  dds::QosProfiles qos_;
  dds::Participant participant_;
  ros2::NodeGraph graph_;  // ros_discovery_info: `ros2 node info` lists every endpoint below
  dds::Writer<msg::Command> command_;
  dds::Writer<msg::MarkerArray> markers_;
  dds::Writer<msg::DiagnosticArray> status_;
  // Last: destroyed first, so no callback runs while the rest is torn down.
  std::optional<dds::Reader<msg::Tube>> tube_;
  std::optional<dds::Reader<msg::StateEnclosure>> pose_;
};

}  // namespace vtt::tracker_node
