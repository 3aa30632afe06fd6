#pragma once
// The checks every vendor's type support must pass, as a gtest type-parameterized suite: names,
// plain -> wire -> plain round trips for every top-level type, CDR round trips, the golden
// PoseStamped bytes, and refusal to change values silently. A vendor's test instantiates it once
// (INSTANTIATE_TYPED_TEST_SUITE_P) with an adapter over that vendor's TypeSupport<T> and CDR:
//   struct Adapter {
//     template <class T> static std::string type_name();           // the generated type's name
//     template <class T> static T through_wire(const T& message);  // plain -> wire -> plain
//     template <class T> static void to_wire(const T& message);    // throws as to_wire throws
//     template <class T> static std::vector<std::uint8_t> serialize(const T& message);
//     template <class T> static T deserialize(std::span<const std::uint8_t> payload);
//   };
// It defines the tests: include it from one source file per test binary.
#include <gtest/gtest.h>

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/messages/traits.hpp"
#include "golden.hpp"
#include "sample_messages.hpp"

namespace vtt::msg::test {

template <class Adapter, class T>
void expect_round_trips(const T& message) {
  EXPECT_EQ(Adapter::template type_name<T>(), MessageTraits<T>::kDdsName);
  EXPECT_EQ(Adapter::through_wire(message), message)
      << MessageTraits<T>::kRosName << " via the wire class";
  const std::vector<std::uint8_t> bytes = Adapter::serialize(message);
  EXPECT_EQ(Adapter::template deserialize<T>(bytes), message)
      << MessageTraits<T>::kRosName << " via CDR";
}

template <class Adapter>
class TypeSupportSuite : public ::testing::Test {};
TYPED_TEST_SUITE_P(TypeSupportSuite);

TYPED_TEST_P(TypeSupportSuite, RoundTripsEveryTopLevelType) {
  expect_round_trips<TypeParam>(pose_stamped(3));
  expect_round_trips<TypeParam>(twist());
  expect_round_trips<TypeParam>(twist_stamped());
  expect_round_trips<TypeParam>(path());
  expect_round_trips<TypeParam>(marker_array());
  expect_round_trips<TypeParam>(diagnostic_array());
  expect_round_trips<TypeParam>(log_record());
  expect_round_trips<TypeParam>(participant_entities_info());
  expect_round_trips<TypeParam>(tube(5));
  expect_round_trips<TypeParam>(state_enclosure());
  expect_round_trips<TypeParam>(command(6));
  expect_round_trips<TypeParam>(state_stamped());
}

TYPED_TEST_P(TypeSupportSuite, RoundTripsEmptyMessages) {
  expect_round_trips<TypeParam>(Path{});
  expect_round_trips<TypeParam>(MarkerArray{});
  expect_round_trips<TypeParam>(Tube{});
  expect_round_trips<TypeParam>(Command{});
}

TYPED_TEST_P(TypeSupportSuite, PoseStampedIsTheGolden76Bytes) {
  const std::vector<std::uint8_t> bytes = TypeParam::serialize(golden_pose());
  EXPECT_EQ(bytes, std::vector<std::uint8_t>(kGoldenPoseStamped.begin(), kGoldenPoseStamped.end()));
}

TYPED_TEST_P(TypeSupportSuite, DecodesTheGoldenBytes) {
  EXPECT_EQ(TypeParam::template deserialize<PoseStamped>(kGoldenPoseStamped), golden_pose());
}

TYPED_TEST_P(TypeSupportSuite, RejectsTruncatedPayload) {
  const std::vector<std::uint8_t> bytes = TypeParam::serialize(tube(3));
  const std::span<const std::uint8_t> cut(bytes.data(), bytes.size() - 9);
  EXPECT_THROW(TypeParam::template deserialize<Tube>(cut), std::runtime_error);
}

TYPED_TEST_P(TypeSupportSuite, RefusesToTruncateBoundedNodeName) {
  ParticipantEntitiesInfo m = participant_entities_info();
  m.node_entities_info_seq[1].node_name = std::string(257, 'n');
  EXPECT_THROW(TypeParam::to_wire(m), std::length_error);
  m.node_entities_info_seq[1].node_name = std::string(256, 'n');  // the bound itself is fine
  expect_round_trips<TypeParam>(m);
}

TYPED_TEST_P(TypeSupportSuite, RefusesStringWithNul) {
  Tube m = tube(1);
  m.header.frame_id = std::string("ma\0p", 4);
  EXPECT_THROW(TypeParam::to_wire(m), std::invalid_argument);
}

REGISTER_TYPED_TEST_SUITE_P(TypeSupportSuite, RoundTripsEveryTopLevelType, RoundTripsEmptyMessages,
                            PoseStampedIsTheGolden76Bytes, DecodesTheGoldenBytes,
                            RejectsTruncatedPayload, RefusesToTruncateBoundedNodeName,
                            RefusesStringWithNul);

}  // namespace vtt::msg::test
