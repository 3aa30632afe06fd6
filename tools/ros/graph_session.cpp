#include "tools/ros/graph_session.hpp"

#include <thread>

#include "dds/transport/topic_name.hpp"
#include "ros2/graph/node_graph.hpp"

namespace vtt::ros_cli {

GraphSession::GraphSession(const dds::ParticipantOptions& options)
    : participant_(options),
      graph_(options),
      discovery_(participant_.create_reader<msg::ParticipantEntitiesInfo>(
          ros2::kDiscoveryTopic, ros2::discovery_qos(),
          [this](const msg::ParticipantEntitiesInfo& info, const dds::SampleInfo&) {
            const std::lock_guard lock(mutex_);
            dds::Guid gid{};
            std::copy(info.gid.data.begin(), info.gid.data.end(), gid.begin());
            infos_[gid] = info;  // the whole state of that participant: the latest wins
          },
          {}, dds::TopicNaming::kRaw)) {
  graph_.ignore(participant_.guid());
}

ros2::RosGraph GraphSession::view() const {
  const dds::GraphSnapshot snapshot = graph_.snapshot();
  std::vector<msg::ParticipantEntitiesInfo> infos;
  {
    const std::lock_guard lock(mutex_);
    for (const auto& entry : infos_) {
      infos.push_back(entry.second);
    }
  }
  return ros2::make_ros_graph(snapshot, infos);
}

dds::QosProfile adapt_to_offers(const std::vector<dds::DiscoveredEndpoint>& writers) {
  dds::QosProfile q;  // ROS 2 default: KEEP_LAST 10, RELIABLE, VOLATILE
  if (writers.empty()) {
    return q;
  }
  bool all_reliable = true;
  bool all_transient_local = true;
  for (const auto& w : writers) {
    all_reliable = all_reliable && w.qos.reliability == dds::Reliability::kReliable;
    all_transient_local =
        all_transient_local && w.qos.durability == dds::Durability::kTransientLocal;
  }
  q.reliability = all_reliable ? dds::Reliability::kReliable : dds::Reliability::kBestEffort;
  q.durability =
      all_transient_local ? dds::Durability::kTransientLocal : dds::Durability::kVolatile;
  return q;
}

std::string dds_topic_of(const std::string& ros_topic) {
  return dds::ros_topic_to_dds(ros_topic, "vtt_ros", "/");
}

}  // namespace vtt::ros_cli
