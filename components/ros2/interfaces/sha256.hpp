#pragma once
/// SHA-256 (OpenSSL libcrypto), as lowercase hex.
#include <string>
#include <string_view>

namespace vtt::ros2 {

/// 64 lowercase hex digits of SHA-256(data). Throws std::runtime_error if libcrypto fails.
std::string sha256_hex(std::string_view data);

}  // namespace vtt::ros2
