#pragma once
/// What makes `ros2 node list` / `ros2 node info` see a vtt process as a ROS 2 node: the
/// participant publishes `ros_discovery_info` (raw DDS topic, rmw_dds_common's
/// ParticipantEntitiesInfo; RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1) listing its node (name,
/// namespace) with the GUIDs of the node's readers and writers, the whole state again whenever
/// it changes (rmw_dds_common's GraphCache rules).
///
/// A node class owns one next to its participant and registers each endpoint it creates:
///   vtt::dds::Participant participant(options);
///   vtt::ros2::NodeGraph graph(participant);
///   auto tube = participant.create_writer<vtt::msg::Tube>("/vtt/tube", qos);
///   graph.add(tube);
#include <mutex>
#include <optional>

#include "dds/messages/standard.hpp"
#include "dds/transport/participant.hpp"

namespace vtt::ros2 {

/// The DDS topic ROS 2 uses for the graph (no "rt/" prefix).
inline constexpr std::string_view kDiscoveryTopic = "ros_discovery_info";

/// rmw_dds_common's QoS for ros_discovery_info.
dds::QosProfile discovery_qos();

/// A Gid from a GUID (16 bytes in Iron and later).
msg::Gid to_gid(const dds::Guid& guid);

class NodeGraph {
 public:
  /// Creates the ros_discovery_info writer on `participant` and publishes the node
  /// (participant.node_name() in participant.node_namespace()) with no endpoints yet.
  /// `participant` must outlive this object. Throws like Participant::create_writer.
  explicit NodeGraph(dds::Participant& participant);

  template <class T>
  void add(const dds::Writer<T>& writer) {
    add_writer(writer.guid());
  }
  template <class T>
  void add(const dds::Reader<T>& reader) {
    add_reader(reader.guid());
  }
  /// Registers an endpoint GUID of this node and republishes. Adding one twice is harmless.
  void add_writer(const dds::Guid& guid);
  void add_reader(const dds::Guid& guid);
  /// Removes an endpoint (e.g. before destroying it) and republishes; unknown GUIDs are ignored.
  void remove(const dds::Guid& guid);

  /// The state last published.
  msg::ParticipantEntitiesInfo state() const;
  /// Remote ros_discovery_info readers matched (ROS 2 daemons, other nodes, vtt_ros).
  std::int32_t matched_count() const { return writer_.matched_count(); }

 private:
  void publish_locked();

  mutable std::mutex mutex_;
  msg::ParticipantEntitiesInfo info_;
  dds::Writer<msg::ParticipantEntitiesInfo> writer_;
};

}  // namespace vtt::ros2
