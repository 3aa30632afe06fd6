// The free-space paving's proof that a goal cannot be reached (free_space_paving.hpp), and the
// box-RRT's use of it (status kUnsolvable), checked against an independent witness: a flood fill
// over a fine grid of points whose every step is proved clear in exact arithmetic.
#include "core/planning/free_space_paving.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/planning/box_rrt.hpp"
#include "core/planning/dubins_inclusion_propagator.hpp"
#include "reference_scenario.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::planning {
namespace {

using test::planar;
using test::reference_scenario;

const std::filesystem::path kScenarios = std::filesystem::path(VTT_SOURCE_DIR) / "config/scenarios";

// A wall x in [4, 5] across [0, 10]^2 with a gap of `gap` centred at y = 5.
std::vector<PlanarBox> wall_with_gap(double gap) {
  return {planar(4, 5, 0, 5 - gap / 2), planar(4, 5, 5 + gap / 2, 10)};
}

ConnectivityQuery wall_query(double gap, double growth) {
  return {planar(0, 10, 0, 10),
          wall_with_gap(gap),
          {growth, growth},
          planar(1, 2, 4, 6),
          planar(8, 9, 4, 6)};
}

// The witness: grid points h apart, each joined to its 8 neighbours when the box hull(p, q) +- g
// lies in the workspace and misses every (closed) obstacle. Every point of the segment pq then has
// its growth box inside that box, so a chain of steps from a point in the start region to a point
// in the goal region is a path of the kind the paving rules out. With h, g and every bound a
// multiple of a power of two (and small), each bound below is exact in doubles.
bool grid_path_exists(const ConnectivityQuery& q, double h) {
  const double g = q.growth.x, x0 = q.workspace(0).lower(), y0 = q.workspace(1).lower();
  const auto nx = static_cast<int>(q.workspace(0).width() / h) + 1;
  const auto ny = static_cast<int>(q.workspace(1).width() / h) + 1;
  auto clear = [&](int i0, int j0, int i1, int j1) {
    const Interval x(x0 + std::min(i0, i1) * h - g, x0 + std::max(i0, i1) * h + g);
    const Interval y(y0 + std::min(j0, j1) * h - g, y0 + std::max(j0, j1) * h + g);
    if (!x.subset_of(q.workspace(0)) || !y.subset_of(q.workspace(1))) return false;
    for (const PlanarBox& o : q.obstacles) {
      if (x.intersects(o(0)) && y.intersects(o(1))) return false;
    }
    return true;
  };
  auto in = [&](const PlanarBox& b, int i, int j) {
    return b(0).contains(x0 + i * h) && b(1).contains(y0 + j * h);
  };
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  std::vector<std::pair<int, int>> queue;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      if (in(q.start, i, j) && clear(i, j, i, j)) {
        seen[static_cast<std::size_t>(i) * ny + j] = 1;
        queue.emplace_back(i, j);
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [i, j] = queue[head];
    if (in(q.goal, i, j)) return true;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        char& s = seen[static_cast<std::size_t>(a) * ny + b];
        if (s == 0 && clear(i, j, a, b)) {
          s = 1;
          queue.emplace_back(a, b);
        }
      }
    }
  }
  return false;
}

TEST(FreeSpacePaving, AGapNarrowerThanTwiceTheGrowthSeparates) {
  for (double gap : {0.375, 0.4375, 0.25}) {
    const ConnectivityQuery q = wall_query(gap, 0.25);
    const ConnectivityResult r = pave_connectivity(q);
    EXPECT_EQ(r.verdict, Connectivity::kSeparated) << "gap " << gap;
    EXPECT_GT(r.boxes, 0U);
    EXPECT_LE(r.cells, PavingLimits{}.cell_budget);
    EXPECT_FALSE(grid_path_exists(q, 1.0 / 64)) << "gap " << gap;  // the witness agrees
  }
}

TEST(FreeSpacePaving, AGapWiderThanTwiceTheGrowthJoins) {
  for (double gap : {0.5625, 0.625, 1.0}) {
    const ConnectivityQuery q = wall_query(gap, 0.25);
    EXPECT_EQ(pave_connectivity(q).verdict, Connectivity::kJoined) << "gap " << gap;
    EXPECT_TRUE(grid_path_exists(q, 1.0 / 64)) << "gap " << gap;
  }
}

TEST(FreeSpacePaving, ClosedObstaclesThatTouchOnlyAtACornerSeal) {
  // The pocket of unsolvable.yaml, with the planner's growth and with a tiny one: corner contacts
  // leave no gap once the obstacles grow.
  const Scenario s = scenario::load_scenario(kScenarios / "unsolvable.yaml");
  for (double g : {0.25, 1.0 / 64}) {
    const ConnectivityQuery q{
        s.workspace, s.obstacles, {g, g}, s.initial.head<2>(), s.goal.head<2>()};
    EXPECT_EQ(pave_connectivity(q).verdict, Connectivity::kSeparated) << "growth " << g;
    EXPECT_FALSE(grid_path_exists(q, 1.0 / 64)) << "growth " << g;
  }
}

TEST(FreeSpacePaving, LimitsOnlyEverWithholdTheProof) {
  const ConnectivityQuery q = wall_query(0.4375, 0.25);  // needs fine boxes: 0.0625 m of seal
  PavingLimits shallow;
  shallow.max_depth = 2;  // 2.5 m boxes: none fits inside the grown wall
  EXPECT_EQ(pave_connectivity(q, shallow).verdict, Connectivity::kUnknown);
  PavingLimits poor;
  poor.cell_budget = 50;
  const ConnectivityResult r = pave_connectivity(q, poor);
  EXPECT_EQ(r.verdict, Connectivity::kUnknown);
  EXPECT_LE(r.cells, 50U);
  PavingLimits bad;
  bad.max_depth = 0;
  EXPECT_THROW(pave_connectivity(q, bad), std::invalid_argument);
  ConnectivityQuery negative = q;
  negative.growth.x = -0.1;
  EXPECT_THROW(pave_connectivity(negative), std::invalid_argument);
}

// Random worlds in [0, 2]^2 of walls with gaps within 3/64 m of twice the growth, and loose
// blocks, every bound a multiple of 1/64 m: an open corridor is then at least 1/64 m wide and
// holds points of the witness's 1/128 m grid.
ConnectivityQuery random_world(std::mt19937_64& rng) {
  auto units = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng) / 64.0;
  };
  ConnectivityQuery q;
  q.workspace = planar(0, 2, 0, 2);
  const double g = units(2, 12);
  q.growth = {g, g};
  const int walls = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int w = 0; w < walls; ++w) {
    const double at = units(16, 104), thick = units(2, 8);
    const double gap = 2 * g + units(-3, 3), gap_at = units(8, 112);
    const bool vertical = (rng() & 1U) != 0;
    for (const auto& [lo, hi] : {std::pair{0.0, gap_at}, std::pair{gap_at + gap, 2.0}}) {
      if (!(lo < hi)) continue;
      q.obstacles.push_back(vertical ? planar(at, at + thick, lo, hi)
                                     : planar(lo, hi, at, at + thick));
    }
  }
  const int blocks = std::uniform_int_distribution<int>(0, 3)(rng);
  for (int b = 0; b < blocks; ++b) {
    const double x = units(0, 120), y = units(0, 120);
    q.obstacles.push_back(planar(x, x + units(2, 24), y, y + units(2, 24)));
  }
  const double sx = units(0, 120), sy = units(0, 120), gx = units(0, 120), gy = units(0, 120);
  q.start = planar(sx, sx + 0.125, sy, sy + 0.125);
  q.goal = planar(gx, gx + 0.125, gy, gy + 0.125);
  return q;
}

TEST(FreeSpacePaving, NeverSeparatesWhatAFineGridJoins) {
  std::mt19937_64 rng(15);
  int separated = 0, witnessed = 0, false_claims = 0;
  for (int world = 0; world < 300; ++world) {
    const ConnectivityQuery q = random_world(rng);
    const bool path = grid_path_exists(q, 1.0 / 128);
    const Connectivity v = pave_connectivity(q).verdict;
    separated += v == Connectivity::kSeparated;
    witnessed += path;
    if (path && v == Connectivity::kSeparated) {
      ++false_claims;
      ADD_FAILURE() << "world " << world << ": a grid path exists, the paving separated";
    }
  }
  EXPECT_EQ(false_claims, 0);
  std::printf("300 random worlds: %d separated, %d joined by a grid path\n", separated, witnessed);
  // Not vacuous: both outcomes occur often.
  EXPECT_GE(separated, 40) << witnessed;
  EXPECT_GE(witnessed, 40) << separated;
}

// ---- the planner's use of it ----------------------------------------------------------------

PlanResult plan(const Scenario& s) {
  BoxRrt planner = make_box_rrt(s);
  return planner.solve(make_termination(s.planner));
}

TEST(BoxRrtUnsolvable, TheShippedUnsolvableScenarioIsProvedAtOnce) {
  const Scenario s = scenario::load_scenario(kScenarios / "unsolvable.yaml");
  const PlanResult r = plan(s);
  ASSERT_EQ(r.status, PlannerStatus::kUnsolvable) << r.message;
  EXPECT_EQ(to_string(r.status), "unsolvable");
  EXPECT_EQ(r.message.rfind("the goal is not connected to the start (proved by a paving of ", 0),
            0U)
      << r.message;
  ASSERT_TRUE(r.connectivity.has_value());
  EXPECT_LT(r.connectivity->cells, 20000U);  // a bounded, small paving
  EXPECT_EQ(r.edges_integrated, 0U);
  std::printf("unsolvable.yaml: %s\n", r.message.c_str());
}

TEST(BoxRrtUnsolvable, NoShippedSolvableScenarioIsClaimedUnsolvable) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml" || entry.path().stem() == "unsolvable") continue;
    Scenario s = scenario::load_scenario(entry.path());
    s.planner.max_iterations = 1;  // the paving runs before the search
    const PlanResult r = plan(s);
    EXPECT_NE(r.status, PlannerStatus::kUnsolvable) << entry.path() << ": " << r.message;
    if (r.connectivity) {
      EXPECT_EQ(r.connectivity->verdict, Connectivity::kJoined) << entry.path();
      std::printf("%s: joined by a paving of %zu boxes (%zu classified) in %.2f ms\n",
                  entry.path().filename().c_str(), r.connectivity->boxes, r.connectivity->cells,
                  1e3 * r.connectivity->elapsed_s);
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);  // reference and narrow_passage at least
}

TEST(BoxRrtUnsolvable, AWallGapNarrowerThanTheMarginBoxIsUnsolvable) {
  Scenario s = reference_scenario();  // tracking margin 0.25 m: margin boxes 0.5 m wide
  s.obstacles = wall_with_gap(0.4);
  EXPECT_EQ(plan(s).status, PlannerStatus::kUnsolvable);
  s.obstacles = wall_with_gap(0.6);
  s.planner.max_iterations = 1;
  const PlanResult wide = plan(s);
  EXPECT_EQ(wide.status, PlannerStatus::kTimeout) << wide.message;
  ASSERT_TRUE(wide.connectivity.has_value());
  EXPECT_EQ(wide.connectivity->verdict, Connectivity::kJoined);
}

TEST(BoxRrtUnsolvable, OpenLoopGrowsByTheInitialBoxOnly) {
  // Open loop: the boxes enclose the flow of the initial box (half-width 0.1 m), not a margin.
  Scenario s = reference_scenario();
  s.planner.mode = NodeBoxMode::kOpenLoop;
  s.planner.max_iterations = 1;
  s.obstacles = wall_with_gap(0.15);
  EXPECT_EQ(plan(s).status, PlannerStatus::kUnsolvable);
  s.obstacles = wall_with_gap(0.4);
  EXPECT_EQ(plan(s).status, PlannerStatus::kTimeout);
}

// A checker the planner cannot see into: no paving, no claim.
class Opaque final : public StateValidityChecker {
 public:
  explicit Opaque(const Scenario& s) : world_(s.workspace, s.obstacles) {}
  bool is_valid(const StateBox& box) const override { return world_.is_valid(box); }

 private:
  BoxWorldValidityChecker world_;
};

TEST(BoxRrtUnsolvable, AnOpaqueCheckerIsNotPaved) {
  Scenario s = reference_scenario();
  s.obstacles = wall_with_gap(0.4);
  s.planner.max_iterations = 50;
  BoxRrt planner(make_problem(s), s.planner, std::make_shared<Opaque>(s),
                 std::make_shared<DubinsInclusionPropagator>(s.disturbance));
  const PlanResult r = planner.solve(make_termination(s.planner));
  EXPECT_EQ(r.status, PlannerStatus::kTimeout);
  EXPECT_FALSE(r.connectivity.has_value());
}

}  // namespace
}  // namespace vtt::planning
