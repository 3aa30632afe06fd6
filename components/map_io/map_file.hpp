#pragma once
/// Loads a map in Nav2 map_server's format: a YAML file
///
///   image: depot.pgm          # relative to the YAML file's folder, or absolute
///   resolution: 0.05          # m per cell, > 0
///   origin: [0.0, 0.0, 0]     # x [m], y [m], yaw [rad] of the map's lower-left corner
///   negate: 0                 # 0/1 (any integer: non-zero negates) or a boolean
///   occupied_thresh: 0.65     # in [0, 1]
///   free_thresh: 0.25         # in [0, 1]
///   mode: trinary             # optional: trinary (default), scale or raw (any case)
///
/// and its image (map_image.hpp: PGM P5/P2 with maxval 255, gray PNG), turned into the grid
/// map_server publishes (core/map/occupancy_rule.hpp gives the pixel rules). Unknown keys are
/// errors (a typo is never ignored); map_server's own keys are all required but `mode`.
///
/// Numbers are the specification: resolution and origin x, y are kept as enclosures of their
/// decimals (the two doubles around 0.05), so boxes built from the grid hold the true cells.
/// Thresholds are used as map_server uses them (nearest double, then float). The yaw is read as
/// its nearest double; a rotated map loads, and vtt::map::map_boxes refuses it.
#include <filesystem>
#include <string>

#include "config/config_node.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/occupancy_rule.hpp"

namespace vtt::map_io {

/// The YAML's numbers as map_server reads them (nearest doubles): what a map server publishes
/// (nav_msgs/MapMetaData: resolution as float32, the origin pose as doubles).
struct MapNominal {
  double resolution = 0;
  double origin_x = 0, origin_y = 0, origin_yaw = 0;
};

struct MapFile {
  /// The grid; its geometry holds enclosures of the YAML's decimals (for boxes).
  map::OccupancyGrid grid;
  map::OccupancyRule rule;
  MapNominal nominal;
  /// The image file as opened (the YAML's folder joined with `image`).
  std::filesystem::path image_path;
};

/// Throws vtt::config::ConfigError: at the YAML's file:line:column and key for a bad or missing
/// value, at the image file (P2: its line) for a bad image.
MapFile load_map(const std::filesystem::path& yaml_path);

/// The same from a parsed YAML document; a relative image is taken relative to `base_dir`.
MapFile map_from(const config::ConfigNode& root, const std::filesystem::path& base_dir);

}  // namespace vtt::map_io
