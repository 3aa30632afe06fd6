#include "core/map/cell_rectangles.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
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
  // The grid's obstacle cells, 8 at a time.
  static Mask of(const OccupancyGrid& grid) {
    Mask m(grid.width, grid.height);
    for (int j = 0; j < grid.height; ++j) {
      const std::int8_t* row = grid.cells.data() + m.cell_index(0, j);
      for (std::size_t w = 0; w < m.words_per_row_; ++w) {
        const std::size_t first = w * 64;
        const std::size_t count = std::min<std::size_t>(64, m.cells_per_row() - first);
        std::uint64_t bits = 0;
        std::size_t b = 0;
        for (; b + 8 <= count; b += 8) bits |= nonzero_bytes(row + first + b) << b;
        for (; b < count; ++b) bits |= static_cast<std::uint64_t>(is_obstacle(row[first + b])) << b;
        m.words_[m.row(j) + w] = bits;
      }
    }
    return m;
  }
  // The transposed mask (row i = column i of this one), by 64 x 64 bit blocks.
  Mask transposed() const {
    Mask t(height_, width_);
    std::uint64_t block[64];
    for (std::size_t rb = 0; rb < t.words_per_row_; ++rb) {
      for (std::size_t cw = 0; cw < words_per_row_; ++cw) {
        for (std::size_t r = 0; r < 64; ++r) {
          const std::size_t j = rb * 64 + r;
          block[r] =
              j < static_cast<std::size_t>(height_) ? words_[row(static_cast<int>(j)) + cw] : 0;
        }
        transpose64(block);
        for (std::size_t c = 0; c < 64 && cw * 64 + c < cells_per_row(); ++c) {
          t.words_[t.row(static_cast<int>(cw * 64 + c)) + rb] = block[c];
        }
      }
    }
    return t;
  }
  int width() const { return width_; }
  int height() const { return height_; }
  // Clears cells [i0, i1) of row j (0 <= i0 < i1 <= width), a word at a time.
  void clear(int i0, int i1, int j) {
    for (int w = i0 / 64; w * 64 < i1; ++w) {
      const int lo = std::max(i0, w * 64) - w * 64;
      const int hi = std::min(i1, w * 64 + 64) - w * 64;  // 1..64
      const std::uint64_t upto = hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1;
      words_[row(j) + static_cast<std::size_t>(w)] &= ~(upto & (~std::uint64_t{0} << lo));
    }
  }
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
  // Bit k set iff byte k of p[0..8) is non-zero (SWAR: the high bit of each byte of t says
  // whether that byte is non-zero; the multiply gathers the 8 high bits into the top byte).
  static std::uint64_t nonzero_bytes(const std::int8_t* p) {
    static_assert(std::endian::native == std::endian::little, "byte k of the word = cell k");
    std::uint64_t x = 0;
    std::memcpy(&x, p, sizeof x);
    constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
    const std::uint64_t t = (((x & kLow7) + kLow7) | x) & ~kLow7;
    return ((t >> 7) * 0x0102040810204080ULL) >> 56;
  }
  // In place: bit c of a[r] becomes bit r of a[c] (Hacker's Delight's recursive block swap).
  static void transpose64(std::uint64_t* a) {
    std::uint64_t m = 0x00000000FFFFFFFFULL;
    for (unsigned j = 32; j != 0; j >>= 1, m ^= (m << j)) {
      for (unsigned k = 0; k < 64; k = ((k | j) + 1) & ~j) {
        const std::uint64_t t = ((a[k] >> j) ^ a[k | j]) & m;
        a[k] ^= t << j;
        a[k | j] ^= t;
      }
    }
  }
  std::size_t row(int j) const { return static_cast<std::size_t>(j) * words_per_row_; }
  std::size_t cells_per_row() const { return static_cast<std::size_t>(width_); }
  std::size_t cell_index(int i, int j) const {
    return static_cast<std::size_t>(j) * cells_per_row() + static_cast<std::size_t>(i);
  }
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
      for (int y = r.j0; y < r.j1; ++y) mask.clear(r.i0, r.i1, y);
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
