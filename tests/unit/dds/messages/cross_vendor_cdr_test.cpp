// Both vendors put identical bytes on the wire for every top-level type, and each decodes what
// the other encodes. One documented difference: when the body length is not a multiple of 4,
// Cyclone 0.10 appends 1-3 zero bytes and records their count in the encapsulation options
// (XTypes 7.6.3.1.2), Fast DDS 2.9 sends neither; the bodies are identical and both readers accept
// both forms. vtt's own messages (Tube, Command, ...) always end 4-aligned, so their bytes are
// identical outright. Only vendor-neutral headers here: the two generated include trees never
// meet in one translation unit.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dds/cyclonedds/types/cdr.hpp"
#include "dds/fastdds/types/cdr.hpp"
#include "dds/messages/traits.hpp"
#include "sample_messages.hpp"

namespace vtt::dds {
namespace {

namespace t = msg::test;

/// The payload without Cyclone's tail padding and with the options field cleared.
std::vector<std::uint8_t> unpadded(std::vector<std::uint8_t> payload) {
  const std::size_t padding = payload.at(3) & 3U;
  payload.resize(payload.size() - padding);
  payload[2] = payload[3] = 0;
  return payload;
}

template <class T>
void expect_same_bytes(const T& message) {
  const std::vector<std::uint8_t> fast = fastdds::serialize(message);
  const std::vector<std::uint8_t> cyclone = cyclonedds::serialize(message);
  if (fast.size() % 4 == 0) {
    EXPECT_EQ(fast, cyclone) << msg::MessageTraits<T>::kRosName;
  } else {
    EXPECT_EQ(fast, unpadded(cyclone)) << msg::MessageTraits<T>::kRosName;
    EXPECT_EQ(cyclone.size() % 4, 0U);
    EXPECT_EQ(cyclone[3], 4 - fast.size() % 4) << "padding count in the options";
  }
  EXPECT_EQ(cyclonedds::deserialize<T>(fast), message) << msg::MessageTraits<T>::kRosName;
  EXPECT_EQ(fastdds::deserialize<T>(cyclone), message) << msg::MessageTraits<T>::kRosName;
}

TEST(CrossVendorCdr, TubeWithSeveralBoxes) {
  const msg::Tube tube = t::tube(7);
  EXPECT_EQ(fastdds::serialize(tube), cyclonedds::serialize(tube));
  expect_same_bytes(tube);
  // Layout by hand: encapsulation 4, header 16 (stamp 8, "map" 8), plan_id 8, workspace 32,
  // obstacles length 4 + pad 4 + 2 * 32, initial 48, goal 48, boxes length 4 + pad 4,
  // 7 boxes * (time 16 + state 48 + flat 64).
  EXPECT_EQ(fastdds::serialize(tube).size(), 4U + 16 + 8 + 32 + 8 + 64 + 48 + 48 + 8 + 7 * 128);
}

TEST(CrossVendorCdr, CommandWithSeveralBoxes) {
  const msg::Command command = t::command(9);
  EXPECT_EQ(fastdds::serialize(command), cyclonedds::serialize(command));
  expect_same_bytes(command);
}

TEST(CrossVendorCdr, PaddingDifferenceIsOnlyPadding) {
  // MarkerArray ends with a boolean: the one case where the vendors' payloads differ in length.
  const msg::MarkerArray m = t::marker_array();
  EXPECT_NE(fastdds::serialize(m).size() % 4, 0U);
  expect_same_bytes(m);
}

TEST(CrossVendorCdr, EveryOtherTopLevelType) {
  expect_same_bytes(t::golden_pose());
  expect_same_bytes(t::pose_stamped(2));
  expect_same_bytes(t::twist());
  expect_same_bytes(t::twist_stamped());
  expect_same_bytes(t::path());
  expect_same_bytes(t::marker_array());
  expect_same_bytes(t::diagnostic_array());
  expect_same_bytes(t::participant_entities_info());
  expect_same_bytes(t::state_enclosure());
  expect_same_bytes(t::state_stamped());
}

TEST(CrossVendorCdr, EmptySequences) {
  expect_same_bytes(msg::Tube{});
  expect_same_bytes(msg::Command{});
  expect_same_bytes(msg::MarkerArray{});
}

}  // namespace
}  // namespace vtt::dds
