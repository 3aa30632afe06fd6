#pragma once
// What vtt_ros sees: a transport participant (to read ros_discovery_info and topics) and a
// Cyclone graph participant (the builtin discovery topics), both left out of what is shown.
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dds/transport/dds_graph.hpp"
#include "dds/transport/participant.hpp"
#include "ros2/graph/ros_graph.hpp"

namespace vtt::ros_cli {

class GraphSession {
 public:
  /// Joins the domain of `options`; throws std::runtime_error when a vendor refuses.
  explicit GraphSession(const dds::ParticipantOptions& options);

  /// Waits `spin` for discovery (returns earlier once `ready` holds on the graph), then returns
  /// the ROS view of what was discovered.
  template <class Ready>
  ros2::RosGraph discover(std::chrono::duration<double> spin, Ready ready) {
    const auto deadline = std::chrono::steady_clock::now() + spin;
    ros2::RosGraph graph = view();
    while (std::chrono::steady_clock::now() < deadline && !ready(graph)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      graph = view();
    }
    return graph;
  }
  ros2::RosGraph discover(std::chrono::duration<double> spin) {
    return discover(spin, [](const ros2::RosGraph&) { return false; });
  }
  ros2::RosGraph view() const;
  dds::GraphSnapshot snapshot() const { return graph_.snapshot(); }

  dds::Participant& participant() { return participant_; }

 private:
  dds::Participant participant_;
  dds::DdsGraph graph_;
  mutable std::mutex mutex_;
  std::map<dds::Guid, msg::ParticipantEntitiesInfo> infos_;
  dds::Reader<msg::ParticipantEntitiesInfo> discovery_;
};

/// The QoS ros2cli and rosbag2 request for a topic: RELIABLE only if every publisher offers it,
/// TRANSIENT_LOCAL only if every publisher offers it (so all of them match), default otherwise.
dds::QosProfile adapt_to_offers(const std::vector<dds::DiscoveredEndpoint>& writers);

/// "/vtt/tube" or "vtt/tube" -> "rt/vtt/tube". Throws std::invalid_argument for a bad name.
std::string dds_topic_of(const std::string& ros_topic);

}  // namespace vtt::ros_cli
