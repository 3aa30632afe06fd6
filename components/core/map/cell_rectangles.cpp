#include "core/map/cell_rectangles.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace vtt::map {

namespace {

// The obstacle mask, one bit per cell, rows of whole 64-bit words (bits past the width stay
// clear): mostly free rows are skipped a word at a time, and the mask is 1/8 of a byte grid
// (depot: 23 kB), so its buffers stay small (fresh large buffers cost page faults).
class Mask {
 public:
  Mask(int width, int height)
      : width_(width),
        height_(height),
        words_per_row_((static_cast<std::size_t>(width) + 63) / 64),
        words_(words_per_row_ * static_cast<std::size_t>(height), 0) {}
  static Mask of(const OccupancyGrid& grid) {
    Mask m(grid.width, grid.height);
    std::size_t k = 0;
    for (int j = 0; j < grid.height; ++j) {
      for (int i = 0; i < grid.width; ++i, ++k) {
        if (is_obstacle(grid.cells[k])) m.set(i, j);
      }
    }
    return m;
  }
  Mask transposed() const {
    Mask t(height_, width_);
    for (int j = 0; j < height_; ++j) {
      for (int i = next_set(0, j); i < width_; i = next_set(i + 1, j)) t.set(j, i);
    }
    return t;
  }
  int width() const { return width_; }
  int height() const { return height_; }
  void set(int i, int j) { word(i, j) |= bit(i); }
  void clear(int i, int j) { word(i, j) &= ~bit(i); }
  // This mask's cells copied into `other`, reusing its storage.
  void copy_to(Mask& other) const {
    other.width_ = width_;
    other.height_ = height_;
    other.words_per_row_ = words_per_row_;
    other.words_.assign(words_.begin(), words_.end());
  }
  // First set cell at or after column i of row j (width if none).
  int next_set(int i, int j) const { return find(i, j, 0); }
  // End (exclusive) of the run of set cells starting at (i, j).
  int run_end(int i, int j) const { return find(i, j, ~std::uint64_t{0}); }
  // Whether cells [i0, i1) of row j are all set.
  bool segment(int i0, int i1, int j) const { return run_end(i0, j) >= i1; }

 private:
  static std::uint64_t bit(int i) { return std::uint64_t{1} << (static_cast<unsigned>(i) % 64); }
  std::size_t row(int j) const { return static_cast<std::size_t>(j) * words_per_row_; }
  std::uint64_t& word(int i, int j) { return words_[row(j) + static_cast<std::size_t>(i) / 64]; }
  // First column >= i whose bit differs from the bits of `flip` (0: first set, ~0: first
  // clear), capped at the width.
  int find(int i, int j, std::uint64_t flip) const {
    if (i >= width_) return width_;
    std::size_t w = static_cast<std::size_t>(i) / 64;
    std::uint64_t bits = (words_[row(j) + w] ^ flip) & (~std::uint64_t{0} << (i % 64));
    while (bits == 0) {
      if (++w >= words_per_row_) return width_;
      bits = words_[row(j) + w] ^ flip;
    }
    const int found = static_cast<int>(w * 64) + std::countr_zero(bits);
    return found < width_ ? found : width_;
  }
  int width_;
  int height_;
  std::size_t words_per_row_;
  std::vector<std::uint64_t> words_;
};

std::vector<CellRect> row_runs(const Mask& mask) {
  std::vector<CellRect> rects;
  for (int j = 0; j < mask.height(); ++j) {
    for (int i = mask.next_set(0, j); i < mask.width(); i = mask.next_set(i, j)) {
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
    for (int i = mask.next_set(0, j); i < mask.width(); i = mask.next_set(i, j)) {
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

// `mask` is the scratch copy the rectangles are cleared from.
std::vector<CellRect> greedy(const Mask& obstacles, Mask& mask) {
  obstacles.copy_to(mask);
  std::vector<CellRect> rects;
  for (int j = 0; j < mask.height(); ++j) {
    for (int i = mask.next_set(0, j); i < mask.width(); i = mask.next_set(i, j)) {
      CellRect r{i, j, mask.run_end(i, j), j + 1};
      while (r.j1 < mask.height() && mask.segment(r.i0, r.i1, r.j1)) ++r.j1;
      for (int y = r.j0; y < r.j1; ++y) {
        for (int x = r.i0; x < r.i1; ++x) mask.clear(x, y);
      }
      rects.push_back(r);
      i = r.i1;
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
    case MergeMethod::kGreedy: {
      Mask scratch(0, 0);
      return greedy(mask, scratch);
    }
    case MergeMethod::kBest:
      break;
  }
  const Mask columns = mask.transposed();
  Mask scratch(0, 0);  // reused by both greedy passes
  std::vector<CellRect> best = greedy(mask, scratch);
  const auto keep_fewer = [&best](std::vector<CellRect> candidate) {
    if (candidate.size() < best.size()) best = std::move(candidate);
  };
  keep_fewer(stacked_runs(mask));
  keep_fewer(transposed(greedy(columns, scratch)));
  keep_fewer(transposed(stacked_runs(columns)));
  return best;
}

}  // namespace vtt::map
