#pragma once
/// The plant process: PlantController behind DDS (topics: plant_topics.hpp).
///
/// Threads: run() owns the simulation clock, publishing the ground truth, the pose enclosure and
/// the status on their periods; the command reader's callbacks (a vendor thread) judge and
/// schedule commands at their arrival time. Both lock one mutex around the controller, whose
/// calls are short (closed-form integration; the validated re-check of a command against the
/// tube, tube_check.hpp, takes tens of microseconds). A tube sample is converted outside the
/// lock (it may have 10^6 boxes) and installed under it.
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <string>

#include "config/node_identity.hpp"
#include "core/scenario/scenario.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "plant/plant_controller.hpp"
#include "plant/plant_settings.hpp"
#include "plant/plant_status.hpp"
#include "ros2/graph/node_graph.hpp"

namespace vtt::plant_node {

/// Exit statuses of run() (the launcher passes them on with on_exit: shutdown).
inline constexpr int kExitGoalReached = 0;
inline constexpr int kExitGoalNotReached = 1;

class PlantNode {
 public:
  /// Creates the participant and every endpoint. Throws std::runtime_error when DDS refuses,
  /// vtt::config::ConfigError for a bad QoS file, std::invalid_argument for bad settings.
  PlantNode(const dds::ParticipantOptions& participant, const config::NodeIdentity& identity,
            const PlantSettings& settings, const Scenario& scenario);
  ~PlantNode();
  PlantNode(const PlantNode&) = delete;
  PlantNode& operator=(const PlantNode&) = delete;

  /// Runs until the goal is reached and the linger time has passed (kExitGoalReached), until
  /// max_run_time_s (kExitGoalNotReached), or until `stop` becomes true (kExitGoalReached if
  /// the goal was reached by then, else 0 too: a requested shutdown is a clean exit).
  /// Log lines go to `out` (information) and `err` (warnings).
  int run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err);

  /// The node's participant and graph, for endpoints made outside the class (its /rosout writer,
  /// ros2/graph/rosout_log.hpp).
  dds::Participant& participant() { return participant_; }
  ros2::NodeGraph& graph() { return graph_; }

 private:
  /// When each periodic publication is next due, and the periods [ns].
  struct Schedule {
    std::int64_t truth, pose, status;
    std::int64_t truth_period, pose_period, status_period;
  };

  /// Advances the simulation to `now` and publishes what is due; returns whether the goal is
  /// reached.
  bool tick(std::int64_t now, Schedule& due);
  /// Writes and records the slowest write (a blocking vendor write would show here).
  template <class T>
  void timed_write(dds::Writer<T>& writer, const T& sample);
  std::string timing_text();
  void on_command(const msg::Command& command);
  /// Subscribes to the tube (QoS "tube": reliable, transient local, as the tracker).
  void subscribe_tube(const config::NodeIdentity& identity);
  std::int64_t tube_run_limit();
  void on_silence(Silence cause);
  void publish_status(std::int64_t now_ns);
  void print_events(std::ostream& out, std::ostream& err);

  PlantSettings settings_;
  std::string node_name_;
  std::int64_t epoch_ns_;
  std::mutex mutex_;  // guards controller_, counts_, qos_problem_, tube_run_limit_ns_
  /// A long tube extends max_run_time_s: twice its duration after it arrived (0: no tube yet).
  std::int64_t tube_run_limit_ns_ = 0;
  PlantController controller_;
  PublishCounts counts_;
  std::string qos_problem_;
  dds::QosProfiles qos_;
  dds::Participant participant_;
  ros2::NodeGraph graph_;  // ros_discovery_info: `ros2 node info` lists every endpoint below
  dds::Writer<msg::StateEnclosure> pose_;
  dds::Writer<msg::PoseStamped> midpoint_;
  dds::Writer<msg::StateStamped> truth_;
  dds::Writer<msg::DiagnosticArray> status_;
  // Last: destroyed first, so no callback runs while the rest is torn down.
  std::optional<dds::Reader<msg::Tube>> tube_;
  std::optional<dds::Reader<msg::Command>> command_;
};

}  // namespace vtt::plant_node
