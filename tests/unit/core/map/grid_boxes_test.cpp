#include "core/map/grid_boxes.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include "core/map/cell_rectangles.hpp"
#include "grid_check.hpp"

namespace vtt::map {
namespace {

OccupancyGrid grid_of(int width, int height, const GridGeometry& geometry) {
  OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.geometry = geometry;
  grid.cells.assign(static_cast<std::size_t>(width) * height, kFree);
  return grid;
}

void set(OccupancyGrid& grid, int i, int j, std::int8_t v) {
  grid.cells[static_cast<std::size_t>(j) * grid.width + i] = v;
}

// The enclosure of a decimal such as 0.05: the double nearest below and above (as the loader
// reads map files); an exact double gives a point.
Interval around(double nearest) {
  return {std::nextafter(nearest, -1e300), std::nextafter(nearest, 1e300)};
}

GridGeometry geometry(Interval resolution, Interval origin_x, Interval origin_y) {
  GridGeometry g;
  g.resolution = resolution;
  g.origin_x = origin_x;
  g.origin_y = origin_y;
  return g;
}

// The boxes of `grid` with cell (i, j) occupied (and nothing else): one box, checked.
MapBoxes one_cell_boxes(OccupancyGrid& grid, int i, int j) {
  set(grid, i, j, kOccupied);
  MapBoxes boxes = map_boxes(grid);
  EXPECT_EQ(boxes.obstacles.size(), 1U);
  if (boxes.obstacles.empty()) boxes.obstacles.push_back(entire_box<2>());
  testing::expect_boxes_match_grid(grid, boxes);
  return boxes;
}

TEST(MapBoxes, OneOccupiedCellIsItsClosedSquare) {
  OccupancyGrid grid = grid_of(4, 3, geometry(Interval(0.5), Interval(-1.0), Interval(2.0)));
  const MapBoxes boxes = one_cell_boxes(grid, 2, 1);
  // Exact doubles stay exact: [-1 + 2 * 0.5, -1 + 3 * 0.5] x [2 + 0.5, 2 + 1].
  EXPECT_EQ(boxes.obstacles[0](0), Interval(0.0, 0.5));
  EXPECT_EQ(boxes.obstacles[0](1), Interval(2.5, 3.0));
  EXPECT_EQ(boxes.workspace(0), Interval(-1.0, 1.0));
  EXPECT_EQ(boxes.workspace(1), Interval(2.0, 3.5));
}

TEST(MapBoxes, UnknownAndScaleCellsAreObstaclesFreeCellsAreNot) {
  GridGeometry g;
  g.resolution = Interval(1.0);
  OccupancyGrid grid = grid_of(3, 1, g);
  set(grid, 0, 0, kUnknown);
  set(grid, 1, 0, 37);
  const MapBoxes boxes = map_boxes(grid);
  ASSERT_EQ(boxes.obstacles.size(), 1U);
  EXPECT_EQ(boxes.cells[0], (CellRect{0, 0, 2, 1}));
  EXPECT_EQ(boxes.obstacles[0](0), Interval(0.0, 2.0));
}

TEST(MapBoxes, DecimalGeometryIsRoundedOutwardForObstaclesInwardForTheWorkspace) {
  const GridGeometry g = geometry(around(0.05), around(-10.3), around(0.1));
  OccupancyGrid grid = grid_of(7, 5, g);
  const MapBoxes boxes = one_cell_boxes(grid, 3, 2);
  // Every real value of the cell's edges (-10.3 + 3 * 0.05 = -10.15, ...) lies in the box.
  const PlanarBox& b = boxes.obstacles[0];
  EXPECT_LT(b(0).lower(), -10.15);
  EXPECT_GT(b(0).upper(), -10.1);
  EXPECT_LT(b(1).lower(), 0.2);
  EXPECT_GT(b(1).upper(), 0.25);
  EXPECT_GE(boxes.workspace(0).lower(), g.origin_x.upper());
}

TEST(MapBoxes, RefusesARotatedMap) {
  GridGeometry g;
  g.origin_yaw = 0.1;
  const OccupancyGrid grid = grid_of(2, 2, g);
  try {
    (void)map_boxes(grid);
    FAIL() << "a rotated map was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw 0.1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not supported"), std::string::npos) << e.what();
  }
}

TEST(MapBoxes, RefusesBadGeometryAndSizes) {
  GridGeometry g;
  g.resolution = Interval(-0.1, 0.1);
  EXPECT_THROW((void)map_boxes(grid_of(2, 2, g)), std::invalid_argument);
  g.resolution = Interval(1.0);
  EXPECT_THROW((void)map_boxes(grid_of(0, 2, g)), std::invalid_argument);
  OccupancyGrid short_cells = grid_of(2, 2, g);
  short_cells.cells.pop_back();
  EXPECT_THROW((void)map_boxes(short_cells), std::invalid_argument);
}

TEST(MapBoxes, FullAndEmptyGrids) {
  GridGeometry g;
  g.resolution = around(0.1);
  OccupancyGrid grid = grid_of(9, 4, g);
  EXPECT_TRUE(map_boxes(grid).obstacles.empty());
  grid.cells.assign(grid.cells.size(), kOccupied);
  const MapBoxes full = map_boxes(grid);
  ASSERT_EQ(full.obstacles.size(), 1U);
  EXPECT_EQ(full.cells[0], (CellRect{0, 0, 9, 4}));
  testing::expect_boxes_match_grid(grid, full);
}

TEST(MapBoxes, RandomGridsMatchCellByCell) {
  std::mt19937 rng(20261222);
  const double resolutions[] = {0.05, 0.1, 0.37, 1.0, 0.025};
  const double origins[] = {0.0, -10.0, -10.3, 3.7, 1e3 + 0.1};
  std::uniform_int_distribution<int> side(1, 150);  // rows of several 64-bit words
  std::uniform_real_distribution<double> density(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 4);
  long long total_cells = 0, total_obstacles = 0, total_boxes = 0, total_runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    GridGeometry g;
    g.resolution = around(resolutions[pick(rng)]);
    g.origin_x = around(origins[pick(rng)]);
    g.origin_y = around(-origins[pick(rng)]);
    OccupancyGrid grid = grid_of(side(rng), side(rng), g);
    const double p = density(rng);
    // Blocks as well as noise, so that merging has something to find.
    std::bernoulli_distribution coin(p);
    for (int j = 0; j < grid.height; ++j) {
      for (int i = 0; i < grid.width; ++i) {
        const bool block = ((i / 5) + (j / 3)) % 2 == 0;
        static constexpr std::int8_t kObstacleValues[] = {kOccupied, kUnknown, 1, 50, 99};
        if (coin(rng) != block) set(grid, i, j, kObstacleValues[(i + 2 * j) % 5]);
      }
    }
    std::size_t counts[4] = {};
    for (const MergeMethod method : {MergeMethod::kRowRuns, MergeMethod::kStackedRuns,
                                     MergeMethod::kGreedy, MergeMethod::kBest}) {
      const MapBoxes boxes = map_boxes(grid, method);
      testing::expect_boxes_match_grid(grid, boxes);
      if (::testing::Test::HasFatalFailure()) {
        FAIL() << "trial " << trial << ", method " << static_cast<int>(method) << ": " << grid.width
               << " x " << grid.height;
      }
      counts[static_cast<int>(method)] = boxes.obstacles.size();
    }
    EXPECT_LE(counts[1], counts[0]);  // stacking never adds rectangles
    EXPECT_LE(counts[3], counts[1]);  // the best of four is at most each
    EXPECT_LE(counts[3], counts[2]);
    total_cells += static_cast<long long>(grid.cells.size());
    for (const std::int8_t c : grid.cells) total_obstacles += is_obstacle(c) ? 1 : 0;
    total_boxes += static_cast<long long>(counts[3]);
    total_runs += static_cast<long long>(counts[0]);
  }
  std::cout << "random grids: " << total_cells << " cells, " << total_obstacles
            << " obstacle cells, " << total_boxes << " boxes (" << total_runs << " row runs)\n";
}

}  // namespace
}  // namespace vtt::map
