#include "ros2/mcap/mcap_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <utility>

#include "ros2/mcap/chunk_compression.hpp"
#include "ros2/mcap/crc32.hpp"

namespace vtt::mcap {
namespace {

struct Record {
  Opcode op;
  std::uint64_t offset;  ///< of the opcode byte
  std::span<const std::uint8_t> body;
};

class Parser {
 public:
  Parser(const std::vector<std::uint8_t>& bytes, std::string name)
      : bytes_(bytes), name_(std::move(name)) {}
  McapFile run();

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw std::runtime_error(name_ + ": byte " + std::to_string(at) + ": " + what);
  }
  Record next_record(std::span<const std::uint8_t> area, std::uint64_t& at, std::uint64_t base);
  void data_record(const Record& r);
  void chunk(const Record& r);
  void message_index(const Record& r);
  void summary_record(const Record& r);
  void footer(const Record& r);
  static Schema schema(ByteReader& in);
  static Channel channel(ByteReader& in);
  static Message message(ByteReader& in);

  const std::vector<std::uint8_t>& bytes_;
  std::string name_;
  McapFile file_;
  std::set<std::uint64_t> chunk_offsets_;  // file offsets of the chunks seen
  std::vector<std::uint8_t> last_chunk_;   // its records, decompressed (message indexes follow it)
  bool in_summary_ = false;
  std::uint64_t summary_start_seen_ = 0;
};

Record Parser::next_record(std::span<const std::uint8_t> area, std::uint64_t& at,
                           std::uint64_t base) {
  ByteReader in(area.subspan(static_cast<std::size_t>(at)), name_ + " record");
  if (in.remaining() < 9) {
    fail(base + at, "truncated record header");
  }
  const auto op = static_cast<Opcode>(in.u8());
  const std::uint64_t length = in.u64();
  if (length > in.remaining()) {
    fail(base + at, "record length " + std::to_string(length) + " runs past the end");
  }
  Record r{op, base + at, in.bytes(length)};
  at += 9 + length;
  return r;
}

Schema Parser::schema(ByteReader& in) {
  Schema s;
  s.id = in.u16();
  s.name = in.string();
  s.encoding = in.string();
  const auto data = in.bytes(in.u32());
  s.data.assign(data.begin(), data.end());
  return s;
}

Channel Parser::channel(ByteReader& in) {
  Channel c;
  c.id = in.u16();
  c.schema_id = in.u16();
  c.topic = in.string();
  c.message_encoding = in.string();
  c.metadata = in.string_map();
  return c;
}

Message Parser::message(ByteReader& in) {
  Message m;
  m.channel_id = in.u16();
  m.sequence = in.u32();
  m.log_time = in.u64();
  m.publish_time = in.u64();
  const auto data = in.bytes(in.remaining());
  m.data.assign(data.begin(), data.end());
  return m;
}

// Schema, Channel and Message records, in the data section or inside a chunk.
void Parser::data_record(const Record& r) {
  ByteReader in(r.body, name_ + " record at " + std::to_string(r.offset));
  switch (r.op) {
    case Opcode::kSchema: {
      Schema s = schema(in);
      if (s.id == 0) {
        return;  // the spec: a schema id of zero is invalid and ignored
      }
      const auto [it, inserted] = file_.schemas.emplace(s.id, s);
      if (!inserted && (it->second.name != s.name || it->second.data != s.data)) {
        fail(r.offset, "schema " + std::to_string(s.id) + " redefined differently");
      }
      return;
    }
    case Opcode::kChannel: {
      Channel c = channel(in);
      if (c.schema_id != 0 && !file_.schemas.contains(c.schema_id)) {
        fail(r.offset,
             "channel " + c.topic + " refers to unknown schema " + std::to_string(c.schema_id));
      }
      const auto [it, inserted] = file_.channels.emplace(c.id, c);
      if (!inserted && (it->second.topic != c.topic || it->second.metadata != c.metadata)) {
        fail(r.offset, "channel " + std::to_string(c.id) + " redefined differently");
      }
      return;
    }
    case Opcode::kMessage: {
      Message m = message(in);
      if (!file_.channels.contains(m.channel_id)) {
        fail(r.offset, "message on unknown channel " + std::to_string(m.channel_id));
      }
      file_.messages.push_back(std::move(m));
      return;
    }
    default:
      fail(r.offset,
           "record opcode " + std::to_string(static_cast<int>(r.op)) + " is not allowed here");
  }
}

void Parser::chunk(const Record& r) {
  ByteReader in(r.body, name_ + " chunk at " + std::to_string(r.offset));
  in.u64();  // message_start_time
  in.u64();  // message_end_time
  const std::uint64_t uncompressed_size = in.u64();
  const std::uint32_t crc = in.u32();
  const std::string compression = in.string();
  const std::uint64_t records_size = in.u64();
  const auto stored = in.bytes(records_size);
  if (!compression_supported(compression)) {
    fail(r.offset, "chunk compression '" + compression + "' is not supported (only none, zstd)");
  }
  try {
    last_chunk_ = decompress(compression, stored, uncompressed_size);
  } catch (const std::runtime_error& e) {
    fail(r.offset, e.what());
  }
  if (crc != 0 && crc32(last_chunk_) != crc) {
    fail(r.offset, "chunk CRC mismatch");
  }
  // Offsets in errors inside a compressed chunk are relative to its decompressed records.
  const std::uint64_t base = compression.empty() ? r.offset + 9 + in.offset() - records_size : 0;
  std::uint64_t at = 0;
  while (at < last_chunk_.size()) {
    data_record(next_record(last_chunk_, at, base));
  }
  chunk_offsets_.insert(r.offset);
  ++file_.chunk_count;
}

// Every (log_time, offset) must name a Message record of this channel in the preceding chunk.
void Parser::message_index(const Record& r) {
  ByteReader in(r.body, name_ + " message index at " + std::to_string(r.offset));
  const std::uint16_t channel_id = in.u16();
  ByteReader entries(in.bytes(in.u32()), name_ + " message index entries");
  while (entries.remaining() > 0) {
    const std::uint64_t log_time = entries.u64();
    const std::uint64_t at = entries.u64();
    if (at + 9 + 2 + 4 + 8 > last_chunk_.size() ||
        last_chunk_[static_cast<std::size_t>(at)] != static_cast<std::uint8_t>(Opcode::kMessage)) {
      fail(r.offset, "message index entry does not point at a message record");
    }
    const std::span<const std::uint8_t> chunk(last_chunk_);
    ByteReader m(chunk.subspan(static_cast<std::size_t>(at + 9)), "indexed message");
    const std::uint16_t channel = m.u16();
    m.u32();
    if (channel != channel_id || m.u64() != log_time) {
      fail(r.offset, "message index entry names another channel or log time");
    }
  }
  ++file_.message_index_count;
}

void Parser::summary_record(const Record& r) {
  ByteReader in(r.body, name_ + " summary record at " + std::to_string(r.offset));
  switch (r.op) {
    case Opcode::kSchema: {
      const Schema s = schema(in);
      const auto it = file_.schemas.find(s.id);
      if (it == file_.schemas.end() || it->second.name != s.name || it->second.data != s.data) {
        fail(r.offset, "summary schema " + std::to_string(s.id) + " differs from the data section");
      }
      return;
    }
    case Opcode::kChannel: {
      const Channel c = channel(in);
      const auto it = file_.channels.find(c.id);
      if (it == file_.channels.end() || it->second.topic != c.topic ||
          it->second.schema_id != c.schema_id || it->second.metadata != c.metadata) {
        fail(r.offset,
             "summary channel " + std::to_string(c.id) + " differs from the data section");
      }
      return;
    }
    case Opcode::kChunkIndex: {
      in.u64();
      in.u64();
      const std::uint64_t chunk_offset = in.u64();
      if (!chunk_offsets_.contains(chunk_offset)) {
        fail(r.offset,
             "chunk index points at " + std::to_string(chunk_offset) + ", no chunk there");
      }
      ++file_.chunk_index_count;
      return;
    }
    case Opcode::kStatistics: {
      Statistics st;
      st.message_count = in.u64();
      st.schema_count = in.u16();
      st.channel_count = in.u32();
      st.attachment_count = in.u32();
      st.metadata_count = in.u32();
      st.chunk_count = in.u32();
      st.message_start_time = in.u64();
      st.message_end_time = in.u64();
      ByteReader counts(in.bytes(in.u32()), name_ + " statistics counts");
      while (counts.remaining() > 0) {
        const std::uint16_t channel = counts.u16();
        st.channel_message_counts[channel] = counts.u64();
      }
      file_.statistics = st;
      return;
    }
    case Opcode::kMetadataIndex:
    case Opcode::kAttachmentIndex:
    case Opcode::kSummaryOffset:
      return;
    default:
      fail(r.offset, "record opcode " + std::to_string(static_cast<int>(r.op)) +
                         " is not allowed in the summary");
  }
}

void Parser::footer(const Record& r) {
  ByteReader in(r.body, name_ + " footer");
  const std::uint64_t summary_start = in.u64();
  in.u64();  // summary_offset_start
  const std::uint32_t crc = in.u32();
  if (summary_start != 0 && summary_start != summary_start_seen_) {
    fail(r.offset, "footer summary_start " + std::to_string(summary_start) +
                       " is not where the summary starts (" + std::to_string(summary_start_seen_) +
                       ")");
  }
  if (crc != 0 && summary_start != 0) {
    const auto covered =
        std::span(bytes_).subspan(static_cast<std::size_t>(summary_start),
                                  static_cast<std::size_t>(r.offset + 9 + 16 - summary_start));
    if (crc32(covered) != crc) {
      fail(r.offset, "summary CRC mismatch");
    }
    file_.summary_crc_checked = true;
  }
}

McapFile Parser::run() {
  if (bytes_.size() < 2 * kMagic.size() + 9 ||
      !std::equal(kMagic.begin(), kMagic.end(), bytes_.begin()) ||
      !std::equal(kMagic.begin(), kMagic.end(), bytes_.end() - kMagic.size())) {
    fail(0, "not an MCAP file (magic missing at the start or the end)");
  }
  const auto area = std::span(bytes_).first(bytes_.size() - kMagic.size());
  std::uint64_t at = kMagic.size();
  const Record first = next_record(area, at, 0);
  if (first.op != Opcode::kHeader) {
    fail(first.offset, "the first record is not a Header");
  }
  ByteReader header(first.body, name_ + " header");
  file_.header.profile = header.string();
  file_.header.library = header.string();
  while (true) {
    if (at >= area.size()) {
      fail(at, "no Footer record");
    }
    const Record r = next_record(area, at, 0);
    if (r.op == Opcode::kFooter) {
      if (!in_summary_) {
        fail(r.offset, "Footer before Data End");
      }
      footer(r);
      break;
    }
    if (in_summary_) {
      summary_record(r);
      continue;
    }
    switch (r.op) {
      case Opcode::kChunk:
        chunk(r);
        break;
      case Opcode::kMessageIndex:
        message_index(r);
        break;
      case Opcode::kMetadata: {
        ByteReader in(r.body, name_ + " metadata");
        Metadata m;
        m.name = in.string();
        m.metadata = in.string_map();
        file_.metadata.push_back(std::move(m));
        break;
      }
      case Opcode::kAttachment:
        break;
      case Opcode::kDataEnd: {
        ByteReader in(r.body, name_ + " data end");
        const std::uint32_t crc = in.u32();
        if (crc != 0) {
          if (crc32(std::span(bytes_).first(static_cast<std::size_t>(r.offset))) != crc) {
            fail(r.offset, "data section CRC mismatch");
          }
          file_.data_crc_checked = true;
        }
        in_summary_ = true;
        summary_start_seen_ = at;
        break;
      }
      case Opcode::kHeader:
        fail(r.offset, "a second Header record");
      default:
        data_record(r);
    }
  }
  if (at != area.size()) {
    fail(at, "bytes between the Footer and the closing magic");
  }
  return std::move(file_);
}

}  // namespace

McapFile parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  return Parser(bytes, name).run();
}

McapFile read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open MCAP file " + path + ": " + std::strerror(errno));
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return parse_mcap(bytes, path);
}

}  // namespace vtt::mcap
