#include "ros2/graph/node_graph.hpp"

#include <algorithm>

namespace vtt::ros2 {
namespace {

void add_unique(std::vector<msg::Gid>& list, const msg::Gid& gid) {
  if (std::find(list.begin(), list.end(), gid) == list.end()) {
    list.push_back(gid);
  }
}

}  // namespace

dds::QosProfile discovery_qos() {
  dds::QosProfile q;
  q.reliability = dds::Reliability::kReliable;
  q.durability = dds::Durability::kTransientLocal;
  q.history = dds::HistoryKind::kKeepLast;
  q.history_depth = 1;
  return q;
}

msg::Gid to_gid(const dds::Guid& guid) {
  msg::Gid gid;
  std::copy(guid.begin(), guid.end(), gid.data.begin());
  return gid;
}

NodeGraph::NodeGraph(dds::Participant& participant)
    : writer_(participant.create_writer<msg::ParticipantEntitiesInfo>(
          kDiscoveryTopic, discovery_qos(), {}, dds::TopicNaming::kRaw)) {
  info_.gid = to_gid(participant.guid());
  msg::NodeEntitiesInfo node;
  node.node_namespace = participant.node_namespace();
  node.node_name = participant.node_name();
  info_.node_entities_info_seq.push_back(std::move(node));
  const std::lock_guard lock(mutex_);
  publish_locked();
}

void NodeGraph::add_writer(const dds::Guid& guid) {
  const std::lock_guard lock(mutex_);
  add_unique(info_.node_entities_info_seq.front().writer_gid_seq, to_gid(guid));
  publish_locked();
}

void NodeGraph::add_reader(const dds::Guid& guid) {
  const std::lock_guard lock(mutex_);
  add_unique(info_.node_entities_info_seq.front().reader_gid_seq, to_gid(guid));
  publish_locked();
}

void NodeGraph::remove(const dds::Guid& guid) {
  const std::lock_guard lock(mutex_);
  const msg::Gid gid = to_gid(guid);
  auto& node = info_.node_entities_info_seq.front();
  std::erase(node.reader_gid_seq, gid);
  std::erase(node.writer_gid_seq, gid);
  publish_locked();
}

msg::ParticipantEntitiesInfo NodeGraph::state() const {
  const std::lock_guard lock(mutex_);
  return info_;
}

// The whole state every time (KEEP_LAST 1 keeps only the latest for late joiners).
void NodeGraph::publish_locked() { writer_.write(info_); }

}  // namespace vtt::ros2
