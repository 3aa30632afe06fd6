#include "ros2/mcap/chunk_compression.hpp"

#include <zstd.h>

#include <stdexcept>

namespace vtt::mcap {
namespace {

// Caps what a corrupt chunk header can make us allocate.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 32U;

[[noreturn]] void unsupported(std::string_view compression) {
  throw std::invalid_argument("MCAP chunk compression '" + std::string(compression) +
                              "' is not supported (only none and zstd)");
}

}  // namespace

bool compression_supported(std::string_view compression) {
  return compression.empty() || compression == "zstd";
}

std::vector<std::uint8_t> compress(std::string_view compression,
                                   std::span<const std::uint8_t> data) {
  if (compression.empty()) {
    return {data.begin(), data.end()};
  }
  if (compression != "zstd") {
    unsupported(compression);
  }
  std::vector<std::uint8_t> out(ZSTD_compressBound(data.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), 3);
  if (ZSTD_isError(n) != 0U) {
    throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  }
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> decompress(std::string_view compression,
                                     std::span<const std::uint8_t> data,
                                     std::uint64_t uncompressed_size) {
  if (compression.empty()) {
    if (data.size() != uncompressed_size) {
      throw std::runtime_error("uncompressed chunk of " + std::to_string(data.size()) +
                               " bytes, its header says " + std::to_string(uncompressed_size));
    }
    return {data.begin(), data.end()};
  }
  if (compression != "zstd") {
    unsupported(compression);
  }
  if (uncompressed_size > kMaxChunkBytes) {
    throw std::runtime_error("zstd chunk claims " + std::to_string(uncompressed_size) + " bytes");
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(uncompressed_size));
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), data.data(), data.size());
  if (ZSTD_isError(n) != 0U) {
    throw std::runtime_error(std::string("corrupt zstd chunk: ") + ZSTD_getErrorName(n));
  }
  if (n != uncompressed_size) {
    throw std::runtime_error("zstd chunk decompressed to " + std::to_string(n) + " bytes, not " +
                             std::to_string(uncompressed_size));
  }
  return out;
}

}  // namespace vtt::mcap
