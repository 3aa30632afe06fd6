// ObstacleIndex against the linear scan it replaces: the same answer for every query, on random
// worlds built to touch (coordinates on a coarse lattice, degenerate and unbounded obstacles,
// empty ones) and on the obstacle boxes of both shipped maps; and the planner and the paving
// unchanged by it.
#include "core/planning/obstacle_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/map/grid_boxes.hpp"
#include "core/planning/box_rrt.hpp"
#include "core/planning/free_space_paving.hpp"
#include "core/planning/validity_checker.hpp"
#include "map_io/map_file.hpp"
#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The reference: every obstacle, closed boxes (BoxWorldValidityChecker's test before the index).
bool linear_meets(const std::vector<PlanarBox>& obstacles, const Interval& x, const Interval& y) {
  for (const PlanarBox& o : obstacles) {
    if (x.intersects(o(0)) && y.intersects(o(1))) return true;
  }
  return false;
}

PlanarBox box(Interval x, Interval y) {
  PlanarBox b;
  b << x, y;
  return b;
}

// Random intervals whose bounds collide often: quarters of a small range, their neighbouring
// doubles, degenerate points, now and then an infinite bound or the empty interval.
class Draw {
 public:
  explicit Draw(unsigned seed) : rng_(seed) {}

  double bound() {
    double v = std::uniform_int_distribution<int>(-4, 44)(rng_) * 0.25;
    switch (std::uniform_int_distribution<int>(0, 9)(rng_)) {
      case 0:
        v = std::nextafter(v, kInf);
        break;
      case 1:
        v = std::nextafter(v, -kInf);
        break;
      default:
        break;
    }
    return v;
  }

  Interval interval() {
    const int kind = std::uniform_int_distribution<int>(0, 39)(rng_);
    if (kind == 0) return Interval::empty();
    double a = bound();
    double b = kind < 4 ? a : a + std::uniform_int_distribution<int>(1, 12)(rng_) * 0.25;
    if (kind == 6) b = std::nextafter(b, a);  // one ulp short of a lattice point
    if (kind == 4) a = -kInf;
    if (kind == 5) b = kInf;
    return {a, b};
  }

  PlanarBox planar() { return box(interval(), interval()); }

 private:
  std::mt19937 rng_;
};

struct Counts {
  std::size_t queries = 0, hits = 0, disagreements = 0;
};

// The first obstacle (in order) the scan finds meeting the box.
std::optional<std::size_t> linear_first(const std::vector<PlanarBox>& obstacles, const Interval& x,
                                        const Interval& y) {
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if (x.intersects(obstacles[k](0)) && y.intersects(obstacles[k](1))) return k;
  }
  return std::nullopt;
}

void compare(const std::vector<PlanarBox>& obstacles, const ObstacleIndex& index, const Interval& x,
             const Interval& y, Counts& c) {
  const bool expected = linear_meets(obstacles, x, y);
  ++c.queries;
  c.hits += expected;
  if (index.meets_any(x, y) != expected || index.first_met(x, y) != linear_first(obstacles, x, y)) {
    ++c.disagreements;
    ADD_FAILURE() << "query x " << x.lower() << " " << x.upper() << " y " << y.lower() << " "
                  << y.upper() << ": linear " << expected;
  }
}

// Queries made to touch the obstacles: each obstacle itself, each of its four sides as a
// degenerate box and a box beyond it sharing that side, the same one ulp further out, and one
// ulp in.
void touching_queries(const std::vector<PlanarBox>& obstacles, const ObstacleIndex& index,
                      Counts& c) {
  for (const PlanarBox& o : obstacles) {
    if (is_empty(o)) continue;
    const Interval& x = o(0);
    const Interval& y = o(1);
    const double l = x.lower(), r = x.upper(), b = y.lower(), t = y.upper();
    compare(obstacles, index, x, y, c);
    for (const double s : {l, r}) {
      compare(obstacles, index, Interval(s), y, c);
      compare(obstacles, index, Interval(s - 0.5, s), y, c);
      compare(obstacles, index, Interval(s, s + 0.5), y, c);
      compare(obstacles, index, Interval(std::nextafter(s, kInf), s + 0.5), y, c);
      compare(obstacles, index, Interval(s - 0.5, std::nextafter(s, -kInf)), y, c);
    }
    for (const double s : {b, t}) {
      compare(obstacles, index, x, Interval(s), c);
      compare(obstacles, index, x, Interval(s - 0.5, s), c);
      compare(obstacles, index, x, Interval(s, s + 0.5), c);
      compare(obstacles, index, x, Interval(std::nextafter(s, kInf), s + 0.5), c);
      compare(obstacles, index, x, Interval(s - 0.5, std::nextafter(s, -kInf)), c);
    }
    compare(obstacles, index, Interval(r, r + 1), Interval(t, t + 1), c);  // corner
    compare(obstacles, index, Interval(std::nextafter(r, kInf), r + 1), Interval(t, t + 1), c);
  }
}

TEST(ObstacleIndex, AgreesWithTheLinearScanOnRandomTouchingWorlds) {
  Counts c;
  for (unsigned world = 0; world < 200; ++world) {
    Draw draw(world);
    std::vector<PlanarBox> obstacles(1 + world % 60);
    for (PlanarBox& o : obstacles) o = draw.planar();
    const std::vector<ObstacleIndex> indexes = {
        ObstacleIndex(obstacles), ObstacleIndex(obstacles, ObstacleSearch::kGrid, 1, 1),
        ObstacleIndex(obstacles, ObstacleSearch::kGrid, 3, 7),
        ObstacleIndex(obstacles, ObstacleSearch::kGrid, 64, 64),
        ObstacleIndex(obstacles, ObstacleSearch::kLinear)};
    for (const ObstacleIndex& index : indexes) {
      for (int q = 0; q < 300; ++q) compare(obstacles, index, draw.interval(), draw.interval(), c);
      touching_queries(obstacles, index, c);
    }
  }
  EXPECT_EQ(c.disagreements, 0u);
  // Not a vacuous agreement: both answers occur often.
  EXPECT_GT(c.hits, c.queries / 10);
  EXPECT_LT(c.hits, c.queries - c.queries / 10);
}

TEST(ObstacleIndex, EmptyAndUnboundedCases) {
  const std::vector<PlanarBox> none;
  EXPECT_FALSE(ObstacleIndex(none).meets_any(Interval::entire(), Interval::entire()));
  const std::vector<PlanarBox> some = {box(Interval::empty(), {0, 1}), box({0, 1}, {0, 1}),
                                       box({-kInf, -5}, {2, 2}), box({7, 7}, {-kInf, kInf})};
  // The default (a scan for so few obstacles) and a grid.
  for (const ObstacleIndex& index :
       {ObstacleIndex(some), ObstacleIndex(some, ObstacleSearch::kGrid, 4, 4)}) {
    EXPECT_FALSE(index.meets_any(Interval::empty(), Interval::entire()));
    EXPECT_TRUE(index.meets_any({1, 2}, {1, 2}));  // corner (1, 1) shared
    EXPECT_FALSE(index.meets_any({std::nextafter(1.0, 2.0), 2}, {1, 2}));
    EXPECT_TRUE(index.meets_any({-1e300, -1e300}, {2, 3}));  // far along the unbounded one
    EXPECT_FALSE(index.meets_any({-1e300, -1e300}, {std::nextafter(2.0, 3.0), 3}));
    EXPECT_TRUE(index.meets_any({6, 7}, {1e300, kInf}));  // the vertical line x = 7
    EXPECT_TRUE(index.meets_any(Interval::entire(), Interval::entire()));
  }
}

std::vector<PlanarBox> map_obstacles(const std::string& name, PlanarBox& workspace) {
  const auto path = std::filesystem::path(VTT_SOURCE_DIR) / "config" / "maps" / (name + ".yaml");
  const map::MapBoxes boxes = map::map_boxes(map_io::load_map(path).grid);
  workspace = boxes.workspace;
  return boxes.obstacles;
}

TEST(ObstacleIndex, AgreesWithTheLinearScanOnBothMaps) {
  for (const std::string name : {"depot", "tb3_sandbox"}) {
    PlanarBox ws;
    const std::vector<PlanarBox> obstacles = map_obstacles(name, ws);
    ASSERT_GT(obstacles.size(), 100u) << name;
    const ObstacleIndex index(obstacles);
    EXPECT_GT(index.cells_x() * index.cells_y(), obstacles.size()) << name;  // a grid, not a scan
    Counts c;
    touching_queries(obstacles, index, c);
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> px(ws(0).lower() - 1, ws(0).upper() + 1);
    std::uniform_real_distribution<double> py(ws(1).lower() - 1, ws(1).upper() + 1);
    std::uniform_real_distribution<double> width(0.0, 1.5);
    for (int q = 0; q < 200000; ++q) {
      const double x = px(rng), y = py(rng);
      const double wx = q % 10 == 0 ? 0.0 : width(rng), wy = q % 10 == 1 ? 0.0 : width(rng);
      compare(obstacles, index, Interval(x, x + wx), Interval(y, y + wy), c);
    }
    EXPECT_EQ(c.disagreements, 0u) << name;
    EXPECT_GT(c.hits, c.queries / 10) << name;
    EXPECT_LT(c.hits, c.queries - c.queries / 10) << name;
    std::cout << name << ": " << obstacles.size() << " obstacles, grid " << index.cells_x() << " x "
              << index.cells_y() << ", " << c.queries << " queries, " << c.hits << " hits, "
              << c.disagreements << " disagreements\n";
  }
}

TEST(ObstacleIndex, PavingIsTheSameWithAndWithoutIt) {
  for (unsigned world = 0; world < 40; ++world) {
    Draw draw(1000 + world);
    ConnectivityQuery q{test::planar(0, 10, 0, 10),
                        {},
                        {0.25, 0.25},
                        test::planar(0.5, 1, 0.5, 1),
                        test::planar(9, 9.5, 9, 9.5)};
    for (int k = 0; k < 30; ++k) {
      const PlanarBox o = draw.planar();
      if (!is_empty(o) && o(0).is_bounded() && o(1).is_bounded()) q.obstacles.push_back(o);
    }
    const ConnectivityResult grid = pave_connectivity(q, {}, ObstacleSearch::kGrid);
    const ConnectivityResult linear = pave_connectivity(q, {}, ObstacleSearch::kLinear);
    EXPECT_EQ(grid.verdict, linear.verdict) << world;
    EXPECT_EQ(grid.boxes, linear.boxes) << world;
    EXPECT_EQ(grid.cells, linear.cells) << world;
    EXPECT_EQ(grid.depth, linear.depth) << world;
  }
}

bool same_tube(const Tube& a, const Tube& b) {
  if (a.boxes.size() != b.boxes.size()) return false;
  for (std::size_t k = 0; k < a.boxes.size(); ++k) {
    const TubeBox& p = a.boxes[k];
    const TubeBox& q = b.boxes[k];
    if (!(p.time == q.time)) return false;
    for (int i = 0; i < 3; ++i) {
      if (!(p.state(i) == q.state(i))) return false;
    }
  }
  return true;
}

// On the depot map (1200 boxes: the grid is used), start and goal of config/scenarios/depot.yaml.
TEST(ObstacleIndex, PlannerGivesTheSamePlanWithAndWithoutIt) {
  Scenario s = test::reference_scenario();
  s.obstacles = map_obstacles("depot", s.workspace);
  s.initial = test::state({1.9, 2.1}, {1.9, 2.1}, {-0.05, 0.05});
  s.goal = test::state({27, 28.5}, {13.3, 14.5}, Interval::entire());
  s.planner.max_iterations = 100000;
  ASSERT_GT(ObstacleIndex(s.obstacles).cells_x(), 1u);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    s.planner.seed = seed;
    BoxRrt grid = make_box_rrt(s, ObstacleSearch::kGrid);
    BoxRrt linear = make_box_rrt(s, ObstacleSearch::kLinear);
    const PlanResult a = grid.solve(make_termination(s.planner));
    const PlanResult b = linear.solve(make_termination(s.planner));
    EXPECT_EQ(a.status, PlannerStatus::kSolved) << seed;
    EXPECT_EQ(a.status, b.status) << seed;
    EXPECT_EQ(a.progress.iterations, b.progress.iterations) << seed;
    EXPECT_EQ(a.edges_integrated, b.edges_integrated) << seed;
    EXPECT_TRUE(same_tube(a.tube, b.tube)) << seed;
    // The paving before the search, on the map's 1200 boxes grown by the margin.
    ASSERT_TRUE(a.connectivity && b.connectivity) << seed;
    EXPECT_EQ(a.connectivity->verdict, Connectivity::kJoined) << seed;
    EXPECT_EQ(a.connectivity->verdict, b.connectivity->verdict) << seed;
    EXPECT_EQ(a.connectivity->boxes, b.connectivity->boxes) << seed;
    EXPECT_EQ(a.connectivity->cells, b.connectivity->cells) << seed;
  }
}

}  // namespace
}  // namespace vtt::planning
