// Fast DDS type support: names, plain -> wire -> plain round trips for every top-level type,
// CDR round trips, the golden PoseStamped bytes, and refusal to change values silently.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dds/fastdds/types/cdr.hpp"
#include "dds/fastdds/types/wire.hpp"
#include "dds/messages/traits.hpp"
#include "golden.hpp"
#include "sample_messages.hpp"

namespace vtt::dds::fastdds {
namespace {

namespace t = msg::test;

template <class T>
void expect_round_trips(const T& message) {
  using Support = TypeSupport<T>;
  typename Support::PubSubType type;
  EXPECT_EQ(type.getName(), msg::MessageTraits<T>::kDdsName);

  typename Support::Wire wire;
  Support::to_wire(message, wire);
  T back;
  Support::from_wire(wire, back);
  EXPECT_EQ(back, message) << msg::MessageTraits<T>::kRosName << " via the wire class";

  const std::vector<std::uint8_t> bytes = serialize(message);
  EXPECT_EQ(deserialize<T>(bytes), message) << msg::MessageTraits<T>::kRosName << " via CDR";
}

TEST(FastddsTypeSupport, RoundTripsEveryTopLevelType) {
  expect_round_trips(t::pose_stamped(3));
  expect_round_trips(t::twist());
  expect_round_trips(t::twist_stamped());
  expect_round_trips(t::path());
  expect_round_trips(t::marker_array());
  expect_round_trips(t::diagnostic_array());
  expect_round_trips(t::participant_entities_info());
  expect_round_trips(t::tube(5));
  expect_round_trips(t::state_enclosure());
  expect_round_trips(t::command(6));
  expect_round_trips(t::state_stamped());
}

TEST(FastddsTypeSupport, RoundTripsEmptyMessages) {
  expect_round_trips(msg::Path{});
  expect_round_trips(msg::MarkerArray{});
  expect_round_trips(msg::Tube{});
  expect_round_trips(msg::Command{});
}

TEST(FastddsTypeSupport, PoseStampedIsTheGolden76Bytes) {
  const std::vector<std::uint8_t> bytes = serialize(t::golden_pose());
  EXPECT_EQ(bytes,
            std::vector<std::uint8_t>(t::kGoldenPoseStamped.begin(), t::kGoldenPoseStamped.end()));
}

TEST(FastddsTypeSupport, DecodesTheGoldenBytes) {
  EXPECT_EQ(deserialize<msg::PoseStamped>(t::kGoldenPoseStamped), t::golden_pose());
}

TEST(FastddsTypeSupport, RejectsTruncatedPayload) {
  const std::vector<std::uint8_t> bytes = serialize(t::tube(3));
  const std::span<const std::uint8_t> cut(bytes.data(), bytes.size() - 9);
  EXPECT_THROW(deserialize<msg::Tube>(cut), std::runtime_error);
}

TEST(FastddsTypeSupport, RefusesToTruncateBoundedNodeName) {
  msg::ParticipantEntitiesInfo m = t::participant_entities_info();
  m.node_entities_info_seq[1].node_name = std::string(257, 'n');
  TypeSupport<msg::ParticipantEntitiesInfo>::Wire wire;
  EXPECT_THROW(TypeSupport<msg::ParticipantEntitiesInfo>::to_wire(m, wire), std::length_error);
  m.node_entities_info_seq[1].node_name = std::string(256, 'n');  // the bound itself is fine
  expect_round_trips(m);
}

TEST(FastddsTypeSupport, RefusesStringWithNul) {
  msg::Tube m = t::tube(1);
  m.header.frame_id = std::string("ma\0p", 4);
  TypeSupport<msg::Tube>::Wire wire;
  EXPECT_THROW(TypeSupport<msg::Tube>::to_wire(m, wire), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::dds::fastdds
