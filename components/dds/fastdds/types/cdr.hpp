#pragma once
/// Serialization of plain messages exactly as Fast DDS puts them on the wire: XCDR1 little
/// endian, with the 4-byte encapsulation header (00 01 00 00), through the generated
/// PubSubType. Vendor-neutral signature, so tests and tools can compare vendors byte for byte.
#include <cstdint>
#include <span>
#include <vector>

namespace vtt::dds::fastdds {

/// The serialized payload of `message` (encapsulation header included).
/// Defined for every T with a TypeSupport<T>. Throws std::runtime_error if serialization fails.
template <class T>
std::vector<std::uint8_t> serialize(const T& message);

/// Decodes a payload produced by any XCDR1 writer. Throws std::runtime_error on a malformed or
/// truncated payload (the offending size is in the message).
template <class T>
T deserialize(std::span<const std::uint8_t> payload);

}  // namespace vtt::dds::fastdds
