// Cyclone DDS type support: names, plain -> wire -> plain round trips for every top-level type,
// CDR round trips, the golden PoseStamped bytes, and refusal to change values silently.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dds/cyclonedds/types/cdr.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/traits.hpp"
#include "golden.hpp"
#include "sample_messages.hpp"

namespace vtt::dds::cyclonedds {
namespace {

namespace t = msg::test;

template <class T>
void expect_round_trips(const T& message) {
  using Support = TypeSupport<T>;
  EXPECT_EQ(std::string(Support::descriptor()->m_typename), msg::MessageTraits<T>::kDdsName);

  const WireSample<T> wire(message);
  T back;
  Support::from_wire(wire.get(), back);
  EXPECT_EQ(back, message) << msg::MessageTraits<T>::kRosName << " via the wire class";

  const std::vector<std::uint8_t> bytes = serialize(message);
  EXPECT_EQ(deserialize<T>(bytes), message) << msg::MessageTraits<T>::kRosName << " via CDR";
}

TEST(CycloneddsTypeSupport, RoundTripsEveryTopLevelType) {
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

TEST(CycloneddsTypeSupport, RoundTripsEmptyMessages) {
  expect_round_trips(msg::Path{});
  expect_round_trips(msg::MarkerArray{});
  expect_round_trips(msg::Tube{});
  expect_round_trips(msg::Command{});
}

TEST(CycloneddsTypeSupport, PoseStampedIsTheGolden76Bytes) {
  const std::vector<std::uint8_t> bytes = serialize(t::golden_pose());
  EXPECT_EQ(bytes,
            std::vector<std::uint8_t>(t::kGoldenPoseStamped.begin(), t::kGoldenPoseStamped.end()));
}

TEST(CycloneddsTypeSupport, DecodesTheGoldenBytes) {
  EXPECT_EQ(deserialize<msg::PoseStamped>(t::kGoldenPoseStamped), t::golden_pose());
}

TEST(CycloneddsTypeSupport, RejectsTruncatedPayload) {
  const std::vector<std::uint8_t> bytes = serialize(t::tube(3));
  const std::span<const std::uint8_t> cut(bytes.data(), bytes.size() - 9);
  EXPECT_THROW(deserialize<msg::Tube>(cut), std::runtime_error);
}

TEST(CycloneddsTypeSupport, RefusesToTruncateBoundedNodeName) {
  msg::ParticipantEntitiesInfo m = t::participant_entities_info();
  m.node_entities_info_seq[1].node_name = std::string(257, 'n');
  WireSample<msg::ParticipantEntitiesInfo> wire;
  EXPECT_THROW(TypeSupport<msg::ParticipantEntitiesInfo>::to_wire(m, wire.get()),
               std::length_error);
  // Nothing stays allocated after the throw (the sanitizer build would report a leak).
  EXPECT_EQ(wire.get().node_entities_info_seq._buffer, nullptr);
  m.node_entities_info_seq[1].node_name = std::string(256, 'n');  // the bound itself is fine
  expect_round_trips(m);
}

TEST(CycloneddsTypeSupport, RefusesStringWithNul) {
  msg::Tube m = t::tube(1);
  m.header.frame_id = std::string("ma\0p", 4);
  WireSample<msg::Tube> wire;
  EXPECT_THROW(TypeSupport<msg::Tube>::to_wire(m, wire.get()), std::invalid_argument);
}

}  // namespace
}  // namespace vtt::dds::cyclonedds
