#include "ros2/bag/qos_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <chrono>
#include <stdexcept>

namespace vtt::ros2 {
namespace {

constexpr std::int64_t kInfiniteSec = 9223372036;  // RMW_DURATION_INFINITE.sec
constexpr std::int64_t kInfiniteNsec = 854775807;  // RMW_DURATION_INFINITE.nsec
constexpr std::int32_t kDefaultDepth = 10;         // rclcpp's default history depth

YAML::Node duration_node(const dds::OptionalDuration& d) {
  YAML::Node node;
  if (!d) {
    node["sec"] = kInfiniteSec;
    node["nsec"] = kInfiniteNsec;
  } else {
    const auto ns = d->count();
    node["sec"] = ns / 1'000'000'000;
    node["nsec"] = ns % 1'000'000'000;
  }
  return node;
}

dds::OptionalDuration parse_duration(const YAML::Node& node, const std::string& where) {
  if (!node || !node["sec"] || !node["nsec"]) {
    throw std::invalid_argument(where + ": expected {sec, nsec}");
  }
  const auto sec = node["sec"].as<std::int64_t>();
  const auto nsec = node["nsec"].as<std::int64_t>();
  if ((sec == kInfiniteSec && nsec == kInfiniteNsec) || (sec == 0 && nsec == 0) ||
      sec >= kInfiniteSec) {
    return std::nullopt;  // infinite, or unspecified (the rmw default, infinite too)
  }
  return std::chrono::nanoseconds(sec * 1'000'000'000 + nsec);
}

// Policies as strings (version 9) or as rmw enum integers (older bags).
std::string policy(const YAML::Node& node, const std::string& where,
                   const std::vector<std::string>& by_int) {
  if (!node) {
    throw std::invalid_argument(where + ": missing");
  }
  auto text = node.as<std::string>();
  if (!text.empty() && std::isdigit(static_cast<unsigned char>(text[0])) != 0) {
    const auto index = static_cast<std::size_t>(std::stoul(text));
    if (index >= by_int.size()) {
      throw std::invalid_argument(where + ": unknown value " + text);
    }
    return by_int[index];
  }
  return text;
}

dds::QosProfile parse_one(const YAML::Node& node, const std::string& where) {
  dds::QosProfile q;
  const auto history = policy(node["history"], where + ".history",
                              {"system_default", "keep_last", "keep_all", "unknown"});
  if (history == "keep_all") {
    q.history = dds::HistoryKind::kKeepAll;
  } else {
    q.history = dds::HistoryKind::kKeepLast;
    const auto depth = node["depth"] ? node["depth"].as<std::int32_t>() : 0;
    q.history_depth = depth > 0 ? depth : kDefaultDepth;
  }
  const auto reliability = policy(node["reliability"], where + ".reliability",
                                  {"system_default", "reliable", "best_effort", "unknown"});
  // system_default: what a DDS writer defaults to (reliable, volatile).
  if (reliability != "reliable" && reliability != "best_effort" &&
      reliability != "system_default") {
    throw std::invalid_argument(where + ".reliability: '" + reliability + "'");
  }
  q.reliability =
      reliability == "best_effort" ? dds::Reliability::kBestEffort : dds::Reliability::kReliable;
  const auto durability = policy(node["durability"], where + ".durability",
                                 {"system_default", "transient_local", "volatile", "unknown"});
  if (durability != "transient_local" && durability != "volatile" &&
      durability != "system_default") {
    throw std::invalid_argument(where + ".durability: '" + durability + "'");
  }
  q.durability = durability == "transient_local" ? dds::Durability::kTransientLocal
                                                 : dds::Durability::kVolatile;
  q.deadline = parse_duration(node["deadline"], where + ".deadline");
  q.lifespan = parse_duration(node["lifespan"], where + ".lifespan");
  const auto liveliness =
      policy(node["liveliness"], where + ".liveliness",
             {"system_default", "automatic", "manual_by_node", "manual_by_topic"});
  q.liveliness = liveliness == "manual_by_topic" ? dds::Liveliness::kManualByTopic
                                                 : dds::Liveliness::kAutomatic;
  q.liveliness_lease =
      parse_duration(node["liveliness_lease_duration"], where + ".liveliness_lease_duration");
  return q;
}

}  // namespace

std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& offers) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& [q, history_known] : offers) {
    YAML::Node node;
    if (history_known) {
      node["history"] = q.history == dds::HistoryKind::kKeepAll ? "keep_all" : "keep_last";
      node["depth"] = q.history == dds::HistoryKind::kKeepAll ? 0 : q.history_depth;
    } else {
      node["history"] = "unknown";
      node["depth"] = 0;
    }
    node["reliability"] = q.reliability == dds::Reliability::kReliable ? "reliable" : "best_effort";
    node["durability"] =
        q.durability == dds::Durability::kTransientLocal ? "transient_local" : "volatile";
    node["deadline"] = duration_node(q.deadline);
    node["lifespan"] = duration_node(q.lifespan);
    node["liveliness"] =
        q.liveliness == dds::Liveliness::kManualByTopic ? "manual_by_topic" : "automatic";
    node["liveliness_lease_duration"] = duration_node(q.liveliness_lease);
    node["avoid_ros_namespace_conventions"] = false;
    list.push_back(node);
  }
  return YAML::Dump(list);
}

std::vector<dds::QosProfile> parse_offered_qos_profiles(std::string_view yaml) {
  std::vector<dds::QosProfile> profiles;
  if (yaml.empty()) {
    return profiles;
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("offered_qos_profiles: ") + e.what());
  }
  if (!root.IsSequence()) {
    throw std::invalid_argument("offered_qos_profiles: expected a sequence");
  }
  for (std::size_t i = 0; i < root.size(); ++i) {
    const std::string where = "offered_qos_profiles[" + std::to_string(i) + "]";
    try {
      profiles.push_back(parse_one(root[i], where));
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
  return profiles;
}

}  // namespace vtt::ros2
