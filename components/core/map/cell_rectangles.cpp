#include "core/map/cell_rectangles.hpp"

#include <cstddef>
#include <utility>

namespace vtt::map {

namespace {

// The obstacle mask, row-major (width columns), read through (i, j).
class Mask {
 public:
  Mask(int width, int height, std::vector<unsigned char> cells)
      : width_(width), height_(height), cells_(std::move(cells)) {}
  static Mask of(const OccupancyGrid& grid) {
    std::vector<unsigned char> m(grid.cells.size());
    for (std::size_t k = 0; k < m.size(); ++k) m[k] = is_obstacle(grid.cells[k]) ? 1 : 0;
    return {grid.width, grid.height, std::move(m)};
  }
  Mask transposed() const {
    std::vector<unsigned char> t(cells_.size());
    for (int j = 0; j < height_; ++j) {
      for (int i = 0; i < width_; ++i) t[index(j, i, height_)] = get(i, j);
    }
    return {height_, width_, std::move(t)};
  }
  int width() const { return width_; }
  int height() const { return height_; }
  bool get(int i, int j) const { return cells_[index(i, j, width_)] != 0; }
  void clear(int i, int j) { cells_[index(i, j, width_)] = 0; }
  // Whether cells [i0, i1) of row j are all set.
  bool segment(int i0, int i1, int j) const {
    for (int i = i0; i < i1; ++i) {
      if (!get(i, j)) return false;
    }
    return true;
  }
  // End (exclusive) of the run of set cells starting at (i, j).
  int run_end(int i, int j) const {
    while (i < width_ && get(i, j)) ++i;
    return i;
  }

 private:
  static std::size_t index(int i, int j, int width) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
  int width_;
  int height_;
  std::vector<unsigned char> cells_;
};

std::vector<CellRect> row_runs(const Mask& mask) {
  std::vector<CellRect> rects;
  for (int j = 0; j < mask.height(); ++j) {
    for (int i = 0; i < mask.width(); ++i) {
      if (!mask.get(i, j)) continue;
      const int end = mask.run_end(i, j);
      rects.push_back({i, j, end, j + 1});
      i = end;
    }
  }
  return rects;
}

std::vector<CellRect> stacked_runs(const Mask& mask) {
  std::vector<CellRect> rects;
  std::vector<std::size_t> open;  // rectangles whose last row is the previous row, by i0
  std::vector<std::size_t> next;
  for (int j = 0; j < mask.height(); ++j) {
    next.clear();
    std::size_t k = 0;  // runs of row j and open rectangles are both sorted by i0
    for (int i = 0; i < mask.width(); ++i) {
      if (!mask.get(i, j)) continue;
      const int end = mask.run_end(i, j);
      while (k < open.size() && rects[open[k]].i0 < i) ++k;
      if (k < open.size() && rects[open[k]].i0 == i && rects[open[k]].i1 == end) {
        rects[open[k]].j1 = j + 1;
        next.push_back(open[k]);
      } else {
        rects.push_back({i, j, end, j + 1});
        next.push_back(rects.size() - 1);
      }
      i = end;
    }
    std::swap(open, next);
  }
  return rects;
}

std::vector<CellRect> greedy(Mask mask) {
  std::vector<CellRect> rects;
  for (int j = 0; j < mask.height(); ++j) {
    for (int i = 0; i < mask.width(); ++i) {
      if (!mask.get(i, j)) continue;
      CellRect r{i, j, mask.run_end(i, j), j + 1};
      while (r.j1 < mask.height() && mask.segment(r.i0, r.i1, r.j1)) ++r.j1;
      for (int y = r.j0; y < r.j1; ++y) {
        for (int x = r.i0; x < r.i1; ++x) mask.clear(x, y);
      }
      rects.push_back(r);
      i = r.i1 - 1;
    }
  }
  return rects;
}

std::vector<CellRect> transposed(std::vector<CellRect> rects) {
  for (CellRect& r : rects) r = {r.j0, r.i0, r.j1, r.i1};
  return rects;
}

}  // namespace

std::vector<CellRect> merge_obstacle_cells(const OccupancyGrid& grid, MergeMethod method) {
  const Mask mask = Mask::of(grid);
  switch (method) {
    case MergeMethod::kRowRuns:
      return row_runs(mask);
    case MergeMethod::kStackedRuns:
      return stacked_runs(mask);
    case MergeMethod::kGreedy:
      return greedy(mask);
    case MergeMethod::kBest:
      break;
  }
  const Mask columns = mask.transposed();
  std::vector<CellRect> best = greedy(mask);
  for (std::vector<CellRect> candidate :
       {stacked_runs(mask), transposed(greedy(columns)), transposed(stacked_runs(columns))}) {
    if (candidate.size() < best.size()) best = std::move(candidate);
  }
  return best;
}

}  // namespace vtt::map
