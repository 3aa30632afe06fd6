#pragma once
/// A grid as the planner sees a map: a workspace and obstacle boxes (core/tube's PlanarBox, the
/// type of vtt::Scenario's workspace and obstacles, so map boxes go to the planner unconverted).
#include <vector>

#include "core/map/cell_rectangles.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/tube/tube.hpp"

namespace vtt::map {

struct MapBoxes {
  /// The map's extent [ox, ox + width res] x [oy, oy + height res], rounded inward (every point
  /// of it lies on the map).
  PlanarBox workspace;
  /// Boxes whose union contains every obstacle cell (occupied, unknown, scale > 0), each the
  /// outward-rounded extent of a CellRect: a box never loses a point of its cells to rounding.
  /// They cover no free cell's interior beyond that rounding (a few ulps of the coordinates).
  std::vector<PlanarBox> obstacles;
  /// The merged cell rectangles the boxes come from (same order).
  std::vector<CellRect> cells;
};

/// The outward-rounded map-frame extent of cells r of a grid with this geometry (interval
/// arithmetic on the enclosures of origin and resolution). Precondition: origin_yaw == 0.
PlanarBox cell_box(const GridGeometry& geometry, const CellRect& r);

/// The map as workspace and merged obstacle boxes. Throws std::invalid_argument for a rotated
/// map (origin yaw != 0: the cells are not axis-aligned in the map frame; not supported), a
/// resolution not certainly > 0, an empty grid or a cells vector of the wrong size.
MapBoxes map_boxes(const OccupancyGrid& grid, MergeMethod method = MergeMethod::kBest);

}  // namespace vtt::map
