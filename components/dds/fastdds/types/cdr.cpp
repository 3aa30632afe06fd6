// Serialization through the generated PubSubType, exactly as a Fast DDS DataWriter does it.
#include "dds/fastdds/types/cdr.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

#include "dds/fastdds/types/wire.hpp"
#include "dds/messages/message_types.hpp"

namespace vtt::dds::fastdds {

template <class T>
std::vector<std::uint8_t> serialize(const T& message) {
  using Support = TypeSupport<T>;
  typename Support::Wire wire;
  Support::to_wire(message, wire);
  typename Support::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&wire)());
  if (!type.serialize(&wire, &payload)) {
    throw std::runtime_error(std::string("Fast DDS could not serialize a ") + type.getName());
  }
  return {payload.data, payload.data + payload.length};
}

template <class T>
T deserialize(std::span<const std::uint8_t> payload) {
  using Support = TypeSupport<T>;
  typename Support::PubSubType type;
  const auto size = static_cast<std::uint32_t>(payload.size());
  if (size != payload.size() || size < 4) {
    throw std::runtime_error("payload of " + std::to_string(payload.size()) + " bytes is not a " +
                             std::string(type.getName()));
  }
  eprosima::fastrtps::rtps::SerializedPayload_t buffer(size);
  std::memcpy(buffer.data, payload.data(), size);
  buffer.length = size;
  typename Support::Wire wire;
  bool ok = false;
  try {
    // Fast CDR throws more than the NotEnoughMemoryException the generated code catches.
    ok = type.deserialize(&buffer, &wire);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("malformed ") + type.getName() + " payload of " +
                             std::to_string(size) + " bytes: " + e.what());
  }
  if (!ok) {
    throw std::runtime_error(std::string("truncated ") + type.getName() + " payload of " +
                             std::to_string(size) + " bytes");
  }
  T message;
  Support::from_wire(wire, message);
  return message;
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T)                                   \
  template std::vector<std::uint8_t> serialize<T>(const T&); \
  template T deserialize<T>(std::span<const std::uint8_t>);
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace vtt::dds::fastdds
