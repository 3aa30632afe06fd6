#pragma once
/// An MCAP reader and checker (MCAP format specification, major version 0): reads a whole file
/// and verifies what the spec lets a reader verify: both magics, record framing, the Header
/// first and the Footer last, chunk CRCs and sizes, the Data End CRC of the data section, the
/// Footer's summary CRC, that Message Index records point at the messages they name, and that
/// summary copies of schemas and channels equal the data-section records.
/// Chunks may be uncompressed or zstd (rosbag2's default); lz4 is refused with a clear error.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ros2/mcap/records.hpp"

namespace vtt::mcap {

struct McapFile {
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;  ///< in file order
  std::vector<Metadata> metadata;
  std::optional<Statistics> statistics;  ///< from the summary, when present
  std::uint32_t chunk_count = 0;
  std::uint32_t chunk_index_count = 0;    ///< Chunk Index records in the summary
  std::uint32_t message_index_count = 0;  ///< Message Index records checked
  bool data_crc_checked = false;          ///< Data End carried a non-zero CRC and it matched
  bool summary_crc_checked = false;       ///< the Footer carried a non-zero CRC and it matched
};

/// Reads `path`. Throws std::runtime_error naming the file, the byte offset and what is wrong.
McapFile read_mcap(const std::string& path);

/// The same over bytes already in memory; `name` is used in errors.
McapFile parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace vtt::mcap
