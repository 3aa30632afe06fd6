// node list / node info / topic list / topic info, in ros2cli's output format (Jazzy).
#include <algorithm>
#include <ostream>

#include "tools/ros/commands.hpp"

namespace vtt::ros_cli {
namespace {

std::string duration_text(const dds::OptionalDuration& d) {
  return d ? std::to_string(d->count()) + " nanoseconds" : "Infinite";
}

void print_endpoint(std::ostream& out, const ros2::RosEndpoint& e) {
  const auto& q = e.qos;
  out << "Node name: " << e.node_name << "\n"
      << "Node namespace: " << e.node_namespace << "\n"
      << "Topic type: " << e.type << "\n"
      << "Topic type hash: " << (e.type_hash.empty() ? "INVALID" : e.type_hash) << "\n"
      << "Endpoint type: " << (e.is_writer ? "PUBLISHER" : "SUBSCRIPTION") << "\n"
      << "GID: " << dds::to_string(e.guid) << "\n"
      << "QoS profile:\n"
      << "  Reliability: "
      << (q.reliability == dds::Reliability::kReliable ? "RELIABLE" : "BEST_EFFORT")
      << "\n"
      // History is not part of DDS discovery: ROS 2 shows UNKNOWN for remote endpoints too.
      << "  History (Depth): UNKNOWN\n"
      << "  Durability: "
      << (q.durability == dds::Durability::kTransientLocal ? "TRANSIENT_LOCAL" : "VOLATILE") << "\n"
      << "  Lifespan: " << duration_text(q.lifespan) << "\n"
      << "  Deadline: " << duration_text(q.deadline) << "\n"
      << "  Liveliness: "
      << (q.liveliness == dds::Liveliness::kManualByTopic ? "MANUAL_BY_TOPIC" : "AUTOMATIC") << "\n"
      << "  Liveliness lease duration: " << duration_text(q.liveliness_lease) << "\n\n";
}

void print_endpoints(std::ostream& out, const std::vector<ros2::RosEndpoint>& list) {
  std::vector<std::pair<std::string, std::string>> lines;
  lines.reserve(list.size());
  for (const auto& e : list) {
    lines.emplace_back(e.topic, e.type);
  }
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  for (const auto& [topic, type] : lines) {
    out << "    " << topic << ": " << type << "\n";
  }
}

// Discovery with a target: at least the spin time, then until `found` holds (at most
// kFindTimeout more, since a loaded machine can take seconds), then one more second for the
// remaining endpoints of what was found.
constexpr std::chrono::seconds kFindTimeout{10};

template <class Found>
ros2::RosGraph discover_target(GraphSession& s, const CommonOptions& o, Found found) {
  auto graph = s.discover(std::chrono::duration<double>(o.spin_time_s));
  if (found(graph)) {
    return graph;
  }
  graph = s.discover(kFindTimeout, found);
  if (found(graph)) {
    graph = s.discover(std::chrono::seconds(1));
  }
  return graph;
}

}  // namespace

int dds_endpoints(GraphSession& s, const CommonOptions& o, std::ostream& out) {
  s.discover(std::chrono::duration<double>(o.spin_time_s));
  const auto snapshot = s.snapshot();
  for (const auto& p : snapshot.participants) {
    out << "participant " << dds::to_string(p.guid) << " name=" << p.name
        << " user_data=" << p.user_data << "\n";
  }
  for (const auto& e : snapshot.endpoints) {
    out << (e.is_writer ? "writer " : "reader ") << dds::to_string(e.guid) << " " << e.dds_topic
        << " " << e.dds_type << " user_data=" << e.user_data << "\n";
  }
  return 0;
}

int node_list(GraphSession& s, const CommonOptions& o, std::ostream& out) {
  const auto graph = s.discover(std::chrono::duration<double>(o.spin_time_s));
  std::vector<std::string> names;
  for (const auto& n : graph.nodes) {
    if (o.include_hidden || !ros2::is_hidden_name(n.full_name())) {
      names.push_back(n.full_name());
    }
  }
  std::sort(names.begin(), names.end());
  for (const auto& n : names) {
    out << n << "\n";
  }
  return 0;
}

int node_info(GraphSession& s, const CommonOptions& o, const std::string& node, std::ostream& out) {
  const auto graph =
      discover_target(s, o, [&](const ros2::RosGraph& g) { return g.find_node(node) != nullptr; });
  const ros2::RosNode* n = graph.find_node(node);
  if (n == nullptr) {
    out << "Unable to find node '" << node << "'\n";
    return 1;
  }
  out << n->full_name() << "\n  Subscribers:\n";
  print_endpoints(out, n->subscribers);
  out << "  Publishers:\n";
  print_endpoints(out, n->publishers);
  out << "  Service Servers:\n  Service Clients:\n  Action Servers:\n  Action Clients:\n";
  return 0;
}

int topic_list(GraphSession& s, const CommonOptions& o, bool show_types, std::ostream& out) {
  const auto graph = s.discover(std::chrono::duration<double>(o.spin_time_s));
  for (const auto& [topic, types] : graph.topics()) {
    if (!o.include_hidden && ros2::is_hidden_name(topic)) {
      continue;
    }
    out << topic;
    if (show_types) {
      std::string joined;
      for (const auto& t : types) {
        joined += (joined.empty() ? "" : ", ") + t;
      }
      out << " [" << joined << "]";
    }
    out << "\n";
  }
  return 0;
}

int topic_info(GraphSession& s, const CommonOptions& o, const std::string& topic, bool verbose,
               std::ostream& out) {
  const auto graph = discover_target(
      s, o, [&](const ros2::RosGraph& g) { return !g.endpoints_on(topic).empty(); });
  const auto endpoints = graph.endpoints_on(topic);
  if (endpoints.empty()) {
    out << "Unknown topic '" << topic << "'\n";
    return 1;
  }
  std::set<std::string> types;
  std::vector<ros2::RosEndpoint> publishers;
  std::vector<ros2::RosEndpoint> subscriptions;
  for (const auto& e : endpoints) {
    types.insert(e.type);
    (e.is_writer ? publishers : subscriptions).push_back(e);
  }
  std::string joined;
  for (const auto& t : types) {
    joined += (joined.empty() ? "" : ", ") + t;
  }
  out << "Type: " << joined << "\n\nPublisher count: " << publishers.size() << "\n\n";
  if (verbose) {
    for (const auto& e : publishers) {
      print_endpoint(out, e);
    }
  }
  out << "Subscription count: " << subscriptions.size() << "\n";
  if (verbose) {
    out << "\n";
    for (const auto& e : subscriptions) {
      print_endpoint(out, e);
    }
  }
  return 0;
}

}  // namespace vtt::ros_cli
