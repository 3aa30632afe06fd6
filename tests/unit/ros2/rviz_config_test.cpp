// config/rviz/vtt.rviz: parses, fixed frame "map", every display subscribes to a topic vtt
// publishes with QoS that matches the publisher's profile in config/qos/vtt.yaml (rviz would
// otherwise show nothing, silently), the planner's marker namespaces are all listed, and the
// 2D Goal Pose tool publishes the planner's goals.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <string_view>

#include "config/node_identity.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/map_server_interface.hpp"
#include "node/planner_interface.hpp"
#include "node/plant_interface.hpp"
#include "node/tracker_interface.hpp"

namespace vtt::ros2 {
namespace {

const std::string kRoot = VTT_TEST_SOURCE_DIR;

// Topic -> the QoS profile its publisher offers (config/qos/vtt.yaml) and its message type.
struct Offer {
  std::string profile;
  std::string display_class;
};

// The names the nodes publish under in the default namespace, resolved from their (relative)
// topic constants as each node resolves them: the rviz configuration is for one robot in "/".
std::string resolved(std::string_view node, std::string_view topic) {
  return config::NodeIdentity(std::string(node), "/", config::RosArguments{}).resolve_topic(topic);
}

const std::map<std::string, Offer> kOffers = {
    {resolved("planner", planner_node::kMarkersTopic),
     {"markers", "rviz_default_plugins/MarkerArray"}},
    {resolved("tracker", tracker_node::kMarkersTopic),
     {"markers", "rviz_default_plugins/MarkerArray"}},
    {resolved("plant", plant_node::kPoseMidpointTopic), {"default", "rviz_default_plugins/Pose"}},
    {resolved("map_server", map_server_node::kMapTopic), {"map", "rviz_default_plugins/Map"}},
};

TEST(RvizConfig, TopicsAreTheDefaultNamespaceNames) {
  EXPECT_EQ(kOffers.count("/vtt/planner/markers"), 1U);
  EXPECT_EQ(kOffers.count("/vtt/tracker/markers"), 1U);
  EXPECT_EQ(kOffers.count("/vtt/pose_midpoint"), 1U);
  EXPECT_EQ(kOffers.count("/map"), 1U);
}

// rviz's 2D Goal Pose tool publishes where the planner (goal_source: topic) reads its goals, with
// QoS its "goal" reader accepts.
TEST(RvizConfig, TheGoalToolPublishesThePlannersGoals) {
  const YAML::Node root = YAML::LoadFile(kRoot + "/config/rviz/vtt.rviz");
  const auto profiles = dds::load_qos_profiles(kRoot + "/config/qos/vtt.yaml");
  const dds::QosProfile& reader = profiles.at("goal");
  int tools = 0;
  for (const auto& tool : root["Visualization Manager"]["Tools"]) {
    if (tool["Class"].as<std::string>() != "rviz_default_plugins/SetGoal") continue;
    ++tools;
    EXPECT_EQ(tool["Topic"]["Value"].as<std::string>(),
              resolved("planner", planner_node::kGoalTopic));
    // The tool offers; the planner's reader must not ask for more.
    const bool reliable = tool["Topic"]["Reliability Policy"].as<std::string>() == "Reliable";
    EXPECT_TRUE(reliable || reader.reliability == dds::Reliability::kBestEffort);
    EXPECT_EQ(reader.durability, dds::Durability::kVolatile);
  }
  EXPECT_EQ(tools, 1);
}

// A request matches an offer unless it asks for more (ros2-interop.md's compatibility rules).
bool compatible(const YAML::Node& topic, const dds::QosProfile& offer) {
  const auto reliability = topic["Reliability Policy"].as<std::string>();
  const auto durability = topic["Durability Policy"].as<std::string>();
  const bool reliable_ok =
      reliability == "Best Effort" || offer.reliability == dds::Reliability::kReliable;
  const bool durable_ok =
      durability == "Volatile" || offer.durability == dds::Durability::kTransientLocal;
  return reliable_ok && durable_ok;
}

TEST(RvizConfig, DisplaysMatchVttTopicsAndQos) {
  const YAML::Node root = YAML::LoadFile(kRoot + "/config/rviz/vtt.rviz");
  const YAML::Node manager = root["Visualization Manager"];
  EXPECT_EQ(manager["Global Options"]["Fixed Frame"].as<std::string>(), "map");
  const auto profiles = dds::load_qos_profiles(kRoot + "/config/qos/vtt.yaml");
  std::set<std::string> seen;
  for (const auto& display : manager["Displays"]) {
    if (!display["Topic"]) {
      continue;
    }
    const auto topic = display["Topic"]["Value"].as<std::string>();
    const auto it = kOffers.find(topic);
    ASSERT_NE(it, kOffers.end()) << "display on a topic vtt does not publish: " << topic;
    EXPECT_EQ(display["Class"].as<std::string>(), it->second.display_class) << topic;
    EXPECT_TRUE(compatible(display["Topic"], profiles.at(it->second.profile))) << topic;
    EXPECT_TRUE(display["Enabled"].as<bool>()) << topic;
    seen.insert(topic);
  }
  EXPECT_EQ(seen.size(), kOffers.size());
}

TEST(RvizConfig, PlannerAndTrackerNamespacesAreListed) {
  const YAML::Node root = YAML::LoadFile(kRoot + "/config/rviz/vtt.rviz");
  std::map<std::string, std::set<std::string>> namespaces;
  for (const auto& display : root["Visualization Manager"]["Displays"]) {
    if (display["Namespaces"]) {
      for (const auto& ns : display["Namespaces"]) {
        namespaces[display["Topic"]["Value"].as<std::string>()].insert(ns.first.as<std::string>());
      }
    }
  }
  EXPECT_EQ(
      namespaces["/vtt/planner/markers"],
      (std::set<std::string>{"workspace", "obstacles", "goal", "initial", "tube", "tube_centres"}));
  EXPECT_EQ(namespaces["/vtt/tracker/markers"],
            (std::set<std::string>{"pose_enclosure", "reference", "horizon_enclosure"}));
}

}  // namespace
}  // namespace vtt::ros2
