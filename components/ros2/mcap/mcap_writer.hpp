#pragma once
/// An MCAP writer (MCAP format specification, major version 0), written from the spec: messages
/// in chunks (uncompressed, or zstd) with per-channel Message Index records, a summary section
/// (schemas, channels, chunk indexes, statistics, metadata indexes) grouped by opcode with Summary
/// Offset records, the data-section CRC in Data End and the summary CRC in the Footer.
///
/// Example (what rosbag2 writes for one topic):
///   vtt::mcap::McapWriter w("run.mcap", {.profile = "ros2"});
///   const auto schema = w.add_schema("geometry_msgs/msg/PoseStamped", "ros2msg", text);
///   const auto channel = w.add_channel(schema, "/pose", "cdr", {{"offered_qos_profiles", qos}});
///   w.write({.channel_id = channel, .sequence = 1, .log_time = t, .publish_time = t, .data =
///   cdr}); w.close();
#include <cstdint>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ros2/mcap/crc32.hpp"
#include "ros2/mcap/records.hpp"

namespace vtt::mcap {

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "vtt_bag 0.1";
  /// A chunk is closed once its records reach this many bytes (rosbag2's default is 768 KiB).
  std::size_t chunk_size = std::size_t{768} * 1024;
  /// Chunk compression: "" (none, what vtt_bag writes) or "zstd" (rosbag2's default).
  std::string compression{};
};

class McapWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and the Header record.
  /// Throws std::runtime_error naming the path when it cannot be written.
  McapWriter(const std::string& path, WriterOptions options = {});
  /// Closes the file if close() was not called; errors are then only printed to stderr.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Adds a schema; returns its id (1, 2, ...). `data` is e.g. the ros2msg text.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// Adds a channel on `schema_id` (0 = no schema); returns its id (0, 1, ...).
  /// Throws std::invalid_argument for an unknown schema id.
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            std::map<std::string, std::string> metadata);
  /// Appends a message (into the current chunk). Throws std::invalid_argument for an unknown
  /// channel, std::logic_error after close().
  void write(const Message& message);
  /// Writes a Metadata record (e.g. rosbag2's "rosbag2" record) into the data section.
  void write_metadata(const Metadata& metadata);
  /// Flushes the last chunk and writes Data End, the summary, the summary offsets, the Footer and
  /// the closing magic. Idempotent. Throws std::runtime_error if the file cannot be written.
  void close();

  std::uint64_t message_count() const { return statistics_.message_count; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length = 0;
    std::uint64_t records_size = 0;  ///< uncompressed
    std::uint64_t compressed_size = 0;
  };
  struct MetadataIndex {
    std::uint64_t offset = 0, length = 0;
    std::string name;
  };

  void emit(Opcode op, const ByteWriter& body);
  void emit_to(ByteWriter& out, Opcode op, const ByteWriter& body) const;
  void flush_chunk();
  void write_summary();
  static ByteWriter schema_body(const Schema& s);
  static ByteWriter channel_body(const Channel& c);

  std::ofstream file_;
  std::string path_;
  WriterOptions options_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = kCrc32Init;
  bool closed_ = false;

  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;

  // The open chunk: its records, and per channel the (log_time, offset) of its messages.
  ByteWriter chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_messages_ = false;
};

}  // namespace vtt::mcap
