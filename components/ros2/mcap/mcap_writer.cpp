#include "ros2/mcap/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "ros2/mcap/chunk_compression.hpp"

namespace vtt::mcap {
namespace {

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : file_(path, std::ios::binary | std::ios::trunc), path_(path), options_(std::move(options)) {
  if (!compression_supported(options_.compression)) {
    throw std::invalid_argument("MCAP chunk compression '" + options_.compression +
                                "' is not supported (only none and zstd)");
  }
  if (!file_) {
    throw std::runtime_error("cannot create MCAP file " + path + ": " + std::strerror(errno));
  }
  ByteWriter magic;
  magic.raw(kMagic);
  file_.write(reinterpret_cast<const char*>(magic.bytes().data()),
              static_cast<std::streamsize>(magic.size()));
  data_crc_ = crc32_update(data_crc_, magic.bytes());
  offset_ = magic.size();
  ByteWriter header;
  header.string(options_.profile);
  header.string(options_.library);
  emit(Opcode::kHeader, header);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "vtt::mcap: closing " << path_ << " failed: " << e.what() << "\n";
  }
}

void McapWriter::emit_to(ByteWriter& out, Opcode op, const ByteWriter& body) const {
  out.u8(static_cast<std::uint8_t>(op));
  out.u64(body.size());
  out.raw(body.bytes());
}

// Writes one record to the file, keeping the offset and the data-section CRC.
void McapWriter::emit(Opcode op, const ByteWriter& body) {
  ByteWriter record;
  emit_to(record, op, body);
  file_.write(reinterpret_cast<const char*>(record.bytes().data()),
              static_cast<std::streamsize>(record.size()));
  if (!file_) {
    throw std::runtime_error("cannot write MCAP file " + path_ + ": " + std::strerror(errno));
  }
  data_crc_ = crc32_update(data_crc_, record.bytes());
  offset_ += record.size();
}

ByteWriter McapWriter::schema_body(const Schema& s) {
  ByteWriter b;
  b.u16(s.id);
  b.string(s.name);
  b.string(s.encoding);
  b.bytes32(s.data);
  return b;
}

ByteWriter McapWriter::channel_body(const Channel& c) {
  ByteWriter b;
  b.u16(c.id);
  b.u16(c.schema_id);
  b.string(c.topic);
  b.string(c.message_encoding);
  b.string_map(c.metadata);
  return b;
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  if (closed_) {
    throw std::logic_error("add_schema after close on " + path_);
  }
  Schema s;
  s.id = static_cast<std::uint16_t>(schemas_.size() + 1);
  s.name = name;
  s.encoding = encoding;
  const auto bytes = as_bytes(data);
  s.data.assign(bytes.begin(), bytes.end());
  emit_to(chunk_, Opcode::kSchema, schema_body(s));
  const auto id = s.id;
  schemas_.emplace(id, std::move(s));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      std::map<std::string, std::string> metadata) {
  if (closed_) {
    throw std::logic_error("add_channel after close on " + path_);
  }
  if (schema_id != 0 && !schemas_.contains(schema_id)) {
    throw std::invalid_argument("add_channel: unknown schema id " + std::to_string(schema_id));
  }
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, std::string(topic),
            std::string(message_encoding), std::move(metadata)};
  emit_to(chunk_, Opcode::kChannel, channel_body(c));
  const auto id = c.id;
  channels_.emplace(id, std::move(c));
  return id;
}

void McapWriter::write(const Message& m) {
  if (closed_) {
    throw std::logic_error("write after close on " + path_);
  }
  if (!channels_.contains(m.channel_id)) {
    throw std::invalid_argument("write: unknown channel id " + std::to_string(m.channel_id));
  }
  chunk_index_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  ByteWriter b;
  b.u16(m.channel_id);
  b.u32(m.sequence);
  b.u64(m.log_time);
  b.u64(m.publish_time);
  b.raw(m.data);
  emit_to(chunk_, Opcode::kMessage, b);
  chunk_start_ = chunk_has_messages_ ? std::min(chunk_start_, m.log_time) : m.log_time;
  chunk_end_ = chunk_has_messages_ ? std::max(chunk_end_, m.log_time) : m.log_time;
  chunk_has_messages_ = true;
  auto& stats = statistics_;
  stats.message_start_time =
      stats.message_count == 0 ? m.log_time : std::min(stats.message_start_time, m.log_time);
  stats.message_end_time = std::max(stats.message_end_time, m.log_time);
  ++stats.message_count;
  ++stats.channel_message_counts[m.channel_id];
  if (chunk_.size() >= options_.chunk_size) {
    flush_chunk();
  }
}

void McapWriter::write_metadata(const Metadata& metadata) {
  if (closed_) {
    throw std::logic_error("write_metadata after close on " + path_);
  }
  ByteWriter b;
  b.string(metadata.name);
  b.string_map(metadata.metadata);
  metadata_indexes_.push_back({offset_, 1 + 8 + b.size(), metadata.name});
  emit(Opcode::kMetadata, b);
  ++statistics_.metadata_count;
}

void McapWriter::flush_chunk() {
  if (chunk_.size() == 0) {
    return;
  }
  ChunkIndex index;
  index.start_time = chunk_has_messages_ ? chunk_start_ : 0;
  index.end_time = chunk_has_messages_ ? chunk_end_ : 0;
  index.offset = offset_;
  index.records_size = chunk_.size();
  const std::vector<std::uint8_t> records = compress(options_.compression, chunk_.bytes());
  index.compressed_size = records.size();
  ByteWriter b;
  b.u64(index.start_time);
  b.u64(index.end_time);
  b.u64(chunk_.size());
  b.u32(crc32(chunk_.bytes()));  // of the uncompressed records
  b.string(options_.compression);
  b.u64(records.size());
  b.raw(records);
  index.length = 1 + 8 + b.size();
  emit(Opcode::kChunk, b);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ByteWriter mi;
    mi.u16(channel);
    mi.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [log_time, record_offset] : entries) {
      mi.u64(log_time);
      mi.u64(record_offset);
    }
    index.message_index_offsets[channel] = offset_;
    emit(Opcode::kMessageIndex, mi);
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::close() {
  if (closed_) {
    return;
  }
  flush_chunk();
  ByteWriter data_end;
  data_end.u32(crc32_final(data_crc_));  // CRC of every byte before the Data End record
  emit(Opcode::kDataEnd, data_end);
  write_summary();
  closed_ = true;
  file_.close();
  if (!file_) {
    throw std::runtime_error("cannot finish MCAP file " + path_ + ": " + std::strerror(errno));
  }
}

// The summary section, Summary Offset section, Footer and closing magic.
void McapWriter::write_summary() {
  const std::uint64_t summary_start = offset_;
  ByteWriter summary;
  struct Group {
    Opcode op;
    std::uint64_t start = 0, length = 0;
  };
  std::vector<Group> groups;
  auto begin_group = [&](Opcode op) { groups.push_back({op, summary_start + summary.size(), 0}); };
  auto end_group = [&] {
    groups.back().length = summary_start + summary.size() - groups.back().start;
  };

  if (!schemas_.empty()) {
    begin_group(Opcode::kSchema);
    for (const auto& entry : schemas_) {
      emit_to(summary, Opcode::kSchema, schema_body(entry.second));
    }
    end_group();
  }
  if (!channels_.empty()) {
    begin_group(Opcode::kChannel);
    for (const auto& entry : channels_) {
      emit_to(summary, Opcode::kChannel, channel_body(entry.second));
    }
    end_group();
  }
  if (!chunk_indexes_.empty()) {
    begin_group(Opcode::kChunkIndex);
    for (const auto& ci : chunk_indexes_) {
      ByteWriter b;
      b.u64(ci.start_time);
      b.u64(ci.end_time);
      b.u64(ci.offset);
      b.u64(ci.length);
      b.u32(static_cast<std::uint32_t>(ci.message_index_offsets.size() * 10));
      for (const auto& [channel, at] : ci.message_index_offsets) {
        b.u16(channel);
        b.u64(at);
      }
      b.u64(ci.message_index_length);
      b.string(options_.compression);
      b.u64(ci.compressed_size);
      b.u64(ci.records_size);
      emit_to(summary, Opcode::kChunkIndex, b);
    }
    end_group();
  }
  if (!metadata_indexes_.empty()) {
    begin_group(Opcode::kMetadataIndex);
    for (const auto& mi : metadata_indexes_) {
      ByteWriter b;
      b.u64(mi.offset);
      b.u64(mi.length);
      b.string(mi.name);
      emit_to(summary, Opcode::kMetadataIndex, b);
    }
    end_group();
  }
  begin_group(Opcode::kStatistics);
  {
    const Statistics& s = statistics_;
    ByteWriter b;
    b.u64(s.message_count);
    b.u16(static_cast<std::uint16_t>(schemas_.size()));
    b.u32(static_cast<std::uint32_t>(channels_.size()));
    b.u32(s.attachment_count);
    b.u32(s.metadata_count);
    b.u32(s.chunk_count);
    b.u64(s.message_start_time);
    b.u64(s.message_end_time);
    b.u32(static_cast<std::uint32_t>(s.channel_message_counts.size() * 10));
    for (const auto& [channel, count] : s.channel_message_counts) {
      b.u16(channel);
      b.u64(count);
    }
    emit_to(summary, Opcode::kStatistics, b);
  }
  end_group();

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) {
    ByteWriter b;
    b.u8(static_cast<std::uint8_t>(g.op));
    b.u64(g.start);
    b.u64(g.length);
    emit_to(summary, Opcode::kSummaryOffset, b);
  }
  // Footer: its CRC covers the summary, the summary offsets and the footer up to this field.
  summary.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  summary.u64(8 + 8 + 4);
  summary.u64(summary_start);
  summary.u64(summary_offset_start);
  summary.u32(crc32(summary.bytes()));
  summary.raw(kMagic);
  file_.write(reinterpret_cast<const char*>(summary.bytes().data()),
              static_cast<std::streamsize>(summary.size()));
  if (!file_) {
    throw std::runtime_error("cannot write MCAP summary to " + path_ + ": " + std::strerror(errno));
  }
  offset_ += summary.size();
}

}  // namespace vtt::mcap
