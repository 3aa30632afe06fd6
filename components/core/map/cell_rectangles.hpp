#pragma once
/// Merging a grid's obstacle cells into few rectangles of whole cells.
#include <vector>

#include "core/map/occupancy_grid.hpp"

namespace vtt::map {

/// Cells [i0, i1) x [j0, j1) (columns, rows; half-open cell index ranges, i0 < i1, j0 < j1).
struct CellRect {
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  long long cell_count() const { return static_cast<long long>(i1 - i0) * (j1 - j0); }
  friend bool operator==(const CellRect&, const CellRect&) = default;
};

/// How obstacle cells are merged. Every method returns pairwise disjoint rectangles whose union
/// is exactly the set of obstacle cells (is_obstacle: everything but a free cell).
enum class MergeMethod {
  /// One rectangle per maximal horizontal run of obstacle cells in each row (the baseline).
  kRowRuns,
  /// Row runs, a run stacked onto the rectangle below when that rectangle's last row had the
  /// very same run (same first and last column). Never more rectangles than kRowRuns.
  kStackedRuns,
  /// Greedy: cells visited row by row; an obstacle cell not yet covered starts a rectangle that
  /// grows right along uncovered obstacle cells of its row, then up while the whole next row
  /// segment is uncovered obstacle cells. Usually fewer than kStackedRuns, not always.
  kGreedy,
  /// kStackedRuns and kGreedy, each along rows and along columns: the result with the fewest
  /// rectangles (four linear passes).
  kBest,
};

/// The obstacle cells as rectangles (time linear in the cells, plus the rectangles' perimeters
/// for kGreedy). Precondition: cells.size() == width * height.
std::vector<CellRect> merge_obstacle_cells(const OccupancyGrid& grid,
                                           MergeMethod method = MergeMethod::kBest);

}  // namespace vtt::map
