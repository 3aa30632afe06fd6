// XCDR1 serialization with Cyclone's own CDR stream code, driven by the idlc descriptor ops.
// The 4-byte encapsulation header and the tail padding are added here the way Cyclone's
// default serdata does it (pad to a multiple of 4, padding count in the options' low bits).
#include "dds/cyclonedds/types/cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsrt/bswap.h>

#include <array>
#include <stdexcept>
#include <string>

#include "dds/cyclonedds/types/wire_sample.hpp"
#include "dds/messages/message_types.hpp"

namespace vtt::dds::cyclonedds {
namespace {

constexpr std::uint32_t kXcdr1 = 1;  // CDR_ENC_VERSION_1 in dds/ddsi/q_protocol.h
constexpr std::array<std::uint8_t, 2> kCdrLe = {0x00, 0x01};  // encapsulation id CDR_LE

/// Owns a dds_ostream_t buffer.
class OutStream {
 public:
  OutStream() { dds_ostream_init(&os_, 0, kXcdr1); }
  OutStream(const OutStream&) = delete;
  OutStream& operator=(const OutStream&) = delete;
  OutStream(OutStream&&) = delete;
  OutStream& operator=(OutStream&&) = delete;
  ~OutStream() { dds_ostream_fini(&os_); }
  dds_ostream_t* get() { return &os_; }

 private:
  dds_ostream_t os_{};
};

}  // namespace

template <class T>
std::vector<std::uint8_t> serialize(const T& message) {
  const WireSample<T> wire(message);
  const dds_topic_descriptor_t* desc = TypeSupport<T>::descriptor();
  OutStream os;
  if (dds_stream_write_with_byte_order(os.get(), reinterpret_cast<const char*>(&wire.get()),
                                       desc->m_ops, DDSRT_BOSEL_LE) == nullptr) {
    throw std::runtime_error(std::string("Cyclone could not serialize a ") + desc->m_typename);
  }
  const std::uint32_t size = os.get()->m_index;
  const auto padding = static_cast<std::uint8_t>((4 - size % 4) % 4);
  std::vector<std::uint8_t> out = {kCdrLe[0], kCdrLe[1], 0x00, padding};
  out.insert(out.end(), os.get()->m_buffer, os.get()->m_buffer + size);
  out.insert(out.end(), padding, std::uint8_t{0});
  return out;
}

template <class T>
T deserialize(std::span<const std::uint8_t> payload) {
  const dds_topic_descriptor_t* desc = TypeSupport<T>::descriptor();
  if (payload.size() < 4 || payload[0] != kCdrLe[0] || payload[1] != kCdrLe[1]) {
    throw std::runtime_error(std::string("payload of ") + std::to_string(payload.size()) +
                             " bytes is not little-endian XCDR1 " + desc->m_typename);
  }
  const std::size_t padding = payload[3] & 3U;
  if (payload.size() - 4 < padding) {
    throw std::runtime_error("payload padding larger than the payload");
  }
  // Cyclone's reader trusts its input only after dds_stream_normalize has checked every
  // length against the buffer: do the same on a private copy (it may byte-swap in place).
  std::vector<std::uint8_t> body(payload.begin() + 4, payload.end() - static_cast<long>(padding));
  const auto size = static_cast<std::uint32_t>(body.size());
  const uint32_t* ops = desc->m_ops;
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(reinterpret_cast<char*>(body.data()), &offset, size,
                                /*bswap=*/false, kXcdr1, ops) == nullptr) {
    throw std::runtime_error(std::string("malformed ") + desc->m_typename + " payload of " +
                             std::to_string(payload.size()) + " bytes");
  }
  WireSample<T> wire;
  dds_istream_t is{};
  dds_istream_init(&is, size, body.data(), kXcdr1);
  dds_stream_read(&is, reinterpret_cast<char*>(&wire.get()), ops);
  dds_istream_fini(&is);
  T message;
  TypeSupport<T>::from_wire(wire.get(), message);
  return message;
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T)                                   \
  template std::vector<std::uint8_t> serialize<T>(const T&); \
  template T deserialize<T>(std::span<const std::uint8_t>);
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

}  // namespace vtt::dds::cyclonedds
