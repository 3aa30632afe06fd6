#include "ros2/graph/ros_graph.hpp"

#include <algorithm>

namespace vtt::ros2 {
namespace {

dds::Guid guid_of(const msg::Gid& gid) {
  dds::Guid g{};
  std::copy(gid.data.begin(), gid.data.end(), g.begin());
  return g;
}

bool contains(const std::vector<msg::Gid>& list, const dds::Guid& guid) {
  return std::any_of(list.begin(), list.end(),
                     [&](const msg::Gid& g) { return guid_of(g) == guid; });
}

// The value of `key` in ROS 2's "k1=v1;k2=v2;" USER_DATA, if present.
std::optional<std::string> user_data_value(const std::string& user_data, const std::string& key) {
  const std::string items = ";" + user_data;
  const auto at = items.find(";" + key + "=");
  if (at == std::string::npos) {
    return std::nullopt;
  }
  const auto begin = at + key.size() + 2;
  return items.substr(begin, items.find(';', begin) - begin);
}

}  // namespace

std::string RosNode::full_name() const {
  return node_namespace == "/" ? "/" + name : node_namespace + "/" + name;
}

std::map<std::string, std::set<std::string>> RosGraph::topics() const {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& e : endpoints) {
    out[e.topic].insert(e.type);
  }
  return out;
}

const RosNode* RosGraph::find_node(std::string_view full_name) const {
  for (const auto& n : nodes) {
    if (n.full_name() == full_name) {
      return &n;
    }
  }
  return nullptr;
}

std::vector<RosEndpoint> RosGraph::endpoints_on(std::string_view topic) const {
  std::vector<RosEndpoint> out;
  std::copy_if(endpoints.begin(), endpoints.end(), std::back_inserter(out),
               [&](const RosEndpoint& e) { return e.topic == topic; });
  return out;
}

std::optional<std::string> dds_topic_to_ros(std::string_view dds_topic) {
  if (!dds_topic.starts_with("rt/")) {
    return std::nullopt;
  }
  return std::string(dds_topic.substr(2));
}

std::string dds_type_to_ros(std::string_view dds_type) {
  const auto marker = dds_type.find("::dds_::");
  if (marker == std::string_view::npos || !dds_type.ends_with("_")) {
    return std::string(dds_type);
  }
  std::string out = std::string(dds_type.substr(0, marker)) +
                    "::" + std::string(dds_type.substr(marker + 8, dds_type.size() - marker - 9));
  for (auto at = out.find("::"); at != std::string::npos; at = out.find("::", at + 1)) {
    out.replace(at, 2, "/");
  }
  return out;
}

bool is_hidden_name(std::string_view name) {
  return name.starts_with("_") || name.find("/_") != std::string_view::npos;
}

RosGraph make_ros_graph(const dds::GraphSnapshot& snapshot,
                        const std::vector<msg::ParticipantEntitiesInfo>& infos) {
  RosGraph graph;
  for (const auto& info : infos) {
    const dds::Guid participant = guid_of(info.gid);
    const auto alive =
        std::find_if(snapshot.participants.begin(), snapshot.participants.end(),
                     [&](const dds::DiscoveredParticipant& p) { return p.guid == participant; });
    if (alive == snapshot.participants.end()) {
      continue;
    }
    for (const auto& n : info.node_entities_info_seq) {
      RosNode node;
      node.name = n.node_name;
      node.node_namespace = n.node_namespace;
      node.enclave = user_data_value(alive->user_data, "enclave").value_or("");
      graph.nodes.push_back(std::move(node));
    }
  }
  for (const auto& e : snapshot.endpoints) {
    const auto topic = dds_topic_to_ros(e.dds_topic);
    if (!topic) {
      continue;
    }
    RosEndpoint r;
    r.topic = *topic;
    r.type = dds_type_to_ros(e.dds_type);
    r.type_hash = user_data_value(e.user_data, "typehash").value_or("");
    r.is_writer = e.is_writer;
    r.guid = e.guid;
    r.qos = e.qos;
    for (const auto& info : infos) {
      for (const auto& n : info.node_entities_info_seq) {
        if (contains(e.is_writer ? n.writer_gid_seq : n.reader_gid_seq, e.guid)) {
          r.node_name = n.node_name;
          r.node_namespace = n.node_namespace;
          for (auto& node : graph.nodes) {
            if (node.name == n.node_name && node.node_namespace == n.node_namespace) {
              (e.is_writer ? node.publishers : node.subscribers).push_back(r);
            }
          }
        }
      }
    }
    graph.endpoints.push_back(std::move(r));
  }
  std::sort(graph.nodes.begin(), graph.nodes.end(),
            [](const RosNode& a, const RosNode& b) { return a.full_name() < b.full_name(); });
  return graph;
}

}  // namespace vtt::ros2
