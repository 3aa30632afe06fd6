#pragma once
/// Serialization of plain messages exactly as Cyclone DDS encodes them: XCDR1 little endian
/// through the generated descriptor's ops (dds_stream_write), prefixed with the 4-byte
/// encapsulation header (00 01 00 00). Vendor-neutral signature, so tests and tools can compare
/// vendors byte for byte.
#include <cstdint>
#include <span>
#include <vector>

namespace vtt::dds::cyclonedds {

/// The serialized payload of `message` (encapsulation header included).
/// Defined for every T with a TypeSupport<T>. Throws std::runtime_error if serialization fails.
template <class T>
std::vector<std::uint8_t> serialize(const T& message);

/// Decodes an XCDR1 little-endian payload (header 00 01 00 00). Throws std::runtime_error on a
/// wrong header or a payload that Cyclone's normalizer rejects (truncated, bad lengths).
template <class T>
T deserialize(std::span<const std::uint8_t> payload);

}  // namespace vtt::dds::cyclonedds
