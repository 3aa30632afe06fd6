// Fast DDS type support: the vendor-neutral suite of type_support_suite.hpp.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dds/fastdds/types/cdr.hpp"
#include "dds/fastdds/types/wire.hpp"
#include "type_support_suite.hpp"

namespace vtt::dds::fastdds {
namespace {

struct FastddsAdapter {
  template <class T>
  static std::string type_name() {
    typename TypeSupport<T>::PubSubType type;
    return type.getName();
  }
  template <class T>
  static T through_wire(const T& message) {
    typename TypeSupport<T>::Wire wire;
    TypeSupport<T>::to_wire(message, wire);
    T back;
    TypeSupport<T>::from_wire(wire, back);
    return back;
  }
  template <class T>
  static void to_wire(const T& message) {
    typename TypeSupport<T>::Wire wire;
    TypeSupport<T>::to_wire(message, wire);
  }
  template <class T>
  static std::vector<std::uint8_t> serialize(const T& message) {
    return fastdds::serialize(message);
  }
  template <class T>
  static T deserialize(std::span<const std::uint8_t> payload) {
    return fastdds::deserialize<T>(payload);
  }
};

}  // namespace
}  // namespace vtt::dds::fastdds

namespace vtt::msg::test {
INSTANTIATE_TYPED_TEST_SUITE_P(Fastdds, TypeSupportSuite, dds::fastdds::FastddsAdapter);
}  // namespace vtt::msg::test
