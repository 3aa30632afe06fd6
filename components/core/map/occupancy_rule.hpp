#pragma once
/// How Nav2's map_server turns an image pixel into an occupancy value (nav2_map_server
/// map_io.cpp, loadMapFromFile, ros-navigation/navigation2 at a3a97043, 2026-08), reproduced
/// rule by rule so that a map reads here as it reads there:
///
///   trinary, scale  n = float(gray) / 255.0f, and n = 1.0f - n unless negate (so by default
///                   black is occupied); all in float, thresholds converted to float.
///                   n >= occupied_thresh -> 100; then n <= free_thresh -> 0 (free wins when
///                   both hold); otherwise -1 (trinary) or, in scale mode, for
///                   free_thresh < n < occupied_thresh, round(((n - free) / (occupied - free))
///                   * 100) in float (round half away from zero).
///                   A pixel with alpha < 255 is -1 (unknown).
///   raw             the gray byte itself as int8 (0..100 kept, anything else -1); negate and
///                   alpha are ignored.
///
/// Older map_server versions compared strictly (n > occupied_thresh, n < free_thresh) in double;
/// the rule above is the current one.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/map/occupancy_grid.hpp"

namespace vtt::map {

enum class MapMode { kTrinary, kScale, kRaw };

/// "trinary", "scale", "raw" (any case, as map_server accepts); false if unknown.
bool parse_map_mode(std::string_view text, MapMode& mode);
std::string_view map_mode_name(MapMode mode);

/// The YAML's pixel interpretation keys. Thresholds in [0, 1].
struct OccupancyRule {
  MapMode mode = MapMode::kTrinary;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
};

/// The occupancy value of one pixel: gray 0..255 (the image's gray level), alpha 0..255
/// (255 = opaque).
std::int8_t pixel_occupancy(const OccupancyRule& rule, std::uint8_t gray, std::uint8_t alpha = 255);

/// A decoded 8-bit image, rows top first as stored in the file.
struct GrayImage {
  int width = 0;
  int height = 0;
  /// width * height gray levels, row-major, row 0 = the image's top row.
  std::vector<std::uint8_t> gray;
  /// Empty (every pixel opaque) or width * height alpha values.
  std::vector<std::uint8_t> alpha;
};

/// The grid map_server builds from the image: every pixel through pixel_occupancy, the rows
/// flipped so that row 0 is the image's bottom row. Precondition: the image's vectors have
/// width * height entries (alpha may be empty).
OccupancyGrid grid_from_image(const GrayImage& image, const OccupancyRule& rule,
                              const GridGeometry& geometry);

}  // namespace vtt::map
