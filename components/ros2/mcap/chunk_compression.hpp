#pragma once
/// Chunk compression of MCAP files: "" (none) and "zstd" (libzstd), the default of rosbag2's
/// MCAP writer, so bags recorded by ROS 2 can be read and played.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vtt::mcap {

/// True for "" and "zstd".
bool compression_supported(std::string_view compression);

/// `data` compressed with `compression`. Throws std::invalid_argument for an unsupported name,
/// std::runtime_error when the compressor fails.
std::vector<std::uint8_t> compress(std::string_view compression,
                                   std::span<const std::uint8_t> data);

/// `data` decompressed to exactly `uncompressed_size` bytes. Throws std::runtime_error naming
/// the compression for corrupt data or a size that does not match, std::invalid_argument for an
/// unsupported compression.
std::vector<std::uint8_t> decompress(std::string_view compression,
                                     std::span<const std::uint8_t> data,
                                     std::uint64_t uncompressed_size);

}  // namespace vtt::mcap
