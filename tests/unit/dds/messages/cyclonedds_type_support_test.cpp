// Cyclone DDS type support: the vendor-neutral suite of type_support_suite.hpp, and that a
// refused conversion leaves nothing allocated.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/cyclonedds/types/cdr.hpp"
#include "dds/cyclonedds/types/wire_sample.hpp"
#include "type_support_suite.hpp"

namespace vtt::dds::cyclonedds {
namespace {

namespace t = msg::test;

struct CycloneddsAdapter {
  template <class T>
  static std::string type_name() {
    return TypeSupport<T>::descriptor()->m_typename;
  }
  template <class T>
  static T through_wire(const T& message) {
    const WireSample<T> wire(message);
    T back;
    TypeSupport<T>::from_wire(wire.get(), back);
    return back;
  }
  template <class T>
  static void to_wire(const T& message) {
    WireSample<T> wire;
    TypeSupport<T>::to_wire(message, wire.get());
  }
  template <class T>
  static std::vector<std::uint8_t> serialize(const T& message) {
    return cyclonedds::serialize(message);
  }
  template <class T>
  static T deserialize(std::span<const std::uint8_t> payload) {
    return cyclonedds::deserialize<T>(payload);
  }
};

TEST(CycloneddsTypeSupport, RefusedConversionLeavesNothingAllocated) {
  msg::ParticipantEntitiesInfo m = t::participant_entities_info();
  m.node_entities_info_seq[1].node_name = std::string(257, 'n');
  WireSample<msg::ParticipantEntitiesInfo> wire;
  EXPECT_THROW(TypeSupport<msg::ParticipantEntitiesInfo>::to_wire(m, wire.get()),
               std::length_error);
  // Nothing stays allocated after the throw (the sanitizer build would report a leak).
  EXPECT_EQ(wire.get().node_entities_info_seq._buffer, nullptr);
}

}  // namespace
}  // namespace vtt::dds::cyclonedds

namespace vtt::msg::test {
INSTANTIATE_TYPED_TEST_SUITE_P(Cyclonedds, TypeSupportSuite, dds::cyclonedds::CycloneddsAdapter);
}  // namespace vtt::msg::test
