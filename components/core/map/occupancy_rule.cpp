#include "core/map/occupancy_rule.hpp"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace vtt::map {

bool parse_map_mode(std::string_view text, MapMode& mode) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "trinary") {
    mode = MapMode::kTrinary;
  } else if (lower == "scale") {
    mode = MapMode::kScale;
  } else if (lower == "raw") {
    mode = MapMode::kRaw;
  } else {
    return false;
  }
  return true;
}

std::string_view map_mode_name(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "?";
}

std::int8_t pixel_occupancy(const OccupancyRule& rule, std::uint8_t gray, std::uint8_t alpha) {
  if (rule.mode == MapMode::kRaw) {
    // map_server casts the byte to int8 (128..255 wrap to negative) and keeps 0..100.
    return gray <= 100 ? static_cast<std::int8_t>(gray) : kUnknown;
  }
  if (alpha < 255) return kUnknown;
  // Float throughout, as map_server's Eigen code: the double thresholds become floats.
  float n = static_cast<float>(gray) / 255.0F;
  if (!rule.negate) n = 1.0F - n;
  const auto occupied = static_cast<float>(rule.occupied_thresh);
  const auto free = static_cast<float>(rule.free_thresh);
  if (n <= free) return kFree;
  if (n >= occupied) return kOccupied;
  if (rule.mode == MapMode::kScale) {
    // Here free < n < occupied, so the ratio lies in (0, 1) up to float rounding.
    const auto span = static_cast<float>(rule.occupied_thresh - rule.free_thresh);
    const float scaled = ((n - free) / span) * 100.0F;
    return static_cast<std::int8_t>(std::round(scaled));
  }
  return kUnknown;
}

OccupancyGrid grid_from_image(const GrayImage& image, const OccupancyRule& rule,
                              const GridGeometry& geometry) {
  const auto w = static_cast<std::size_t>(image.width);
  const auto h = static_cast<std::size_t>(image.height);
  if (image.width < 0 || image.height < 0 || image.gray.size() != w * h ||
      (!image.alpha.empty() && image.alpha.size() != w * h)) {
    throw std::invalid_argument("grid_from_image: pixel buffer does not match " +
                                std::to_string(image.width) + " x " + std::to_string(image.height));
  }
  OccupancyGrid grid;
  grid.width = image.width;
  grid.height = image.height;
  grid.geometry = geometry;
  grid.cells.resize(w * h);
  // 256 x 2 possible inputs: a table (the rule is evaluated exactly as pixel_occupancy does).
  std::int8_t opaque[256];
  for (int g = 0; g < 256; ++g) opaque[g] = pixel_occupancy(rule, static_cast<std::uint8_t>(g));
  const std::int8_t translucent = pixel_occupancy(rule, 0, 0);  // raw mode ignores alpha
  for (std::size_t row = 0; row < h; ++row) {
    const std::size_t src = row * w;
    const std::size_t dst = (h - 1 - row) * w;  // image top row -> grid row height - 1
    for (std::size_t i = 0; i < w; ++i) {
      const std::uint8_t g = image.gray[src + i];
      const bool opaque_pixel = image.alpha.empty() || image.alpha[src + i] == 255;
      grid.cells[dst + i] = (opaque_pixel || rule.mode == MapMode::kRaw) ? opaque[g] : translucent;
    }
  }
  return grid;
}

}  // namespace vtt::map
