// What ROS 2 tools would see of vtt processes, shown with vtt_ros (which applies ROS 2's graph
// rules): two probe nodes on different vendors, one in a namespace, publishing every message type
// vtt carries. Node list/info, topic list/info (type hashes, QoS, GIDs), echo of every topic
// against the values sent, hz. (vtt_bag against live DDS: ros2_bag_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "dds/messages/traits.hpp"
#include "expected_json.hpp"
#include "ros2/interfaces/type_hash.hpp"
#include "ros2_test_support.hpp"
#include "sample_values.hpp"

namespace vtt::test {
namespace {

constexpr int kDomain = 221;  // above the 100..199 other integration tests use

struct TopicSpec {
  std::string topic;
  std::string type;
  std::vector<std::string> json;  // expected values of samples k = 0..3
};

template <class T, class Make>
TopicSpec spec(const std::string& topic, Make make) {
  TopicSpec s{topic, std::string(msg::MessageTraits<T>::kRosName), {}};
  for (int k = 0; k < 4; ++k) {
    s.json.push_back(expected_json(make(k)));
  }
  return s;
}

// Published by probe_a (Fast DDS, "/") or probe_b (Cyclone, "/robot1").
const std::vector<TopicSpec>& a_topics() {
  static const std::vector<TopicSpec> kTopics = {
      spec<msg::Tube>("/vtt/tube", tube),
      spec<msg::MarkerArray>("/vtt/markers", marker_array),
      spec<msg::PoseStamped>("/vtt/pose_stamped", pose_stamped),
      spec<msg::Twist>("/vtt/twist", twist),
      spec<msg::TwistStamped>("/vtt/twist_stamped", twist_stamped),
      spec<msg::Path>("/vtt/path", path),
      spec<msg::DiagnosticArray>("/diagnostics", diagnostic_array),
      spec<msg::ParticipantEntitiesInfo>("/vtt/participant_info", participant_entities_info),
      spec<msg::StateStamped>("/vtt/debug/true_state", state_stamped),
  };
  return kTopics;
}
const std::vector<TopicSpec>& b_topics() {
  static const std::vector<TopicSpec> kTopics = {
      spec<msg::Command>("/vtt/command", command),
      spec<msg::StateEnclosure>("/vtt/pose", state_enclosure),
  };
  return kTopics;
}

std::vector<std::string> probe_args(const std::string& vendor, int domain, const std::string& node,
                                    const std::string& ns, const std::vector<TopicSpec>& publish,
                                    const std::vector<std::string>& subscribe) {
  auto args = dds_args(vendor, domain);
  args.insert(args.end(), {"--node", node, "--ns", ns, "--rate", "10", "--duration", "300"});
  for (const auto& p : publish) {
    args.push_back("--publish=" + p.topic + "=" + p.type);
  }
  for (const auto& s : subscribe) {
    args.push_back("--subscribe=" + s);
  }
  return args;
}

class Ros2GraphTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    probe_a_ = std::make_unique<ProbeProcess>(
        VTT_ROS2_PROBE,
        probe_args("fastdds", kDomain, "probe_a", "/", a_topics(),
                   {"/vtt/command=vtt_msgs/msg/Command", "/vtt/pose=vtt_msgs/msg/StateEnclosure"}));
    probe_b_ = std::make_unique<ProbeProcess>(
        VTT_ROS2_PROBE, probe_args("cyclonedds", kDomain, "probe_b", "/robot1", b_topics(),
                                   {"/vtt/tube=vtt_msgs/msg/Tube"}));
    ASSERT_TRUE(probe_a_->wait_for_line("ready", std::chrono::seconds(30)));
    ASSERT_TRUE(probe_b_->wait_for_line("ready", std::chrono::seconds(30)));
    // Both see each other's samples: discovery across vendors is complete.
    ASSERT_TRUE(probe_a_->wait_for_line("received /vtt/pose", std::chrono::seconds(30)));
    ASSERT_TRUE(probe_b_->wait_for_line("received /vtt/tube", std::chrono::seconds(30)));
  }
  static void TearDownTestSuite() {
    probe_a_.reset();
    probe_b_.reset();
  }

  static std::vector<std::string> ros(std::vector<std::string> args, int expected_status = 0) {
    auto all = dds_args("cyclonedds", kDomain);
    all.insert(all.end(), {"--spin-time", "5"});
    all.insert(all.end(), args.begin(), args.end());
    int status = 0;
    auto lines = run(VTT_ROS, all, status);
    EXPECT_EQ(status, expected_status) << "vtt_ros " << ::testing::PrintToString(args);
    return lines;
  }

  static inline std::unique_ptr<ProbeProcess> probe_a_;
  static inline std::unique_ptr<ProbeProcess> probe_b_;
};

TEST_F(Ros2GraphTest, NodeListShowsBothNodes) {
  EXPECT_EQ(ros({"node", "list"}), (std::vector<std::string>{"/probe_a", "/robot1/probe_b"}));
}

TEST_F(Ros2GraphTest, NodeInfoListsEachNodesTopics) {
  std::vector<std::string> a = {"/probe_a",
                                "  Subscribers:", "    /vtt/command: vtt_msgs/msg/Command",
                                "    /vtt/pose: vtt_msgs/msg/StateEnclosure", "  Publishers:"};
  std::vector<std::pair<std::string, std::string>> published;
  for (const auto& t : a_topics()) published.emplace_back(t.topic, t.type);
  std::sort(published.begin(), published.end());
  for (const auto& [topic, type] : published) a.push_back("    " + topic + ": " + type);
  for (const char* l :
       {"  Service Servers:", "  Service Clients:", "  Action Servers:", "  Action Clients:"}) {
    a.emplace_back(l);
  }
  EXPECT_EQ(ros({"node", "info", "/probe_a"}), a);
  const auto b = ros({"node", "info", "/robot1/probe_b"});
  const std::vector<std::string> b_head = {"/robot1/probe_b",
                                           "  Subscribers:",
                                           "    /vtt/tube: vtt_msgs/msg/Tube",
                                           "  Publishers:",
                                           "    /vtt/command: vtt_msgs/msg/Command",
                                           "    /vtt/pose: vtt_msgs/msg/StateEnclosure"};
  ASSERT_GE(b.size(), b_head.size());
  EXPECT_EQ(std::vector<std::string>(b.begin(), b.begin() + 6), b_head);
  ros({"node", "info", "/nobody"}, 1);
}

TEST_F(Ros2GraphTest, TopicListWithTypes) {
  std::vector<std::string> expected;
  for (const auto* list : {&a_topics(), &b_topics()}) {
    for (const auto& t : *list) expected.push_back(t.topic + " [" + t.type + "]");
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(ros({"topic", "list", "-t"}), expected);
}

TEST_F(Ros2GraphTest, TopicInfoVerboseShowsNodesHashesAndQos) {
  const auto lines = ros({"topic", "info", "-v", "/vtt/tube"});
  auto has = [&](const std::string& l) { return std::count(lines.begin(), lines.end(), l); };
  EXPECT_EQ(has("Type: vtt_msgs/msg/Tube"), 1);
  EXPECT_EQ(has("Publisher count: 1"), 1);
  EXPECT_EQ(has("Subscription count: 1"), 1);
  EXPECT_EQ(has("Node name: probe_a"), 1);
  EXPECT_EQ(has("Node name: probe_b"), 1);
  EXPECT_EQ(has("Node namespace: /robot1"), 1);
  // Both vendors carry the REP 2011 hash in USER_DATA, the value ROS 2 computes.
  EXPECT_EQ(has("Topic type hash: " + ros2::type_hash("vtt_msgs/msg/Tube")), 2);
  EXPECT_EQ(has("Endpoint type: PUBLISHER"), 1);
  EXPECT_EQ(has("Endpoint type: SUBSCRIPTION"), 1);
  EXPECT_EQ(has("  Reliability: RELIABLE"), 2);
  EXPECT_EQ(has("  Durability: VOLATILE"), 2);
  EXPECT_EQ(std::count_if(lines.begin(), lines.end(),
                          [](const std::string& l) { return l.starts_with("GID: "); }),
            2);
  ros({"topic", "info", "/nope"}, 1);
}

TEST_F(Ros2GraphTest, EchoOfEveryTopicEqualsTheValuesSent) {
  for (const auto* list : {&a_topics(), &b_topics()}) {
    for (const auto& t : *list) {
      const auto messages = echoed_messages(ros({"topic", "echo", t.topic, "--count", "2"}));
      ASSERT_EQ(messages.size(), 2U) << t.topic;
      for (const auto& m : messages) {
        std::string differences;
        bool matched = false;
        for (const auto& json : t.json) {  // the probe cycles through samples 0..3
          const auto d = compare_yaml_to_json(m, json);
          matched = matched || d.empty();
          differences += d + "\n";
        }
        EXPECT_TRUE(matched) << t.topic << ":\n" << m << "\n" << differences;
      }
    }
  }
}

TEST_F(Ros2GraphTest, HzMeasuresARate) {
  const auto lines = ros({"topic", "hz", "/vtt/pose", "--duration", "3"});
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.starts_with("average rate: ");
  })) << ::testing::PrintToString(lines);
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(lines.back().starts_with("received ")) << lines.back();
  EXPECT_NE(lines.back(), "received 0 messages");
}

// vtt_ros with stderr folded into stdout (where the warnings go), and how long it ran.
struct Timed {
  std::vector<std::string> lines;
  int status = -1;
  double seconds = 0;
  bool has(const std::string& text) const {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  }
};
Timed timed_ros(const std::vector<std::string>& args) {
  std::string command = "exec " VTT_ROS;
  auto all = dds_args("cyclonedds", kDomain);
  all.insert(all.end(), {"--spin-time", "1"});
  all.insert(all.end(), args.begin(), args.end());
  for (const auto& a : all) {
    command += " '" + a + "'";
  }
  Timed t;
  const auto start = std::chrono::steady_clock::now();
  t.lines = run("/bin/sh", {"-c", command + " 2>&1"}, t.status);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

// Nothing published on the topic: a warning as ros2 gives, the end at --timeout / --duration
// (discovery included; it used to wait 12 s more, silently), and status 1 as --help says.
TEST_F(Ros2GraphTest, EchoAndHzWithoutAPublisherWarnAndEndOnTime) {
  const std::string warning = "WARNING: topic [/vtt/nobody] does not appear to be published yet";
  const Timed untyped = timed_ros({"topic", "echo", "/vtt/nobody", "--timeout", "3"});
  EXPECT_EQ(untyped.status, 1) << ::testing::PrintToString(untyped.lines);
  EXPECT_TRUE(untyped.has(warning)) << ::testing::PrintToString(untyped.lines);
  EXPECT_TRUE(untyped.has("vtt_ros topic echo /vtt/nobody TYPE"));  // asks for the type
  EXPECT_GE(untyped.seconds, 3.0);
  EXPECT_LT(untyped.seconds, 9.0);

  const Timed typed =
      timed_ros({"topic", "echo", "/vtt/nobody", "vtt_msgs/msg/Tube", "--timeout", "3"});
  EXPECT_EQ(typed.status, 1) << ::testing::PrintToString(typed.lines);
  EXPECT_TRUE(typed.has(warning));
  EXPECT_FALSE(typed.has("TYPE)"));  // the type is known: nothing to ask
  EXPECT_TRUE(typed.has("0 messages on /vtt/nobody"));
  EXPECT_GE(typed.seconds, 3.0);
  EXPECT_LT(typed.seconds, 9.0);

  const Timed hz = timed_ros({"topic", "hz", "/vtt/nobody", "--duration", "3"});
  EXPECT_EQ(hz.status, 1);
  EXPECT_TRUE(hz.has(warning));
  EXPECT_TRUE(hz.has("received 0 messages")) << ::testing::PrintToString(hz.lines);
  EXPECT_LT(hz.seconds, 9.0);

  const Timed bad = timed_ros({"topic", "echo", "/vtt/nobody", "std_msgs/msg/Nope"});
  EXPECT_EQ(bad.status, 2);  // bad use, said before any waiting
  EXPECT_TRUE(bad.has("'std_msgs/msg/Nope' is not one vtt carries"));
}

// A published topic without --count: messages until --timeout, then status 0.
TEST_F(Ros2GraphTest, EchoUntilTheTimeoutSucceedsWhenMessagesArrived) {
  const Timed t = timed_ros({"topic", "echo", "/vtt/pose", "--timeout", "3"});
  EXPECT_EQ(t.status, 0) << ::testing::PrintToString(t.lines);
  EXPECT_FALSE(echoed_messages(t.lines).empty());
  EXPECT_FALSE(t.has("WARNING"));
  EXPECT_GE(t.seconds, 3.0);
  EXPECT_LT(t.seconds, 9.0);
}

}  // namespace
}  // namespace vtt::test
