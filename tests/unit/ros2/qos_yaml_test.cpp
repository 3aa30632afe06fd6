// offered_qos_profiles: the YAML rosbag2 writes, and its parsing back (also older int policies).
#include "ros2/bag/qos_yaml.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

namespace vtt::ros2 {
namespace {

TEST(QosYaml, RemoteOfferAsRosbag2WritesIt) {
  dds::QosProfile q;  // ROS 2 default: reliable, volatile, infinite durations
  EXPECT_EQ(offered_qos_profiles_yaml({{q, false}}),
            "- history: unknown\n"
            "  depth: 0\n"
            "  reliability: reliable\n"
            "  durability: volatile\n"
            "  deadline:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  lifespan:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  liveliness: automatic\n"
            "  liveliness_lease_duration:\n"
            "    sec: 9223372036\n"
            "    nsec: 854775807\n"
            "  avoid_ros_namespace_conventions: false");
}

TEST(QosYaml, RoundTrip) {
  dds::QosProfile q;
  q.reliability = dds::Reliability::kBestEffort;
  q.durability = dds::Durability::kTransientLocal;
  q.history_depth = 3;
  q.deadline = std::chrono::milliseconds(1500);
  q.lifespan = std::chrono::nanoseconds(7);
  q.liveliness = dds::Liveliness::kManualByTopic;
  q.liveliness_lease = std::chrono::seconds(2);
  const auto back = parse_offered_qos_profiles(offered_qos_profiles_yaml({{q, true}, {q, false}}));
  ASSERT_EQ(back.size(), 2U);
  EXPECT_EQ(back[0], q);
  dds::QosProfile unknown_history = q;
  unknown_history.history_depth = 10;  // "unknown" history plays back as KEEP_LAST 10
  EXPECT_EQ(back[1], unknown_history);
}

TEST(QosYaml, OlderIntegerPoliciesAndErrors) {
  const auto v8 = parse_offered_qos_profiles(
      "- history: 1\n  depth: 5\n  reliability: 2\n  durability: 1\n"
      "  deadline: {sec: 0, nsec: 0}\n  lifespan: {sec: 0, nsec: 0}\n  liveliness: 1\n"
      "  liveliness_lease_duration: {sec: 0, nsec: 0}\n  avoid_ros_namespace_conventions: false\n");
  ASSERT_EQ(v8.size(), 1U);
  EXPECT_EQ(v8[0].reliability, dds::Reliability::kBestEffort);
  EXPECT_EQ(v8[0].durability, dds::Durability::kTransientLocal);
  EXPECT_EQ(v8[0].history_depth, 5);
  EXPECT_FALSE(v8[0].deadline.has_value());
  EXPECT_TRUE(parse_offered_qos_profiles("").empty());
  EXPECT_THROW(parse_offered_qos_profiles("a: b"), std::invalid_argument);
  EXPECT_THROW(parse_offered_qos_profiles("- history: keep_last\n"), std::invalid_argument);
  EXPECT_THROW(parse_offered_qos_profiles("- [unclosed"), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::ros2
