#include "ros2/mcap/records.hpp"

#include <limits>
#include <stdexcept>

namespace vtt::mcap {
namespace {

std::uint32_t checked_u32(std::size_t n, std::string_view what) {
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error(std::string(what) + " of " + std::to_string(n) +
                            " bytes exceeds MCAP's uint32 length");
  }
  return static_cast<std::uint32_t>(n);
}

}  // namespace

void ByteWriter::string(std::string_view s) {
  u32(checked_u32(s.size(), "string"));
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteWriter::bytes32(std::span<const std::uint8_t> data) {
  u32(checked_u32(data.size(), "byte field"));
  raw(data);
}

void ByteWriter::string_map(const std::map<std::string, std::string>& map) {
  std::size_t length = 0;
  for (const auto& [key, value] : map) {
    length += 8 + key.size() + value.size();
  }
  u32(checked_u32(length, "map"));
  for (const auto& [key, value] : map) {
    string(key);
    string(value);
  }
}

void ByteWriter::patch_u64(std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    bytes_.at(at + static_cast<std::size_t>(i)) = static_cast<std::uint8_t>(v >> (8 * i));
  }
}

void ByteReader::need(std::uint64_t n) const {
  if (n > remaining()) {
    throw std::runtime_error(what_ + ": truncated at byte " + std::to_string(offset_) + " (needs " +
                             std::to_string(n) + ", has " + std::to_string(remaining()) + ")");
  }
}

std::uint64_t ByteReader::le(int n) {
  need(static_cast<std::uint64_t>(n));
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) {
    v |= static_cast<std::uint64_t>(data_[offset_ + static_cast<std::size_t>(i)]) << (8 * i);
  }
  offset_ += static_cast<std::size_t>(n);
  return v;
}

std::string ByteReader::string() {
  const auto b = bytes(u32());
  return {b.begin(), b.end()};
}

std::span<const std::uint8_t> ByteReader::bytes(std::uint64_t n) {
  need(n);
  const auto out = data_.subspan(offset_, static_cast<std::size_t>(n));
  offset_ += static_cast<std::size_t>(n);
  return out;
}

std::map<std::string, std::string> ByteReader::string_map() {
  ByteReader inner(bytes(u32()), what_ + " map");
  std::map<std::string, std::string> map;
  while (inner.remaining() > 0) {
    std::string key = inner.string();
    map[std::move(key)] = inner.string();
  }
  return map;
}

}  // namespace vtt::mcap
