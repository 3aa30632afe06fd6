#pragma once
/// An occupancy grid as nav_msgs/OccupancyGrid holds it, in the core's own types.
#include <cstdint>
#include <vector>

#include "core/interval/interval.hpp"

namespace vtt::map {

/// Cell values of nav_msgs/OccupancyGrid: 0 free, 100 occupied, 1..99 a probability (scale
/// mode), -1 unknown.
inline constexpr std::int8_t kFree = 0;
inline constexpr std::int8_t kOccupied = 100;
inline constexpr std::int8_t kUnknown = -1;

/// Where the grid lies in the map frame. The numbers are enclosures of the true values: a map
/// file's decimals (`resolution: 0.05`, which no double equals) are read as the two doubles
/// around them; values from a message (float32 resolution, double origin) are exact points.
struct GridGeometry {
  /// Side of a cell [m], > 0.
  Interval resolution{1.0};
  /// Map-frame position of the outer corner of cell (0, 0) (the lower-left corner of the map)
  /// [m], and the map's rotation about it [rad] (yaw of nav_msgs' origin pose).
  Interval origin_x{0.0}, origin_y{0.0};
  double origin_yaw = 0.0;
};

/// width x height cells, row-major, row 0 at the bottom (smallest y), as nav_msgs and Nav2's
/// map_server have it: the image's last row is row 0. Cell (i, j) (column i, row j) is the
/// closed square [ox + i res, ox + (i + 1) res] x [oy + j res, oy + (j + 1) res].
struct OccupancyGrid {
  int width = 0;
  int height = 0;
  GridGeometry geometry;
  /// width * height values, cell (i, j) at index j * width + i.
  std::vector<std::int8_t> cells;

  std::int8_t at(int i, int j) const {
    return cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(i)];
  }
};

/// What the planner must avoid: everything but a certainly free cell (occupied, unknown and
/// every scale-mode probability above 0).
inline bool is_obstacle(std::int8_t cell) { return cell != kFree; }

}  // namespace vtt::map
