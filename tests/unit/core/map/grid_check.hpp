#pragma once
// The boxes of a grid checked against the grid cell by cell (shared by the core and loader
// tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/map/grid_boxes.hpp"

namespace vtt::map::testing {

// A free cell's interior, shrunk by `inset` metres: what no obstacle box may reach (the boxes
// are outward-rounded by a few ulps of the coordinates, far below the inset).
inline PlanarBox free_interior(const GridGeometry& g, int i, int j, double inset) {
  const PlanarBox cell = cell_box(g, CellRect{i, j, i + 1, j + 1});
  PlanarBox inner;
  inner << Interval(cell(0).lower() + inset, cell(0).upper() - inset),
      Interval(cell(1).lower() + inset, cell(1).upper() - inset);
  return inner;
}

// Every obstacle cell in exactly one rectangle, no free cell in any; every obstacle cell's
// outward box (its corners for every value in the geometry's enclosures) and centre inside the
// box of its rectangle; no box reaching a free cell's interior; the workspace inside the map.
inline void expect_boxes_match_grid(const OccupancyGrid& grid, const MapBoxes& boxes) {
  const GridGeometry& g = grid.geometry;
  ASSERT_EQ(boxes.cells.size(), boxes.obstacles.size());
  std::vector<int> owner(grid.cells.size(), -1);
  for (std::size_t b = 0; b < boxes.cells.size(); ++b) {
    const CellRect& r = boxes.cells[b];
    ASSERT_TRUE(0 <= r.i0 && r.i0 < r.i1 && r.i1 <= grid.width && 0 <= r.j0 && r.j0 < r.j1 &&
                r.j1 <= grid.height);
    for (int j = r.j0; j < r.j1; ++j) {
      for (int i = r.i0; i < r.i1; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * grid.width + i;
        ASSERT_EQ(owner[k], -1) << "cell (" << i << ", " << j << ") in two rectangles";
        owner[k] = static_cast<int>(b);
      }
    }
  }
  const double inset = 1e-9 * std::max(1.0, g.resolution.upper());
  for (int j = 0; j < grid.height; ++j) {
    for (int i = 0; i < grid.width; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * grid.width + i;
      const PlanarBox cell = cell_box(g, CellRect{i, j, i + 1, j + 1});
      if (is_obstacle(grid.cells[k])) {
        ASSERT_GE(owner[k], 0) << "obstacle cell (" << i << ", " << j << ") not covered";
        const PlanarBox& box = boxes.obstacles[static_cast<std::size_t>(owner[k])];
        ASSERT_TRUE(subset_of(cell, box)) << "cell (" << i << ", " << j << ") corners";
        ASSERT_TRUE(contains(box, mid(cell))) << "cell (" << i << ", " << j << ") centre";
      } else {
        ASSERT_EQ(owner[k], -1) << "free cell (" << i << ", " << j << ") in a rectangle";
      }
    }
  }
  // Geometrically: the cells a box's inset extent meets (found by search over a 1-cell margin
  // around its rectangle, and no box of a rectangle can reach beyond that) are all obstacles.
  for (std::size_t b = 0; b < boxes.cells.size(); ++b) {
    const CellRect& r = boxes.cells[b];
    for (int j = std::max(0, r.j0 - 1); j < std::min(grid.height, r.j1 + 1); ++j) {
      for (int i = std::max(0, r.i0 - 1); i < std::min(grid.width, r.i1 + 1); ++i) {
        if (is_obstacle(grid.at(i, j))) continue;
        const PlanarBox inner = free_interior(g, i, j, inset);
        ASSERT_TRUE(is_empty(intersect(inner, boxes.obstacles[b])))
            << "box " << b << " reaches the interior of free cell (" << i << ", " << j << ")";
      }
    }
    // The box is its rectangle's extent to within rounding: at most `inset` beyond it.
    const PlanarBox exact = cell_box(g, r);
    ASSERT_TRUE(subset_of(boxes.obstacles[b], inflate(exact, inset)));
  }
  const PlanarBox extent = cell_box(g, CellRect{0, 0, grid.width, grid.height});
  EXPECT_TRUE(subset_of(boxes.workspace, extent));
  EXPECT_TRUE(subset_of(extent, inflate(boxes.workspace, inset)));
}

}  // namespace vtt::map::testing
