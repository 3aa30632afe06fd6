#include "core/map/grid_boxes.hpp"

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vtt::map {

namespace {

// ox + k res, enclosed (k is an exact double: |k| < 2^31).
Interval edge(const Interval& origin, const Interval& resolution, int k) {
  return origin + Interval(static_cast<double>(k)) * resolution;
}

void check_grid(const OccupancyGrid& grid) {
  const GridGeometry& g = grid.geometry;
  if (g.origin_yaw != 0.0) {
    std::ostringstream what;
    what.precision(17);
    what << "map origin yaw " << g.origin_yaw
         << " rad: rotated maps are not supported (the cells would not be axis-aligned boxes in "
            "the map frame); use a map with origin yaw 0";
    throw std::invalid_argument(what.str());
  }
  if (!(g.resolution.lower() > 0.0) || !g.resolution.is_bounded() || !g.origin_x.is_bounded() ||
      !g.origin_y.is_bounded()) {
    throw std::invalid_argument(
        "map geometry: resolution must be certainly > 0 and the origin finite");
  }
  if (grid.width <= 0 || grid.height <= 0 ||
      grid.cells.size() !=
          static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height)) {
    throw std::invalid_argument("map grid: " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " cells but " +
                                std::to_string(grid.cells.size()) + " values");
  }
}

}  // namespace

PlanarBox cell_box(const GridGeometry& geometry, const CellRect& r) {
  PlanarBox box;
  box << Interval(edge(geometry.origin_x, geometry.resolution, r.i0).lower(),
                  edge(geometry.origin_x, geometry.resolution, r.i1).upper()),
      Interval(edge(geometry.origin_y, geometry.resolution, r.j0).lower(),
               edge(geometry.origin_y, geometry.resolution, r.j1).upper());
  return box;
}

MapBoxes map_boxes(const OccupancyGrid& grid, MergeMethod method) {
  check_grid(grid);
  const GridGeometry& g = grid.geometry;
  MapBoxes out;
  const double x_lo = g.origin_x.upper();
  const double x_hi = edge(g.origin_x, g.resolution, grid.width).lower();
  const double y_lo = g.origin_y.upper();
  const double y_hi = edge(g.origin_y, g.resolution, grid.height).lower();
  if (!(x_lo < x_hi) || !(y_lo < y_hi)) {
    throw std::invalid_argument("map geometry: the map's extent holds no point for certain");
  }
  out.workspace << Interval(x_lo, x_hi), Interval(y_lo, y_hi);
  out.cells = merge_obstacle_cells(grid, method);
  out.obstacles.reserve(out.cells.size());
  for (const CellRect& r : out.cells) out.obstacles.push_back(cell_box(g, r));
  return out;
}

}  // namespace vtt::map
