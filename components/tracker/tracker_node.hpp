#pragma once
/// The tracker process: TrackerLoop behind DDS (topics: tracker_topics.hpp).
///
/// Threads: run() ticks the loop when the pose callback wakes it (at the latest every
/// millisecond) and publishes commands, markers and status; the tube and pose readers' callbacks
/// (vendor threads) only store the newest sample. One mutex guards the loop.
#include <atomic>
#include <condition_variable>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <string>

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

 private:
  /// The loop's status plus the intake's keys. Precondition: mutex_ held.
  msg::DiagnosticArray status(std::int64_t now_ns) const;
  /// Returns when a pose arrived since the last call, or after 1 ms.
  void wait_for_pose();

  NodeSettings settings_;
  std::string node_name_;
  std::mutex mutex_;              // guards loop_, intake_, pending_ and pose_arrived_
  std::condition_variable wake_;  // the pose callback wakes run()
  bool pose_arrived_ = false;
  TrackerLoop loop_;
  TubeIntake intake_;                 // refuses a tube before loop_ sees it (tube_intake.hpp)
  std::vector<std::string> pending_;  // log lines from the callbacks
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
