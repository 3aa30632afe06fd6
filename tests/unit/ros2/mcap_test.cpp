// MCAP writer and reader: the reader checks every CRC, offset and index the writer produces;
// byte-level checks pin the layout to the specification independently of our reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ros2/mcap/crc32.hpp"
#include "ros2/mcap/mcap_reader.hpp"
#include "ros2/mcap/mcap_writer.hpp"

namespace vtt::mcap {
namespace {

std::vector<std::uint8_t> bytes_of(std::string_view s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) {
    v |= static_cast<std::uint64_t>(b.at(at + static_cast<std::size_t>(i))) << (8 * i);
  }
  return v;
}

class McapTest : public ::testing::Test {
 protected:
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("vtt_mcap_test_" + std::to_string(::getpid()) + ".mcap"))
                          .string();
  void TearDown() override { std::filesystem::remove(path_); }

  // Two schemas, three channels, `n` messages spread over them; small chunks when asked.
  void write_sample(int n, std::size_t chunk_size, const std::string& compression = "") {
    McapWriter w(path_, {.profile = "ros2",
                         .library = "test",
                         .chunk_size = chunk_size,
                         .compression = compression});
    const auto s1 = w.add_schema("a_msgs/msg/A", "ros2msg", "int32 x\n");
    const auto s2 = w.add_schema("b_msgs/msg/B", "ros2msg", "string s\n");
    w.add_channel(s1, "/a", "cdr", {{"offered_qos_profiles", "- depth: 1\n"}});
    w.add_channel(s2, "/b", "cdr", {});
    w.add_channel(s1, "/a2", "cdr", {{"k", "v"}});
    w.write_metadata({"rosbag2", {{"serialized_metadata", "x: 1\n"}}});
    for (int i = 0; i < n; ++i) {
      Message m;
      m.channel_id = static_cast<std::uint16_t>(i % 3);
      m.sequence = static_cast<std::uint32_t>(i);
      m.log_time = 1'000'000'000ULL + 1000ULL * static_cast<std::uint64_t>(i);
      m.publish_time = m.log_time - 7;
      m.data = {0, 1, 0, 0, static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i >> 8)};
      w.write(m);
    }
    w.close();
  }
};

TEST(Crc32, KnownValues) {
  EXPECT_EQ(crc32(bytes_of("123456789")), 0xCBF43926U);
  EXPECT_EQ(crc32(bytes_of("")), 0U);
  const auto a = bytes_of("1234");
  const auto b = bytes_of("56789");
  EXPECT_EQ(crc32_final(crc32_update(crc32_update(kCrc32Init, a), b)), 0xCBF43926U);
}

TEST_F(McapTest, RoundTripWithManyChunks) {
  write_sample(500, 256);
  const McapFile f = read_mcap(path_);
  EXPECT_EQ(f.header.profile, "ros2");
  EXPECT_EQ(f.header.library, "test");
  ASSERT_EQ(f.schemas.size(), 2U);
  EXPECT_EQ(f.schemas.at(2).name, "b_msgs/msg/B");
  EXPECT_EQ(std::string(f.schemas.at(1).data.begin(), f.schemas.at(1).data.end()), "int32 x\n");
  ASSERT_EQ(f.channels.size(), 3U);
  EXPECT_EQ(f.channels.at(0).metadata.at("offered_qos_profiles"), "- depth: 1\n");
  EXPECT_EQ(f.channels.at(2).schema_id, 1);
  ASSERT_EQ(f.messages.size(), 500U);
  for (int i = 0; i < 500; ++i) {
    const Message& m = f.messages[static_cast<std::size_t>(i)];
    EXPECT_EQ(m.channel_id, i % 3);
    EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i));
    EXPECT_EQ(m.log_time, 1'000'000'000ULL + 1000ULL * static_cast<std::uint64_t>(i));
    EXPECT_EQ(m.publish_time, m.log_time - 7);
    EXPECT_EQ(m.data.at(4), static_cast<std::uint8_t>(i));
  }
  EXPECT_GT(f.chunk_count, 10U);
  EXPECT_EQ(f.chunk_index_count, f.chunk_count);
  EXPECT_GE(f.message_index_count, f.chunk_count);
  EXPECT_TRUE(f.data_crc_checked);
  EXPECT_TRUE(f.summary_crc_checked);
  ASSERT_TRUE(f.statistics.has_value());
  EXPECT_EQ(f.statistics->message_count, 500U);
  EXPECT_EQ(f.statistics->schema_count, 2U);
  EXPECT_EQ(f.statistics->channel_count, 3U);
  EXPECT_EQ(f.statistics->chunk_count, f.chunk_count);
  EXPECT_EQ(f.statistics->metadata_count, 1U);
  EXPECT_EQ(f.statistics->message_start_time, 1'000'000'000ULL);
  EXPECT_EQ(f.statistics->message_end_time, 1'000'000'000ULL + 499'000ULL);
  EXPECT_EQ(f.statistics->channel_message_counts.at(1), 167U);
  ASSERT_EQ(f.metadata.size(), 1U);
  EXPECT_EQ(f.metadata[0].metadata.at("serialized_metadata"), "x: 1\n");
}

// The layout read straight from the bytes, per the specification.
TEST_F(McapTest, LayoutFollowsTheSpecification) {
  write_sample(3, 1 << 20);
  const auto b = read_all(path_);
  ASSERT_GT(b.size(), 16U);
  const std::vector<std::uint8_t> magic(kMagic.begin(), kMagic.end());
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 8), magic);
  EXPECT_EQ(std::vector<std::uint8_t>(b.end() - 8, b.end()), magic);
  EXPECT_EQ(b[8], 0x01);  // Header
  const std::uint64_t header_length = le64(b, 9);
  EXPECT_EQ(header_length, 4U + 4U + 4U + 4U);  // "ros2", "test"
  EXPECT_EQ(std::string(b.begin() + 21, b.begin() + 25), "ros2");
  // Footer: opcode 2, length 20, then summary_start, summary_offset_start, crc, then magic.
  const std::size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(b[footer], 0x02);
  EXPECT_EQ(le64(b, footer + 1), 20U);
  const std::uint64_t summary_start = le64(b, footer + 9);
  const std::uint64_t summary_offset_start = le64(b, footer + 17);
  ASSERT_LT(summary_start, summary_offset_start);
  // The record just before the summary is Data End (opcode 0x0F, length 4).
  EXPECT_EQ(b[summary_start - 13], 0x0F);
  EXPECT_EQ(le64(b, summary_start - 12), 4U);
  // Summary offsets: 0x0E records of 17 bytes, each naming a group that starts with its opcode.
  for (std::size_t at = summary_offset_start; at < footer; at += 9 + 17) {
    ASSERT_EQ(b[at], 0x0E);
    const std::uint8_t group = b[at + 9];
    const std::uint64_t group_start = le64(b, at + 10);
    EXPECT_EQ(b[group_start], group);
  }
  const std::uint32_t crc = static_cast<std::uint32_t>(b[footer + 25]) |
                            static_cast<std::uint32_t>(b[footer + 26]) << 8 |
                            static_cast<std::uint32_t>(b[footer + 27]) << 16 |
                            static_cast<std::uint32_t>(b[footer + 28]) << 24;
  EXPECT_EQ(crc32(std::span(b).subspan(summary_start, footer + 25 - summary_start)), crc);
}

TEST_F(McapTest, CorruptionIsDetected) {
  write_sample(50, 128);
  const auto good = read_all(path_);
  // Flip one byte at a series of positions: every flip must be reported, none may pass.
  int detected = 0;
  int tried = 0;
  for (std::size_t at = 0; at < good.size(); at += 37) {
    auto bad = good;
    bad[at] ^= 0x5A;
    ++tried;
    try {
      parse_mcap(bad, "flipped");
    } catch (const std::runtime_error&) {
      ++detected;
    }
  }
  EXPECT_EQ(detected, tried);
  auto truncated = good;
  truncated.resize(good.size() - 3);
  EXPECT_THROW(parse_mcap(truncated, "truncated"), std::runtime_error);
}

// rosbag2 writes zstd chunks by default: they round-trip and corruption inside them is found.
TEST_F(McapTest, ZstdChunksRoundTrip) {
  write_sample(300, 4096, "zstd");
  const McapFile f = read_mcap(path_);
  ASSERT_EQ(f.messages.size(), 300U);
  EXPECT_EQ(f.messages[299].data.at(4), static_cast<std::uint8_t>(299));
  EXPECT_GT(f.chunk_count, 1U);
  EXPECT_EQ(f.message_index_count, f.chunk_count * 3);
  const auto good = read_all(path_);
  int detected = 0;
  int tried = 0;
  for (std::size_t at = 0; at < good.size(); at += 29) {
    auto bad = good;
    bad[at] ^= 0x21;
    ++tried;
    try {
      parse_mcap(bad, "flipped");
    } catch (const std::runtime_error&) {
      ++detected;
    }
  }
  EXPECT_EQ(detected, tried);
  EXPECT_THROW(McapWriter(path_, {.compression = "lz4"}), std::invalid_argument);
}

TEST_F(McapTest, EmptyFileIsValid) {
  { McapWriter w(path_); }
  const McapFile f = read_mcap(path_);
  EXPECT_TRUE(f.messages.empty());
  EXPECT_EQ(f.header.profile, "ros2");
  ASSERT_TRUE(f.statistics.has_value());
  EXPECT_EQ(f.statistics->message_count, 0U);
}

TEST_F(McapTest, MisuseThrows) {
  McapWriter w(path_);
  EXPECT_THROW(w.add_channel(9, "/x", "cdr", {}), std::invalid_argument);
  EXPECT_THROW(w.write(Message{}), std::invalid_argument);
  w.close();
  EXPECT_THROW(w.add_schema("a/msg/A", "ros2msg", ""), std::logic_error);
  EXPECT_THROW(McapWriter("/nonexistent-dir/x.mcap"), std::runtime_error);
  EXPECT_THROW(read_mcap("/nonexistent-dir/x.mcap"), std::runtime_error);
}

}  // namespace
}  // namespace vtt::mcap
