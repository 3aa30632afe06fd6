#pragma once
/// Which obstacles a closed planar box can meet, without testing every obstacle: a bucket grid
/// over the obstacles (issue 16: a map gives the planner about a thousand boxes, and the planner
/// tests every box it integrates against all of them).
///
/// Exactness, not approximation: the answers are the linear scan's, bit for bit. The grid is cut
/// at boundary doubles b_1 <= ... <= b_{n-1} per axis; cell i is the closed interval
/// [b_i, b_{i+1}] with b_0 = -inf and b_n = +inf, so the cells cover the whole line, and an
/// obstacle is filed under every cell its closed interval meets (found with exact comparisons
/// of bounds, no arithmetic on them). A query visits every cell its closed interval meets. If a
/// query box and an obstacle share a point p, p lies in a cell (x and y) that both meet, so the
/// obstacle is among the candidates; the final test on each candidate is the linear scan's own
/// (Interval::intersects on both axes: closed boxes, touching counts). Where the boundaries fall
/// only decides speed. An empty obstacle meets nothing and is not filed; unbounded obstacles
/// land in the end cells (b_0, b_n are infinite).
///
///   ObstacleIndex index(obstacles);
///   if (index.meets_any(x, y)) { /* some obstacle o: x.intersects(o(0)) && y.intersects(o(1)) */ }
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/tube/tube.hpp"

namespace vtt::planning {

/// How obstacles are searched: the grid, or every obstacle in order (the reference, for tests
/// and benchmarks). Both give the same answers.
enum class ObstacleSearch { kGrid, kLinear };

class ObstacleIndex {
 public:
  /// An obstacle as the index stores it, with its position in the constructor's vector.
  struct Entry {
    Interval x, y;
    std::uint32_t id = 0;
  };

  /// cells_x, cells_y: grid cells per axis (>= 1), 0 for a default of about two cells per
  /// obstacle over the hull of the obstacles' finite bounds, at most 512 per axis (and no grid,
  /// a scan, for 16 obstacles or fewer).
  explicit ObstacleIndex(const std::vector<PlanarBox>& obstacles,
                         ObstacleSearch search = ObstacleSearch::kGrid, std::size_t cells_x = 0,
                         std::size_t cells_y = 0);

  /// True iff some obstacle o has x.intersects(o(0)) && y.intersects(o(1)) (false when x or y
  /// is empty), exactly as a scan over all obstacles decides it.
  bool meets_any(const Interval& x, const Interval& y) const;

  /// The lowest position (in the constructor's vector) of an obstacle that meets [x] x [y], as
  /// the scan in order finds first; nullopt if none does (the same test as meets_any).
  std::optional<std::size_t> first_met(const Interval& x, const Interval& y) const;

  /// Calls visit(entry) for candidates until it returns true (then returns true). Every
  /// obstacle that meets [x] x [y] is among the candidates; others may be too, and an obstacle
  /// may be visited more than once (filed in several cells). Nothing is visited for an empty x
  /// or y. kLinear (or no grid): every non-empty obstacle once, in the constructor's order.
  template <typename Visit>
  bool for_each_candidate(const Interval& x, const Interval& y, Visit visit) const {
    if (x.is_empty() || y.is_empty()) return false;
    const CellRange r = grid_ ? cells_of(x, y) : CellRange{};
    if (!grid_ || r.count() >= entries_.size()) {
      for (const Entry& e : entries_) {
        if (visit(e)) return true;
      }
      return false;
    }
    for (std::size_t j = r.j0; j <= r.j1; ++j) {
      const std::size_t row = j * nx_;
      for (std::size_t k = offsets_[row + r.i0]; k < offsets_[row + r.i1 + 1]; ++k) {
        if (visit(filed_[k])) return true;
      }
    }
    return false;
  }

  ObstacleSearch search() const { return search_; }
  std::size_t cells_x() const { return nx_; }
  std::size_t cells_y() const { return ny_; }
  /// Filed entries over all cells (an obstacle counts once per cell it meets).
  std::size_t filed() const { return filed_.size(); }

 private:
  struct CellRange {
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // inclusive
    std::size_t count() const { return (i1 - i0 + 1) * (j1 - j0 + 1); }
  };
  // The cells whose closed extent meets [x] x [y] (both non-empty).
  CellRange cells_of(const Interval& x, const Interval& y) const;

  ObstacleSearch search_;
  bool grid_ = false;                   // false: every query scans entries_
  std::vector<Entry> entries_;          // the non-empty obstacles, in order
  std::vector<double> bx_, by_;         // interior boundaries b_1..b_{n-1}, nondecreasing
  std::size_t nx_ = 1, ny_ = 1;         // cells per axis: bx_.size() + 1, by_.size() + 1
  std::vector<std::uint32_t> offsets_;  // cell (i, j) holds filed_[offsets_[c] .. offsets_[c+1])
  std::vector<Entry> filed_;            // c = j nx_ + i, rows of cells stored in order
};

}  // namespace vtt::planning
