#include "core/planning/free_space_paving.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace vtt::planning {

namespace {

constexpr int kFirstDepth = 4;
constexpr int kDeepest = 20;

enum class CellState : std::uint8_t { kBlocked, kClear, kUndecided };

// The workspace shrunk and the obstacles grown by the growth, every bound rounded to the side of
// less growth: a box inside a grown obstacle here is inside the exact one, and a box missing the
// shrunk workspace here misses the exact one (which is then possibly empty).
// The grown obstacles are looked up in an ObstacleIndex: classify's verdict depends only on
// which of them meet the box (and whether one holds it), never on their order, and the index
// hands over every one that meets it.
struct GrownWorld {
  Interval x, y;  // empty when the workspace is narrower than twice the growth
  ObstacleIndex obstacles;
};

GrownWorld grown_world(const ConnectivityQuery& q, ObstacleSearch search) {
  using rounding::add_down;
  using rounding::sub_up;
  const PlanarGrowth& g = q.growth;
  std::vector<PlanarBox> grown;
  for (const PlanarBox& o : q.obstacles) {
    if (is_empty(o)) continue;  // blocks nothing
    PlanarBox b;
    b << Interval(sub_up(o(0).lower(), g.x), add_down(o(0).upper(), g.x)),
        Interval(sub_up(o(1).lower(), g.y), add_down(o(1).upper(), g.y));
    grown.push_back(b);
  }
  return {Interval(add_down(q.workspace(0).lower(), g.x), sub_up(q.workspace(0).upper(), g.x)),
          Interval(add_down(q.workspace(1).lower(), g.y), sub_up(q.workspace(1).upper(), g.y)),
          ObstacleIndex(grown, search)};
}

// Exact comparisons of bounds only. Blocked: no point of the box has its growth box inside the
// workspace and clear of the obstacles. Clear: every point lies in the shrunk workspace and
// outside every grown obstacle.
CellState classify(const Interval& x, const Interval& y, const GrownWorld& w) {
  if (!x.intersects(w.x) || !y.intersects(w.y)) return CellState::kBlocked;
  bool clear = x.subset_of(w.x) && y.subset_of(w.y);
  const bool blocked = w.obstacles.for_each_candidate(x, y, [&](const ObstacleIndex::Entry& o) {
    if (!x.intersects(o.x) || !y.intersects(o.y)) return false;
    if (x.subset_of(o.x) && y.subset_of(o.y)) return true;
    clear = false;
    return false;
  });
  if (blocked) return CellState::kBlocked;
  return clear ? CellState::kClear : CellState::kUndecided;
}

// The 2^depth + 1 split points of `range`: lo = c[0] < c[1] < ... < c[2^depth] = hi. Strictly
// increasing, so that closed paving boxes touch exactly when their index ranges do. Empty when
// the doubles cannot split the range that finely.
std::vector<double> lattice(const Interval& range, int depth) {
  const std::size_t n = std::size_t{1} << static_cast<unsigned>(depth);
  const double lo = range.lower(), hi = range.upper(), w = hi - lo;
  std::vector<double> c(n + 1);
  for (std::size_t k = 0; k < n; ++k) c[k] = lo + w * std::ldexp(static_cast<double>(k), -depth);
  c[n] = hi;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(c[k] < c[k + 1])) return {};
  }
  return c;
}

struct Cell {
  std::uint32_t i = 0, j = 0, size = 0;  // lower corner and side in lattice steps
  std::int32_t first_child = -1;         // its four children are stored together
  CellState state = CellState::kUndecided;
};

// A quadtree paving over a fixed lattice; the leaves tile the workspace.
class Paving {
 public:
  Paving(GrownWorld world, std::vector<double> xs, std::vector<double> ys)
      : world_(std::move(world)), xs_(std::move(xs)), ys_(std::move(ys)) {}

  // Bisects undecided boxes down to 1 / 2^depth of the workspace; false if that needs more than
  // `budget` boxes.
  bool build(int depth, std::size_t budget) {
    cells_.clear();
    leaves_ = 0;
    if (budget == 0) return false;
    const auto n = static_cast<std::uint32_t>(xs_.size() - 1);
    const std::uint32_t smallest = n >> static_cast<unsigned>(depth);
    cells_.push_back({0, 0, n});
    for (std::size_t k = 0; k < cells_.size(); ++k) {  // breadth first, through the vector
      const Cell c = cells_[k];
      const CellState s = classify(Interval(xs_[c.i], xs_[c.i + c.size]),
                                   Interval(ys_[c.j], ys_[c.j + c.size]), world_);
      cells_[k].state = s;
      if (s != CellState::kUndecided || c.size <= smallest) {
        ++leaves_;
        continue;
      }
      if (cells_.size() + 4 > budget) return false;
      const std::uint32_t h = c.size / 2;
      cells_[k].first_child = static_cast<std::int32_t>(cells_.size());
      cells_.push_back({c.i, c.j, h});
      cells_.push_back({c.i + h, c.j, h});
      cells_.push_back({c.i, c.j + h, h});
      cells_.push_back({c.i + h, c.j + h, h});
    }
    return true;
  }

  // True if leaves that touch one another (closed boxes, corners included), each possibly free
  // (clear_only: clear), join a leaf meeting `from` to a leaf meeting `to`.
  bool joins(const PlanarBox& from, const PlanarBox& to, bool clear_only) const {
    auto accepted = [&](const Cell& c) {
      return c.first_child < 0 &&
             (clear_only ? c.state == CellState::kClear : c.state != CellState::kBlocked);
    };
    std::vector<char> seen(cells_.size(), 0);
    std::vector<std::int32_t> queue, stack;
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      if (accepted(cells_[k]) && meets(cells_[k], from)) {
        seen[k] = 1;
        queue.push_back(static_cast<std::int32_t>(k));
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Cell& c = cells_[queue[head]];
      if (meets(c, to)) return true;
      for_each_touching_leaf(c, stack, [&](std::int32_t k) {
        if (seen[k] == 0 && accepted(cells_[k])) {
          seen[k] = 1;
          queue.push_back(k);
        }
      });
    }
    return false;
  }

  std::size_t cells() const { return cells_.size(); }
  std::size_t leaves() const { return leaves_; }

 private:
  // Closed intersection of the cell's box with `b`.
  bool meets(const Cell& c, const PlanarBox& b) const {
    return Interval(xs_[c.i], xs_[c.i + c.size]).intersects(b(0)) &&
           Interval(ys_[c.j], ys_[c.j + c.size]).intersects(b(1));
  }

  template <typename Visit>
  void for_each_touching_leaf(const Cell& c, std::vector<std::int32_t>& stack, Visit visit) const {
    stack.assign(1, 0);
    while (!stack.empty()) {
      const std::int32_t k = stack.back();
      stack.pop_back();
      const Cell& n = cells_[k];
      if (n.i > c.i + c.size || c.i > n.i + n.size || n.j > c.j + c.size || c.j > n.j + n.size) {
        continue;
      }
      if (n.first_child < 0) {
        visit(k);
      } else {
        for (std::int32_t q = 0; q < 4; ++q) stack.push_back(n.first_child + q);
      }
    }
  }

  GrownWorld world_;
  std::vector<double> xs_, ys_;
  std::vector<Cell> cells_;
  std::size_t leaves_ = 0;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pave_connectivity: " + what);
}

void check_query(const ConnectivityQuery& q, const PavingLimits& limits) {
  for (int a = 0; a < 2; ++a) {
    require(q.workspace(a).is_bounded() && q.workspace(a).width() > 0,
            "the workspace must be bounded with a positive width");
  }
  require(!is_empty(q.start) && !is_empty(q.goal), "empty start or goal region");
  const PlanarGrowth& g = q.growth;
  require(std::isfinite(g.x) && std::isfinite(g.y) && g.x >= 0 && g.y >= 0,
          "the growth must be finite and >= 0");
  require(limits.max_depth >= 1 && limits.max_depth <= kDeepest,
          "max_depth must be in [1, " + std::to_string(kDeepest) + "]");
}

}  // namespace

ConnectivityResult pave_connectivity(const ConnectivityQuery& query, const PavingLimits& limits,
                                     ObstacleSearch search) {
  const auto t0 = std::chrono::steady_clock::now();
  check_query(query, limits);
  ConnectivityResult r;
  int finest = limits.max_depth;
  std::vector<double> xs, ys;
  for (; finest >= 1; --finest) {
    xs = lattice(query.workspace(0), finest);
    ys = lattice(query.workspace(1), finest);
    if (!xs.empty() && !ys.empty()) break;
  }
  if (finest >= 1) {
    Paving paving(grown_world(query, search), std::move(xs), std::move(ys));
    for (int depth = std::min(kFirstDepth, finest);; depth = std::min(depth + 2, finest)) {
      const bool built = paving.build(depth, limits.cell_budget - r.cells);
      r.cells += paving.cells();
      if (!built) break;  // kUnknown
      r.boxes = paving.leaves();
      r.depth = depth;
      if (!paving.joins(query.start, query.goal, false)) {
        r.verdict = Connectivity::kSeparated;
        break;
      }
      if (paving.joins(query.start, query.goal, true)) {
        r.verdict = Connectivity::kJoined;  // finer pavings keep the clear chain
        break;
      }
      if (depth == finest) break;  // kUnknown
    }
  }
  r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vtt::planning
