#pragma once
/// Reading a map's image file into 8-bit gray levels (and alpha), as map_server sees them.
///
/// Supported: binary and plain PGM (P5, P2) with maxval 255 (map_saver's format; other depths
/// would need GraphicsMagick's scaling, which is not reproduced and is refused), and PNG through
/// cairo: 8-bit gray or gray + alpha, and colour images whose pixels are all gray (R = G = B);
/// a pixel with differing channels is refused (map_server's colour-to-gray weights are
/// GraphicsMagick's, not reproduced). A PNG with alpha: alpha < 255 makes a pixel unknown in
/// trinary and scale modes; raw mode with a translucent PNG pixel is refused (cairo
/// premultiplies, so the gray level of such a pixel is lost).
#include <filesystem>
#include <vector>

#include "core/map/occupancy_rule.hpp"

namespace vtt::map_io {

/// Throws vtt::config::ConfigError naming the file (and for P2 the line) and what is wrong:
/// unreadable, unknown format, bad or truncated header or pixel data, unsupported depth.
map::GrayImage read_map_image(const std::filesystem::path& path);

/// The same for an image already in memory; `path` names it in errors.
map::GrayImage decode_map_image(const std::vector<unsigned char>& bytes,
                                const std::filesystem::path& path);

}  // namespace vtt::map_io
