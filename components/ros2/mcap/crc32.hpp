#pragma once
/// CRC-32 as MCAP uses it (IEEE 802.3, reflected polynomial 0xEDB88320, the zlib crc32).
#include <cstdint>
#include <span>

namespace vtt::mcap {

/// Incremental: crc32_update(crc32_update(kCrc32Init, a), b) ... then crc32_final(). A plain
/// crc32(data) equals zlib's crc32(0, data, size); crc32("123456789") = 0xCBF43926.
inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFU;
std::uint32_t crc32_update(std::uint32_t state, std::span<const std::uint8_t> data);
inline std::uint32_t crc32_final(std::uint32_t state) { return state ^ 0xFFFFFFFFU; }
inline std::uint32_t crc32(std::span<const std::uint8_t> data) {
  return crc32_final(crc32_update(kCrc32Init, data));
}

}  // namespace vtt::mcap
