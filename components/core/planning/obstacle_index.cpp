#include "core/planning/obstacle_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vtt::planning {

namespace {

constexpr std::size_t kMaxCellsPerAxis = 512;
// With the default grid, this many obstacles or fewer are scanned: the scan is faster then
// (vtt_bench_planner --compare-linear on reference.yaml's 2 obstacles: 26 ns per check against
// 47 ns through a grid).
constexpr std::size_t kScanAtMost = 16;

// Cells i0..i1 (inclusive) of the cells [b_i, b_{i+1}] (b_0 = -inf, b_n = +inf) that the closed,
// non-empty [lo, hi] meets: cell i meets it iff b_i <= hi and b_{i+1} >= lo. The cells before
// i0 end below lo (b_{i+1} < lo), those after i1 start above hi (b_i > hi).
void cell_span(const std::vector<double>& b, double lo, double hi, std::size_t& i0,
               std::size_t& i1) {
  i0 = static_cast<std::size_t>(std::lower_bound(b.begin(), b.end(), lo) - b.begin());
  i1 = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), hi) - b.begin());
}

// Interior boundaries of `cells` equal cells over [lo, hi]; fewer when the doubles repeat, none
// when the range is not a finite positive width. Only speed depends on where they fall; the
// searches need them sorted (they already are: lo + w k / n is monotone in k under rounding).
std::vector<double> boundaries(double lo, double hi, std::size_t cells) {
  std::vector<double> b;
  const double w = hi - lo;
  if (!(w > 0) || !std::isfinite(w) || cells < 2) return b;
  const auto n = static_cast<double>(cells);
  for (std::size_t k = 1; k < cells; ++k) b.push_back(lo + w * static_cast<double>(k) / n);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

// Lower and upper hull of the finite bounds along one axis (lo > hi when there are none).
void finite_hull(const Interval& i, double& lo, double& hi) {
  for (const double v : {i.lower(), i.upper()}) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

}  // namespace

ObstacleIndex::ObstacleIndex(const std::vector<PlanarBox>& obstacles, ObstacleSearch search,
                             std::size_t cells_x, std::size_t cells_y)
    : search_(search) {
  if (obstacles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("ObstacleIndex: more than 2^32 - 1 obstacles");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double xlo = kInf, xhi = -kInf, ylo = kInf, yhi = -kInf;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const PlanarBox& o = obstacles[k];
    if (o(0).is_empty() || o(1).is_empty()) continue;  // meets nothing
    entries_.push_back({o(0), o(1), static_cast<std::uint32_t>(k)});
    finite_hull(o(0), xlo, xhi);
    finite_hull(o(1), ylo, yhi);
  }
  if (search_ == ObstacleSearch::kLinear || entries_.empty()) return;
  if ((cells_x == 0 || cells_y == 0) && entries_.size() <= kScanAtMost) return;
  grid_ = true;
  if (cells_x == 0 || cells_y == 0) {
    // About two cells per obstacle, square-ish cells over the hull.
    const double wx = xhi > xlo ? xhi - xlo : 1.0, wy = yhi > ylo ? yhi - ylo : 1.0;
    const double side = std::sqrt(wx * wy / (2.0 * static_cast<double>(entries_.size())));
    auto along = [&](double w) {
      const double n = std::isfinite(side) && side > 0 ? std::ceil(w / side) : 1.0;
      return static_cast<std::size_t>(std::clamp(n, 1.0, static_cast<double>(kMaxCellsPerAxis)));
    };
    if (cells_x == 0) cells_x = along(wx);
    if (cells_y == 0) cells_y = along(wy);
  }
  bx_ = boundaries(xlo, xhi, std::min(cells_x, kMaxCellsPerAxis));
  by_ = boundaries(ylo, yhi, std::min(cells_y, kMaxCellsPerAxis));
  nx_ = bx_.size() + 1;
  ny_ = by_.size() + 1;
  // Counting pass, then filing pass (compressed rows: one contiguous run per cell).
  std::vector<std::uint32_t> count(nx_ * ny_ + 1, 0);
  for (const Entry& e : entries_) {
    const CellRange r = cells_of(e.x, e.y);
    for (std::size_t j = r.j0; j <= r.j1; ++j) {
      for (std::size_t i = r.i0; i <= r.i1; ++i) ++count[j * nx_ + i + 1];
    }
  }
  offsets_.assign(count.size(), 0);
  for (std::size_t c = 1; c < count.size(); ++c) offsets_[c] = offsets_[c - 1] + count[c];
  filed_.resize(offsets_.back());
  std::vector<std::uint32_t> next(offsets_.begin(), offsets_.end() - 1);
  for (const Entry& e : entries_) {
    const CellRange r = cells_of(e.x, e.y);
    for (std::size_t j = r.j0; j <= r.j1; ++j) {
      for (std::size_t i = r.i0; i <= r.i1; ++i) filed_[next[j * nx_ + i]++] = e;
    }
  }
}

ObstacleIndex::CellRange ObstacleIndex::cells_of(const Interval& x, const Interval& y) const {
  CellRange r;
  cell_span(bx_, x.lower(), x.upper(), r.i0, r.i1);
  cell_span(by_, y.lower(), y.upper(), r.j0, r.j1);
  return r;
}

bool ObstacleIndex::meets_any(const Interval& x, const Interval& y) const {
  return for_each_candidate(x, y,
                            [&](const Entry& e) { return x.intersects(e.x) && y.intersects(e.y); });
}

std::optional<std::size_t> ObstacleIndex::first_met(const Interval& x, const Interval& y) const {
  std::optional<std::size_t> first;
  for_each_candidate(x, y, [&](const Entry& e) {
    if (x.intersects(e.x) && y.intersects(e.y) && (!first || e.id < *first)) first = e.id;
    return false;  // every candidate: the lowest id wins
  });
  return first;
}

}  // namespace vtt::planning
