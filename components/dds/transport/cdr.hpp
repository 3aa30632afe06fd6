#pragma once
/// Plain messages as the CDR bytes a writer of the chosen vendor puts on the wire: XCDR1 little
/// endian with the 4-byte encapsulation header (00 01 00 00). The vendors' bytes differ only in
/// Cyclone's tail padding to a multiple of 4 (counted in the header's options), and each decodes
/// the other's (tests/unit/dds/messages/cross_vendor_cdr_test). Defined for every type of
/// message_types.hpp, like Writer<T> (any other fails to link). Example (a bridge of bytes):
///   const std::vector<std::uint8_t> cdr = vtt::dds::serialize(tube, participant.vendor());
///   const auto back = vtt::dds::deserialize<vtt::msg::Tube>(cdr, participant.vendor());
#include <cstdint>
#include <span>
#include <vector>

#include "dds/transport/vendor.hpp"

namespace vtt::dds {

/// `message` as `vendor`'s writer serializes it. Throws std::runtime_error if that fails.
template <class T>
std::vector<std::uint8_t> serialize(const T& message, Vendor vendor);

/// Decodes `payload` with `vendor`'s type support (Cyclone DDS accepts little endian only).
/// Throws std::runtime_error on a malformed or truncated payload, naming its size.
template <class T>
T deserialize(std::span<const std::uint8_t> payload, Vendor vendor);

}  // namespace vtt::dds
