#pragma once
/// MCAP records as plain structs (the MCAP format specification, major version 0), and the
/// little-endian encoding helpers both the writer and the reader use.
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vtt::mcap {

/// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': first and last 8 bytes of every MCAP file.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Header {
  std::string profile;  ///< "ros2" for rosbag2 files
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;  ///< never 0
  std::string name;      ///< "pkg/msg/Type" in the ros2 profile
  std::string encoding;  ///< "ros2msg"
  std::vector<std::uint8_t> data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;                            ///< the ROS name, "/vtt/tube"
  std::string message_encoding;                 ///< "cdr"
  std::map<std::string, std::string> metadata;  ///< "offered_qos_profiles", "topic_type_hash"
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      ///< ns (receive time)
  std::uint64_t publish_time = 0;  ///< ns (send time; log time if unknown)
  std::vector<std::uint8_t> data;  ///< the serialized message (CDR with its 4-byte header)
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

/// Appends little-endian fields and MCAP's length-prefixed types to a byte buffer.
class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(std::span<const std::uint8_t> data) {
    bytes_.insert(bytes_.end(), data.begin(), data.end());
  }
  /// uint32 length + UTF-8 bytes. Throws std::length_error past 4 GiB.
  void string(std::string_view s);
  /// uint32 length-prefixed bytes.
  void bytes32(std::span<const std::uint8_t> data);
  void string_map(const std::map<std::string, std::string>& map);
  /// Overwrites 8 bytes at `at` (for a length known only later).
  void patch_u64(std::size_t at, std::uint64_t v);
  std::size_t size() const { return bytes_.size(); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }
  void clear() { bytes_.clear(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) {
      bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
  std::vector<std::uint8_t> bytes_;
};

/// Reads little-endian fields from a record body; every read checks the remaining size and
/// throws std::runtime_error naming `what` and the offset when the record is too short.
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> data, std::string what)
      : data_(data), what_(std::move(what)) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string string();
  std::span<const std::uint8_t> bytes(std::uint64_t n);
  std::map<std::string, std::string> string_map();
  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return data_.size() - offset_; }

 private:
  std::uint64_t le(int n);
  void need(std::uint64_t n) const;
  std::span<const std::uint8_t> data_;
  std::string what_;
  std::size_t offset_ = 0;
};

}  // namespace vtt::mcap
