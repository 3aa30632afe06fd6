// The real vtt processes as ROS 2 tools would see them, on mixed vendors: the planner (Fast DDS),
// the tracker and the plant (Cyclone DDS), closing the loop. Checked with vtt_ros: the topic
// names and types ROS 2 would list, the type hashes and QoS of their endpoints and the node each
// belongs to, that each topic echoes as a well-formed message, and the nodes with exactly their
// publishers and subscribers. A second suite starts two robots on one domain, each in its own
// namespace (-r __ns:=, one node renamed with -r __node:=), and checks that they stay apart.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../plant/domain_lease.hpp"
#include "../timing_rule.hpp"
#include "ros2/interfaces/type_hash.hpp"
#include "ros2_test_support.hpp"

namespace vtt::test {
namespace {

// Domains of the ros2 area, leased (domain_lease.hpp) so that a second build tree running these
// tests at the same time never shares one; each suite has its own range, so the second never
// meets what the first left on the wire.
constexpr int kNodesDomain = 191;      // 191-192
constexpr int kNamespaceDomain = 193;  // 193-195
const std::string kSource = VTT_SOURCE_DIR;

// What each process publishes and subscribes to, ROS name -> type.
struct Endpoints {
  std::string node;  ///< fully qualified
  std::map<std::string, std::string> publishes;
  std::map<std::string, std::string> subscribes;
};

const std::map<std::string, std::string>& plant_publishes() {
  static const std::map<std::string, std::string> kTopics = {
      {"/vtt/pose", "vtt_msgs/msg/StateEnclosure"},
      {"/vtt/pose_midpoint", "geometry_msgs/msg/PoseStamped"},
      {"/vtt/debug/ground_truth", "vtt_msgs/msg/StateStamped"},
      {"/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"},
      {"/rosout", "rcl_interfaces/msg/Log"}};
  return kTopics;
}
// The plant checks every command against the tube itself, so it subscribes to it too.
const std::map<std::string, std::string>& plant_subscribes() {
  static const std::map<std::string, std::string> kTopics = {{"/vtt/cmd", "vtt_msgs/msg/Command"},
                                                             {"/vtt/tube", "vtt_msgs/msg/Tube"}};
  return kTopics;
}
const std::map<std::string, std::string>& tracker_publishes() {
  static const std::map<std::string, std::string> kTopics = {
      {"/vtt/cmd", "vtt_msgs/msg/Command"},
      {"/vtt/tracker/markers", "visualization_msgs/msg/MarkerArray"},
      {"/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"},
      {"/rosout", "rcl_interfaces/msg/Log"}};
  return kTopics;
}
const std::map<std::string, std::string>& tracker_subscribes() {
  static const std::map<std::string, std::string> kTopics = {
      {"/vtt/tube", "vtt_msgs/msg/Tube"}, {"/vtt/pose", "vtt_msgs/msg/StateEnclosure"}};
  return kTopics;
}

const std::vector<Endpoints>& expected_nodes() {
  static const std::vector<Endpoints> kNodes = {
      {"/planner",
       {{"/vtt/tube", "vtt_msgs/msg/Tube"},
        {"/vtt/planner/markers", "visualization_msgs/msg/MarkerArray"},
        {"/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"},
        {"/rosout", "rcl_interfaces/msg/Log"}},
       {}},
      {"/tracker", tracker_publishes(), tracker_subscribes()},
      {"/plant", plant_publishes(), plant_subscribes()},
  };
  return kNodes;
}

std::vector<std::string> sorted_names(const std::vector<Endpoints>& nodes) {
  std::vector<std::string> names;
  names.reserve(nodes.size());
  for (const auto& n : nodes) names.push_back(n.node);
  std::sort(names.begin(), names.end());
  return names;
}

std::unique_ptr<ProbeProcess> start_node(const std::string& exe, const std::string& vendor,
                                         int domain, const std::vector<std::string>& extra,
                                         const std::vector<std::string>& ros_args) {
  auto args = dds_args(vendor, domain);
  args.insert(args.end(), extra.begin(), extra.end());
  args.emplace_back("--ros-args");
  args.insert(args.end(), ros_args.begin(), ros_args.end());
  return std::make_unique<ProbeProcess>(exe, args);
}

/// SIGINT, as ros2 launch stops a node: it leaves the graph cleanly (deleted participant),
/// not by lease expiry as after SIGKILL.
void stop(std::unique_ptr<ProbeProcess>& p) {
  if (!p) return;
  p->interrupt();
  p->wait_exit(std::chrono::seconds(10));
  p.reset();
}

std::vector<std::string> params_file(const std::string& name) {
  return {"--params-file", kSource + "/config/" + name};
}

/// vtt_ros with `args` on `domain` (Cyclone, 5 s of discovery); expects exit status 0.
std::vector<std::string> ros(int domain, const std::vector<std::string>& args) {
  auto all = dds_args("cyclonedds", domain);
  all.insert(all.end(), {"--spin-time", "5"});
  all.insert(all.end(), args.begin(), args.end());
  int status = 0;
  auto lines = run(VTT_ROS, all, status, std::chrono::seconds(120));
  EXPECT_EQ(status, 0) << "vtt_ros " << ::testing::PrintToString(args);
  return lines;
}

/// `node list` once it shows every name of `want` (the processes may still be starting), or the
/// last list after `patience`: the caller compares it with `want`, so a missing node fails.
std::vector<std::string> node_list(int domain, const std::vector<std::string>& want,
                                   std::chrono::seconds patience) {
  const auto end = std::chrono::steady_clock::now() + patience;
  std::vector<std::string> nodes;
  for (;;) {
    nodes = ros(domain, {"node", "list"});
    const bool all = std::all_of(want.begin(), want.end(), [&](const std::string& w) {
      return std::find(nodes.begin(), nodes.end(), w) != nodes.end();
    });
    if (all || std::chrono::steady_clock::now() > end) return nodes;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
}

/// A line of `node info`: "    /topic: pkg/msg/Type".
std::string endpoint_line(const std::string& topic, const std::string& type) {
  std::string line = "    ";
  line += topic;
  line += ": ";
  line += type;
  return line;
}

/// `node info` shows exactly the node's subscribers and publishers (ros2cli lists them sorted
/// by topic, then the service sections; vtt has no services).
void expect_node_info(int domain, const Endpoints& n) {
  const auto info = ros(domain, {"node", "info", n.node});
  std::vector<std::string> want = {n.node, "  Subscribers:"};
  for (const auto& [topic, type] : n.subscribes) want.push_back(endpoint_line(topic, type));
  want.emplace_back("  Publishers:");
  for (const auto& [topic, type] : n.publishes) want.push_back(endpoint_line(topic, type));
  want.emplace_back("  Service Servers:");
  ASSERT_GE(info.size(), want.size()) << n.node << ": " << ::testing::PrintToString(info);
  EXPECT_EQ(std::vector<std::string>(info.begin(), info.begin() + static_cast<long>(want.size())),
            want)
      << n.node;
}

long count_of(const std::vector<std::string>& lines, const std::string& line) {
  return std::count(lines.begin(), lines.end(), line);
}

class Ros2NodesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    lease_ = std::make_unique<testing::DomainLease>(kNodesDomain, 2);
    const int d = lease_->domain();
    tube_file_ = (std::filesystem::temp_directory_path() /
                  ("vtt_ros2_nodes_tube_" + std::to_string(::getpid()) + ".yaml"))
                     .string();
    planner_ = start_node(VTT_PLANNER_EXE, "fastdds", d, {"--save-tube", tube_file_},
                          params_file("planner.yaml"));
    tracker_ = start_node(VTT_TRACKER_EXE, "cyclonedds", d, {}, params_file("tracker.yaml"));
    // The tracker drives the robot to the goal; the plant must stay on the graph after it.
    auto plant_args = params_file("plant.yaml");
    plant_args.insert(plant_args.end(), {"-p", "linger_s:=600.0", "-p", "max_run_time_s:=600.0"});
    plant_ = start_node(VTT_PLANT_EXE, "cyclonedds", d, {}, plant_args);
    // The planner's tube is transient local: waiting for it to be echoed is waiting for the plan.
  }
  static void TearDownTestSuite() {
    stop(planner_);
    stop(tracker_);
    stop(plant_);
    lease_.reset();
    std::filesystem::remove(tube_file_);
  }
  static int domain() { return lease_->domain(); }

  static inline std::unique_ptr<testing::DomainLease> lease_;
  static inline std::string tube_file_;
  static inline std::unique_ptr<ProbeProcess> planner_;
  static inline std::unique_ptr<ProbeProcess> tracker_;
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

/// One message of `topic`, parsed (the test fails without one within `timeout_s`).
YAML::Node echo_once(int domain, const std::string& topic, const std::string& timeout_s) {
  const auto m =
      echoed_messages(ros(domain, {"topic", "echo", topic, "--once", "--timeout", timeout_s}));
  EXPECT_EQ(m.size(), 1U) << "nothing echoed on " << topic;
  return m.empty() ? YAML::Node() : YAML::Load(m[0]);
}

TEST_F(Ros2NodesTest, TopicsTypesHashesAndEcho) {
  // The tube first: it comes once the plan is solved.
  const YAML::Node t = echo_once(domain(), "/vtt/tube", "90");
  ASSERT_TRUE(t["boxes"].IsSequence()) << "no tube from the planner";
  EXPECT_EQ(t["header"]["frame_id"].as<std::string>(), "map");
  EXPECT_GT(t["boxes"].size(), 0U);
  expect_intervals_ordered(t, "tube");
  // Same number of boxes as the tube the planner saved: the whole message came through.
  const YAML::Node saved = YAML::LoadFile(tube_file_);
  ASSERT_TRUE(saved["boxes"]) << tube_file_;
  EXPECT_EQ(t["boxes"].size(), saved["boxes"].size());

  const auto listed = ros(domain(), {"topic", "list", "-t"});
  for (const auto& n : expected_nodes()) {
    for (const auto* side : {&n.publishes, &n.subscribes}) {
      for (const auto& [topic, type] : *side) {
        std::string line = topic;  // "/topic [pkg/msg/Type]", as `topic list -t` prints it
        line.append(" [").append(type).append("]");
        EXPECT_EQ(count_of(listed, line), 1) << line << " in: " << ::testing::PrintToString(listed);
      }
    }
  }
  // Type, hash, QoS, and which nodes' endpoints: the publisher and subscribers of each link.
  // The tube is reliable (late joiners, every box), pose and command best effort (config/qos:
  // only the newest sample matters, a lost one must not hold the next back).
  struct Link {
    std::string topic, type, reliability, durability, writer;
    std::vector<std::string> readers;
  };
  for (const Link& l : std::vector<Link>{
           {"/vtt/tube",
            "vtt_msgs/msg/Tube",
            "RELIABLE",
            "TRANSIENT_LOCAL",
            "planner",
            {"tracker", "plant"}},
           {"/vtt/pose",
            "vtt_msgs/msg/StateEnclosure",
            "BEST_EFFORT",
            "VOLATILE",
            "plant",
            {"tracker"}},
           {"/vtt/cmd", "vtt_msgs/msg/Command", "BEST_EFFORT", "VOLATILE", "tracker", {"plant"}}}) {
    const auto info = ros(domain(), {"topic", "info", "-v", l.topic});
    const std::string text = ::testing::PrintToString(info);
    const long endpoints = 1 + static_cast<long>(l.readers.size());
    EXPECT_EQ(count_of(info, "Type: " + l.type), 1) << l.topic << ": " << text;
    EXPECT_EQ(count_of(info, "Topic type hash: " + ros2::type_hash(l.type)), endpoints) << text;
    EXPECT_EQ(count_of(info, "Publisher count: 1"), 1) << text;
    EXPECT_EQ(count_of(info, "Subscription count: " + std::to_string(l.readers.size())), 1) << text;
    EXPECT_EQ(count_of(info, "Node name: " + l.writer), 1) << text;
    for (const auto& r : l.readers) EXPECT_EQ(count_of(info, "Node name: " + r), 1) << text;
    EXPECT_EQ(count_of(info, "Node namespace: /"), endpoints) << text;
    EXPECT_EQ(count_of(info, "  Reliability: " + l.reliability), endpoints) << text;
    EXPECT_EQ(count_of(info, "  Durability: " + l.durability), endpoints) << text;
  }
  const auto markers = ros(domain(), {"topic", "info", "-v", "/vtt/planner/markers"});
  EXPECT_EQ(count_of(markers, "  Durability: TRANSIENT_LOCAL"), 1)
      << ::testing::PrintToString(markers);

  const YAML::Node p = echo_once(domain(), "/vtt/pose", "30");
  EXPECT_EQ(p["header"]["frame_id"].as<std::string>(""), "map");
  expect_intervals_ordered(p, "pose");
  // A command: the tracker got the tube (Fast DDS -> Cyclone) and the poses.
  const YAML::Node c = echo_once(domain(), "/vtt/cmd", "60");
  EXPECT_EQ(c["header"]["frame_id"].as<std::string>(""), "map");
  expect_intervals_ordered(c, "cmd");
  const YAML::Node m = echo_once(domain(), "/vtt/planner/markers", "30");
  EXPECT_GT(m["markers"].size(), 2U);
  const YAML::Node tm = echo_once(domain(), "/vtt/tracker/markers", "30");
  EXPECT_GT(tm["markers"].size(), 0U);
}

TEST_F(Ros2NodesTest, NodesWithTheirPublishersAndSubscribers) {
  const std::vector<std::string> names = sorted_names(expected_nodes());
  EXPECT_EQ(node_list(domain(), names, std::chrono::seconds(60)), names);
  for (const auto& n : expected_nodes()) expect_node_info(domain(), n);
}

// Two robots on one domain, each a planner, a tracker and a plant started as ros2 launch
// starts nodes in a namespace (-r __ns:=/robotN) with the shipped parameter files: the graph
// shows six nodes, each robot's topics under its namespace (/robotN/vtt/..., only /diagnostics
// shared), every link between the endpoints of one robot only, and both robots reach the goal
// on their own commands. The files' `/**/plant:` blocks reach /robotN/plant (a node renamed
// with -r __node:= would need a block of its own, as in ROS 2).
struct Robot {
  std::string ns;  ///< "/robot1"
  std::string planner_vendor, tracker_vendor, plant_vendor;
  std::string seed;
};

// The robot's topics: the names of the default namespace with /vtt/... under `ns`.
std::map<std::string, std::string> in_namespace(const std::map<std::string, std::string>& topics,
                                                const std::string& ns) {
  std::map<std::string, std::string> out;
  for (const auto& [topic, type] : topics) {
    out[topic.starts_with("/vtt/") ? ns + topic : topic] = type;
  }
  return out;
}

std::vector<Endpoints> robot_nodes(const Robot& r) {
  return {{r.ns + "/planner", in_namespace(expected_nodes()[0].publishes, r.ns), {}},
          {r.ns + "/tracker", in_namespace(tracker_publishes(), r.ns),
           in_namespace(tracker_subscribes(), r.ns)},
          {r.ns + "/plant", in_namespace(plant_publishes(), r.ns),
           in_namespace(plant_subscribes(), r.ns)}};
}

std::vector<std::unique_ptr<ProbeProcess>> start_robot(const Robot& r, int domain) {
  const std::vector<std::string> ns = {"-r", "__ns:=" + r.ns};
  auto with = [&](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), ns.begin(), ns.end());
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  std::vector<std::unique_ptr<ProbeProcess>> p;
  p.push_back(start_node(VTT_PLANNER_EXE, r.planner_vendor, domain, {},
                         with(params_file("planner.yaml"), {})));
  p.push_back(start_node(VTT_TRACKER_EXE, r.tracker_vendor, domain, {},
                         with(params_file("tracker.yaml"), {})));
  // Stays on the graph after the goal, so its status can be read.
  p.push_back(start_node(
      VTT_PLANT_EXE, r.plant_vendor, domain, {},
      with(params_file("plant.yaml"),
           {"-p", "linger_s:=600.0", "-p", "max_run_time_s:=600.0", "-p", "seed:=" + r.seed})));
  return p;
}

/// The values of one plant's latest status on /diagnostics (key -> value), read from the
/// shared /diagnostics topic where six nodes publish.
using StatusValues = std::map<std::string, std::string>;
void take_statuses(const std::vector<std::string>& echo, std::map<std::string, StatusValues>& out) {
  for (const auto& text : echoed_messages(echo)) {
    const YAML::Node m = YAML::Load(text);
    for (const auto& status : m["status"]) {
      StatusValues values;
      for (const auto& kv : status["values"]) {
        values[kv["key"].as<std::string>()] = kv["value"].as<std::string>();
      }
      out[status["name"].as<std::string>()] = values;
    }
  }
}

bool goal_reached(const std::map<std::string, StatusValues>& s, const std::string& plant) {
  const auto it = s.find(plant);
  return it != s.end() && it->second.count("goal_reached") != 0 &&
         it->second.at("goal_reached") == "true";
}

TEST(Ros2NodesNamespaceTest, TwoRobotsOnOneDomainStayInTheirNamespaces) {
  const testing::DomainLease lease(kNamespaceDomain, 3);
  const int d = lease.domain();
  const std::vector<Robot> robots = {{"/robot1", "fastdds", "cyclonedds", "cyclonedds", "1"},
                                     {"/robot2", "cyclonedds", "fastdds", "cyclonedds", "2"}};
  std::vector<std::unique_ptr<ProbeProcess>> processes;
  std::vector<Endpoints> want;
  for (const Robot& r : robots) {
    for (auto& p : start_robot(r, d)) processes.push_back(std::move(p));
    for (auto& n : robot_nodes(r)) want.push_back(std::move(n));
  }
  const std::vector<std::string> names = sorted_names(want);
  EXPECT_EQ(node_list(d, names, std::chrono::seconds(90)), names);
  for (const auto& n : want) expect_node_info(d, n);

  // Only /diagnostics and /rosout are shared; nothing is left at the default namespace's /vtt/...
  // names.
  for (const auto& topic : ros(d, {"topic", "list"})) {
    EXPECT_TRUE(topic == "/diagnostics" || topic == "/rosout" ||
                topic.starts_with("/robot1/vtt/") || topic.starts_with("/robot2/vtt/"))
        << topic << ": outside the robots' namespaces";
  }
  // Each robot's links join its own nodes only: one writer, its readers, all in its namespace.
  struct Link {
    std::string topic;
    long readers;
  };
  for (const Robot& r : robots) {
    const std::string other = r.ns == "/robot1" ? "/robot2" : "/robot1";
    for (const Link& l : std::vector<Link>{{"/vtt/tube", 2}, {"/vtt/pose", 1}, {"/vtt/cmd", 1}}) {
      const auto info = ros(d, {"topic", "info", "-v", r.ns + l.topic});
      const std::string text = ::testing::PrintToString(info);
      EXPECT_EQ(count_of(info, "Publisher count: 1"), 1) << r.ns << l.topic << ": " << text;
      EXPECT_EQ(count_of(info, "Subscription count: " + std::to_string(l.readers)), 1) << text;
      EXPECT_EQ(count_of(info, "Node namespace: " + r.ns), 1 + l.readers) << text;
      EXPECT_EQ(count_of(info, "Node namespace: " + other), 0) << text;
    }
    const auto cmd = ros(d, {"topic", "info", "-v", r.ns + "/vtt/cmd"});
    EXPECT_EQ(count_of(cmd, "Node name: tracker"), 1) << ::testing::PrintToString(cmd);
  }

  // Both robots reach the goal, each on commands its plant accepted from its own tracker.
  // Read until both planners' statuses are in too: they publish once a second while trackers
  // and plants publish many times a second, so one echo of 30 samples may hold none of them.
  std::map<std::string, StatusValues> statuses;
  auto complete = [&] {
    return goal_reached(statuses, "/robot1/plant") && goal_reached(statuses, "/robot2/plant") &&
           statuses.count("/robot1/planner") != 0 && statuses.count("/robot2/planner") != 0;
  };
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!complete() && std::chrono::steady_clock::now() < end) {
    take_statuses(ros(d, {"topic", "echo", "/diagnostics", "--count", "30", "--timeout", "20"}),
                  statuses);
  }
  for (const Robot& r : robots) {
    const std::string plant = r.ns + "/plant";
    ASSERT_TRUE(goal_reached(statuses, plant)) << plant << " did not reach the goal";
    const StatusValues& s = statuses.at(plant);
    EXPECT_GT(std::stol(s.at("commands_accepted")), 0) << plant;
    const auto planner = statuses.find(r.ns + "/planner");
    ASSERT_NE(planner, statuses.end()) << "no status of " << r.ns << "/planner";
    EXPECT_EQ(s.at("tube_plan_id"), planner->second.at("plan_id")) << plant;
    // Six processes on two cores: refusals and deadline misses for timing are reported only
    // (../timing_rule.hpp); a refusal for any other reason is a wrong command.
    testing::expect_only_timing_refusals(testing::refusal_counts(s), plant);
    testing::report_deadline_misses(std::stoull(s.at("command_deadline_misses")),
                                    std::stod(s.at("max_pose_lateness_ms")), plant);
    std::cout << plant << ": " << s.at("commands_accepted") << " commands accepted, "
              << s.at("commands_refused") << " refused, " << s.at("commands_received")
              << " received\n";
  }
  // The plans are stamped with their creation time: each plant holds its own planner's tube.
  EXPECT_NE(statuses.at("/robot1/plant").at("tube_plan_id"),
            statuses.at("/robot2/plant").at("tube_plan_id"));
  for (auto& p : processes) stop(p);
}

}  // namespace
}  // namespace vtt::test
