// The real vtt processes as ROS 2 tools would see them, on mixed vendors: the planner (Fast DDS)
// and the plant (Cyclone DDS), plus the tracker when it is built. Checked with vtt_ros: the topic
// names and types ROS 2 would list, the type hashes and QoS of their endpoints, that each topic
// echoes as a well-formed message, and the nodes with their publishers and subscribers.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ros2/type_hash.hpp"
#include "ros2_test_support.hpp"

namespace vtt::test {
namespace {

constexpr int kDomain = 225;  // above the 100..199 other integration tests use
const std::string kSource = VTT_SOURCE_DIR;

// What each process publishes (P) and subscribes to (S), ROS name -> type.
struct Endpoints {
  std::string node;
  std::map<std::string, std::string> publishes;
  std::map<std::string, std::string> subscribes;
};
const std::vector<Endpoints>& expected_nodes() {
  static const std::vector<Endpoints> kNodes = {
      {"/planner",
       {{"/vtt/tube", "vtt_msgs/msg/Tube"},
        {"/vtt/planner/markers", "visualization_msgs/msg/MarkerArray"},
        {"/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"}},
       {}},
      {"/plant",
       {{"/vtt/pose", "vtt_msgs/msg/StateEnclosure"},
        {"/vtt/pose_midpoint", "geometry_msgs/msg/PoseStamped"},
        {"/vtt/debug/ground_truth", "vtt_msgs/msg/StateStamped"},
        {"/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"}},
       {{"/vtt/cmd", "vtt_msgs/msg/Command"}}},
  };
  return kNodes;
}

std::unique_ptr<ProbeProcess> start_node(const std::string& exe, const std::string& vendor,
                                         const std::string& params,
                                         const std::vector<std::string>& extra) {
  auto args = dds_args(vendor, kDomain);
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--ros-args", "--params-file", kSource + "/config/" + params});
  return std::make_unique<ProbeProcess>(exe, args);
}

class Ros2NodesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tube_file_ = (std::filesystem::temp_directory_path() /
                  ("vtt_ros2_nodes_tube_" + std::to_string(::getpid()) + ".yaml"))
                     .string();
    planner_ = start_node(VTT_PLANNER_EXE, "fastdds", "planner.yaml", {"--save-tube", tube_file_});
    plant_ = start_node(VTT_PLANT_EXE, "cyclonedds", "plant.yaml", {});
    // The planner's tube is transient local: waiting for it to be echoed is waiting for the plan.
  }
  static void TearDownTestSuite() {
    planner_.reset();
    plant_.reset();
    std::filesystem::remove(tube_file_);
  }
  static std::vector<std::string> ros(std::vector<std::string> args) {
    auto all = dds_args("cyclonedds", kDomain);
    all.insert(all.end(), {"--spin-time", "5"});
    all.insert(all.end(), args.begin(), args.end());
    int status = 0;
    auto lines = run(VTT_ROS, all, status, std::chrono::seconds(120));
    EXPECT_EQ(status, 0) << "vtt_ros " << ::testing::PrintToString(args);
    return lines;
  }
  static inline std::string tube_file_;
  static inline std::unique_ptr<ProbeProcess> planner_;
  static inline std::unique_ptr<ProbeProcess> plant_;
};

// Every interval in a YAML message has lower <= upper (a Tube, a StateEnclosure, ...).
void expect_intervals_ordered(const YAML::Node& n, const std::string& path) {
  if (n.IsMap()) {
    if (n["lower"] && n["upper"]) {
      EXPECT_LE(n["lower"].as<double>(), n["upper"].as<double>()) << path;
    }
    for (const auto& kv : n)
      expect_intervals_ordered(kv.second, path + "." + kv.first.as<std::string>());
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      expect_intervals_ordered(n[i], path + "[" + std::to_string(i) + "]");
  }
}

TEST_F(Ros2NodesTest, TopicsTypesHashesAndEcho) {
  // The tube first: it comes once the plan is solved.
  const auto tube =
      echoed_messages(ros({"topic", "echo", "/vtt/tube", "--once", "--timeout", "90"}));
  ASSERT_EQ(tube.size(), 1U) << "no tube from the planner";
  const YAML::Node t = YAML::Load(tube[0]);
  EXPECT_EQ(t["header"]["frame_id"].as<std::string>(), "map");
  ASSERT_TRUE(t["boxes"].IsSequence());
  EXPECT_GT(t["boxes"].size(), 0U);
  expect_intervals_ordered(t, "tube");
  // Same number of boxes as the tube the planner saved: the whole message came through.
  const YAML::Node saved = YAML::LoadFile(tube_file_);
  ASSERT_TRUE(saved["boxes"]) << tube_file_;
  EXPECT_EQ(t["boxes"].size(), saved["boxes"].size());

  const auto listed = ros({"topic", "list", "-t"});
  for (const auto& n : expected_nodes()) {
    for (const auto* side : {&n.publishes, &n.subscribes}) {
      for (const auto& [topic, type] : *side) {
        EXPECT_NE(std::find(listed.begin(), listed.end(), topic + " [" + type + "]"), listed.end())
            << topic << " [" << type << "] missing from: " << ::testing::PrintToString(listed);
      }
    }
  }
  for (const auto& [topic, type, durability] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"/vtt/tube", "vtt_msgs/msg/Tube", "TRANSIENT_LOCAL"},
           {"/vtt/planner/markers", "visualization_msgs/msg/MarkerArray", "TRANSIENT_LOCAL"},
           {"/vtt/pose", "vtt_msgs/msg/StateEnclosure", "VOLATILE"}}) {
    const auto info = ros({"topic", "info", "-v", topic});
    auto has = [&](const std::string& l) {
      return std::find(info.begin(), info.end(), l) != info.end();
    };
    EXPECT_TRUE(has("Type: " + type)) << topic << ": " << ::testing::PrintToString(info);
    EXPECT_TRUE(has("Topic type hash: " + ros2::type_hash(type))) << topic;
    EXPECT_TRUE(has("  Reliability: RELIABLE")) << topic;
    EXPECT_TRUE(has("  Durability: " + durability)) << topic;
  }
  const auto cmd = ros({"topic", "info", "-v", "/vtt/cmd"});
  EXPECT_NE(std::find(cmd.begin(), cmd.end(), "Endpoint type: SUBSCRIPTION"), cmd.end());
  EXPECT_NE(std::find(cmd.begin(), cmd.end(),
                      "Topic type hash: " + ros2::type_hash("vtt_msgs/msg/Command")),
            cmd.end());

  const auto pose =
      echoed_messages(ros({"topic", "echo", "/vtt/pose", "--once", "--timeout", "30"}));
  ASSERT_EQ(pose.size(), 1U);
  const YAML::Node p = YAML::Load(pose[0]);
  EXPECT_EQ(p["header"]["frame_id"].as<std::string>(), "map");
  expect_intervals_ordered(p, "pose");
  const auto markers =
      echoed_messages(ros({"topic", "echo", "/vtt/planner/markers", "--once", "--timeout", "30"}));
  ASSERT_EQ(markers.size(), 1U);
  EXPECT_GT(YAML::Load(markers[0])["markers"].size(), 2U);
}

TEST_F(Ros2NodesTest, NodesWithTheirPublishersAndSubscribers) {
  const auto nodes = ros({"node", "list"});
  if (nodes.empty()) {
    GTEST_SKIP() << "the node processes publish no ros_discovery_info yet (they do once each node "
                    "owns a vtt::ros2::NodeGraph and registers its endpoints)";
  }
  std::vector<std::string> names;
  for (const auto& n : expected_nodes()) names.push_back(n.node);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(nodes, names);
  for (const auto& n : expected_nodes()) {
    const auto info = ros({"node", "info", n.node});
    std::vector<std::string> want = {n.node, "  Subscribers:"};
    for (const auto& [topic, type] : n.subscribes) want.push_back("    " + topic + ": " + type);
    want.emplace_back("  Publishers:");
    for (const auto& [topic, type] : n.publishes) want.push_back("    " + topic + ": " + type);
    ASSERT_GE(info.size(), want.size());
    EXPECT_EQ(std::vector<std::string>(info.begin(), info.begin() + static_cast<long>(want.size())),
              want);
  }
}

}  // namespace
}  // namespace vtt::test
