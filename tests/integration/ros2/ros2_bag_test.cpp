// vtt_bag against live DDS: record every topic of two probe nodes (both vendors), check the file
// (rosbag2 layout, every payload byte-identical to a sample sent, QoS metadata, type hashes), let
// the npm oracle read and decode it, then play it back on another domain and echo it there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dds/messages/traits.hpp"
#include "dds/transport/cdr.hpp"
#include "expected_json.hpp"
#include "ros2/bag/qos_yaml.hpp"
#include "ros2/bag/rosbag2_writer.hpp"
#include "ros2/interfaces/message_definitions.hpp"
#include "ros2/interfaces/type_hash.hpp"
#include "ros2/mcap/mcap_reader.hpp"
#include "ros2_test_support.hpp"
#include "sample_values.hpp"

namespace vtt::test {
namespace {

constexpr int kDomain = 223;  // above the 100..199 other integration tests use
constexpr int kPlayDomain = 224;

struct Samples {
  std::string type;
  std::vector<std::vector<std::uint8_t>> cdr;  // k = 0..3
  std::vector<std::string> json;
};

template <class T, class Make>
Samples samples(Make make) {
  Samples s{std::string(msg::MessageTraits<T>::kRosName), {}, {}};
  for (int k = 0; k < 4; ++k) {
    s.cdr.push_back(dds::serialize(make(k), dds::Vendor::kFastDds));
    s.json.push_back(expected_json(make(k)));
  }
  return s;
}

// topic -> samples; published by probe_a (Fast DDS) except /vtt/cmd and /vtt/pose (Cyclone).
const std::map<std::string, Samples>& topics() {
  static const std::map<std::string, Samples> kTopics = {
      {"/vtt/tube", samples<msg::Tube>(tube)},
      {"/vtt/planner/markers", samples<msg::MarkerArray>(marker_array)},
      {"/vtt/pose_midpoint", samples<msg::PoseStamped>(pose_stamped)},
      {"/vtt/twist", samples<msg::Twist>(twist)},
      {"/vtt/twist_stamped", samples<msg::TwistStamped>(twist_stamped)},
      {"/vtt/path", samples<msg::Path>(path)},
      {"/diagnostics", samples<msg::DiagnosticArray>(diagnostic_array)},
      {"/vtt/participant_info", samples<msg::ParticipantEntitiesInfo>(participant_entities_info)},
      {"/vtt/debug/ground_truth", samples<msg::StateStamped>(state_stamped)},
      {"/vtt/cmd", samples<msg::Command>(command)},
      {"/vtt/pose", samples<msg::StateEnclosure>(state_enclosure)},
  };
  return kTopics;
}

std::unique_ptr<ProbeProcess> start_publisher(const std::string& vendor, int domain,
                                              const std::string& node, bool cyclone_side) {
  auto args = dds_args(vendor, domain);
  args.insert(args.end(), {"--node", node, "--rate", "20", "--duration", "300"});
  for (const auto& [topic, s] : topics()) {
    if ((topic == "/vtt/cmd" || topic == "/vtt/pose") == cyclone_side) {
      args.push_back("--publish=" + topic + "=" + s.type);
    }
  }
  return std::make_unique<ProbeProcess>(VTT_ROS2_PROBE, args);
}

class Ros2BagTest : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("vtt_ros2_bag_test_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
};

// `vtt_bag info FILE` in UTC, so that the dates do not depend on the machine's time zone.
std::vector<std::string> bag_info(const std::string& file, int& status) {
  return run("/bin/sh", {"-c", std::string("TZ=UTC exec ") + VTT_BAG + " info '" + file + "'"},
             status);
}

// The line of `lines` that starts with `label`, without it ("" when there is none).
std::string field(const std::vector<std::string>& lines, const std::string& label) {
  for (const auto& l : lines) {
    if (l.starts_with(label)) return l.substr(label.size());
  }
  return "";
}

// A file written with known receive times: every figure of the summary is known in advance.
TEST_F(Ros2BagTest, InfoShowsTheFiguresOfAFile) {
  const std::string bag = (dir_ / "known.mcap").string();
  constexpr std::int64_t kStart = 1'797'000'000'123'456'789;  // Dec 11 2026 14:40:00 UTC
  {
    ros2::Rosbag2Writer w(bag);
    w.add_topic("/vtt/cmd", "vtt_msgs/msg/Command", {});
    w.add_topic("/vtt/tube", "vtt_msgs/msg/Tube", {});
    w.add_topic("/vtt/pose", "vtt_msgs/msg/StateEnclosure", {});  // registered, never written
    const auto& cmd = topics().at("/vtt/cmd").cdr;
    const auto& tube = topics().at("/vtt/tube").cdr;
    w.write("/vtt/tube", tube[0], kStart + 1'000'000'000, kStart);
    w.write("/vtt/cmd", cmd[0], kStart, kStart);
    w.write("/vtt/cmd", cmd[1], kStart + 2'000'000'000, kStart);
    w.write("/vtt/cmd", cmd[2], kStart + 2'500'000'001, kStart);
    w.write("/vtt/tube", tube[1], kStart + 500'000'000, kStart);
    w.close();
  }
  int status = -1;
  const auto lines = bag_info(bag, status);
  ASSERT_EQ(status, 0) << ::testing::PrintToString(lines);
  EXPECT_EQ(field(lines, "Files:             "), "known.mcap");
  EXPECT_EQ(field(lines, "Storage id:        "), "mcap");
  EXPECT_EQ(field(lines, "ROS Distro:        "), "unknown");
  EXPECT_EQ(field(lines, "Duration:          "), "2.500000001s");
  EXPECT_EQ(field(lines, "Start:             "),
            "Dec 11 2026 14:40:00.123456789 (1797000000.123456789)");
  EXPECT_EQ(field(lines, "End:               "),
            "Dec 11 2026 14:40:02.623456790 (1797000002.623456790)");
  EXPECT_EQ(field(lines, "Messages:          "), "5");
  const std::string pad(19, ' ');
  EXPECT_EQ(field(lines, "Topic information: "),
            "Topic: /vtt/cmd | Type: vtt_msgs/msg/Command | Count: 3 | Serialization Format: cdr");
  EXPECT_EQ(field(lines, pad + "Topic: /vtt/tube"),
            " | Type: vtt_msgs/msg/Tube | Count: 2 | Serialization Format: cdr");
  EXPECT_EQ(field(lines, pad + "Topic: /vtt/pose"),
            " | Type: vtt_msgs/msg/StateEnclosure | Count: 0 | Serialization Format: cdr");
  // The size as rosbag2 rounds it: bytes below 1 KiB, else KiB with one decimal.
  const auto bytes = static_cast<double>(std::filesystem::file_size(bag));
  const std::string size = field(lines, "Bag size:          ");
  std::istringstream in(size);
  double shown = 0;
  std::string unit;
  in >> shown >> unit;
  ASSERT_TRUE(unit == "KiB" || unit == "B") << size;
  EXPECT_NEAR(unit == "KiB" ? shown * 1024 : shown, bytes, unit == "KiB" ? 0.05 * 1024 : 0.5)
      << size;

  // Not an MCAP file: status 1 and what is wrong, no summary.
  std::ofstream(dir_ / "broken.mcap") << "not mcap";
  const auto broken = bag_info((dir_ / "broken.mcap").string(), status);
  EXPECT_EQ(status, 1);
  EXPECT_TRUE(field(broken, "Messages:").empty());
}

TEST_F(Ros2BagTest, RecordCheckOracleAndPlay) {
  auto a = start_publisher("fastdds", kDomain, "probe_a", false);
  auto b = start_publisher("cyclonedds", kDomain, "probe_b", true);
  ASSERT_TRUE(a->wait_for_line("ready", std::chrono::seconds(30)));
  ASSERT_TRUE(b->wait_for_line("ready", std::chrono::seconds(30)));
  const std::string bag = (dir_ / "run.mcap").string();
  auto record_args = dds_args("cyclonedds", kDomain);
  record_args.insert(record_args.end(), {"record", "-o", bag, "-a", "--duration", "6"});
  int status = -1;
  run(VTT_BAG, record_args, status);
  ASSERT_EQ(status, 0);
  a.reset();
  b.reset();

  // The file, read back by vtt's checker (every CRC and index verified).
  const mcap::McapFile file = mcap::read_mcap(bag);
  EXPECT_EQ(file.header.profile, "ros2");
  EXPECT_TRUE(file.data_crc_checked);
  EXPECT_TRUE(file.summary_crc_checked);
  std::map<std::string, std::vector<const mcap::Message*>> by_topic;
  for (const auto& m : file.messages) by_topic[file.channels.at(m.channel_id).topic].push_back(&m);
  ASSERT_EQ(by_topic.size(), topics().size());
  std::string expected_json_text = "{\"topics\":[";
  bool first_topic = true;
  for (const auto& [id, channel] : file.channels) {
    const auto it = topics().find(channel.topic);
    ASSERT_NE(it, topics().end()) << channel.topic;
    const Samples& s = it->second;
    const auto& schema = file.schemas.at(channel.schema_id);
    EXPECT_EQ(schema.name, s.type);
    EXPECT_EQ(schema.encoding, "ros2msg");
    EXPECT_EQ(std::string(schema.data.begin(), schema.data.end()), ros2::full_message_text(s.type));
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("topic_type_hash"), ros2::type_hash(s.type));
    const auto offers =
        ros2::parse_offered_qos_profiles(channel.metadata.at("offered_qos_profiles"));
    ASSERT_EQ(offers.size(), 1U) << channel.topic;
    EXPECT_EQ(offers[0].reliability, dds::Reliability::kReliable);
    // Every payload is byte for byte one of the samples sent (XCDR1 with its header).
    expected_json_text += std::string(first_topic ? "" : ",") + "{\"topic\":\"" + channel.topic +
                          "\",\"type\":\"" + s.type + "\",\"values\":[";
    first_topic = false;
    ASSERT_GE(by_topic[channel.topic].size(), 3U) << channel.topic;
    bool first = true;
    for (const auto* m : by_topic[channel.topic]) {
      const auto k = std::find(s.cdr.begin(), s.cdr.end(), m->data);
      ASSERT_NE(k, s.cdr.end()) << channel.topic << ": a payload that was never sent";
      expected_json_text += std::string(first ? "" : ",") + s.json[k - s.cdr.begin()];
      first = false;
      EXPECT_GE(m->log_time, m->publish_time) << channel.topic;
    }
    expected_json_text += "]}";
  }
  expected_json_text += "]}\n";

  // vtt_bag info counts what the checker read, topic by topic.
  const auto info = bag_info(bag, status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(field(info, "Messages:          "), std::to_string(file.messages.size()));
  for (const auto& [topic, messages] : by_topic) {
    const std::string count = " | Count: " + std::to_string(messages.size()) + " | ";
    EXPECT_EQ(std::count_if(info.begin(), info.end(),
                            [&, &name = topic](const std::string& l) {
                              return l.find("Topic: " + name + " | ") != std::string::npos &&
                                     l.find(count) != std::string::npos;
                            }),
              1)
        << topic << ": " << ::testing::PrintToString(info);
  }

  // The independent oracle: @mcap/core reads it, @foxglove/rosmsg2-serialization decodes it.
  if (std::string(VTT_NODE_EXE).empty()) {
    GTEST_SKIP() << "node not installed: npm oracle skipped";
  }
  const std::string expected = (dir_ / "expected.json").string();
  std::ofstream(expected) << expected_json_text;
  const auto oracle = run(VTT_NODE_EXE, {VTT_ORACLE_DIR "/check_mcap.mjs", bag, expected}, status);
  EXPECT_EQ(status, 0) << ::testing::PrintToString(oracle);
  ASSERT_FALSE(oracle.empty());
  EXPECT_TRUE(oracle.back().ends_with(" 0 failed")) << oracle.back();

  // Playback on another domain: a subscriber there gets the recorded tubes.
  auto echo_args = dds_args("fastdds", kPlayDomain);
  echo_args.insert(echo_args.end(), {"topic", "echo", "/vtt/tube", "vtt_msgs/msg/Tube", "--count",
                                     "2", "--timeout", "60"});
  ProbeProcess echo(VTT_ROS, echo_args);
  auto play_args = dds_args("cyclonedds", kPlayDomain);
  play_args.insert(play_args.end(), {"play", bag, "--wait-for-subscribers", "5"});
  run(VTT_BAG, play_args, status);
  EXPECT_EQ(status, 0);
  ASSERT_EQ(echo.wait_exit(std::chrono::seconds(60)), 0) << echo.transcript();
  const auto messages = echoed_messages(echo.lines());
  ASSERT_EQ(messages.size(), 2U);
  for (const auto& m : messages) {
    bool matched = false;
    for (const auto& json : topics().at("/vtt/tube").json) {
      matched = matched || compare_yaml_to_json(m, json).empty();
    }
    EXPECT_TRUE(matched) << m;
  }
}

}  // namespace
}  // namespace vtt::test
