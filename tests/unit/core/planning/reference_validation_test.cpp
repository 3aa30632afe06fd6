// Issue 4, "must show": for 20 seeds on the reference scenario every tube is checked with an
// interval test written here independently of the planner's checker (boxes obstacle-free and in
// the workspace, ordered, overlapping, start covered, end in goal); and Monte Carlo runs from the
// certified start boxes (their corners and faces as well as inside) under the planner's own
// controls and random time-varying disturbances (at the bounds, inside, or mixed; exact Dubins
// flow, long double) never leave the tube where the planner claims an open-loop guarantee: every
// edge from its start box, and the chained prefix from the initial box.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "../box_samples.hpp"
#include "core/model/dubins_car.hpp"
#include "core/planning/box_rrt.hpp"
#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

using Vec3L = Eigen::Matrix<long double, 3, 1>;

constexpr double kSwitchPeriod = 0.005;  // the plant's disturbance switching period

// Independent of BoxWorldValidityChecker on purpose: plain bound comparisons.
bool proved_free(const StateBox& b, const Scenario& s) {
  const Interval x = b(0), y = b(1);
  if (!(x.lower() >= s.workspace(0).lower() && x.upper() <= s.workspace(0).upper())) return false;
  if (!(y.lower() >= s.workspace(1).lower() && y.upper() <= s.workspace(1).upper())) return false;
  for (const PlanarBox& o : s.obstacles) {
    const bool separated = x.upper() < o(0).lower() || o(0).upper() < x.lower() ||
                           y.upper() < o(1).lower() || o(1).upper() < y.lower();
    if (!separated) return false;
  }
  return true;
}

int independent_violations(const PlanResult& r, const Scenario& s) {
  int bad = 0;
  const std::vector<TubeBox>& boxes = r.tube.boxes;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    if (!proved_free(boxes[k].state, s)) ++bad;
    if (k > 0 && (boxes[k].time.lower() != boxes[k - 1].time.upper() ||
                  is_empty(intersect(boxes[k].state, boxes[k - 1].state)))) {
      ++bad;
    }
  }
  if (!subset_of(s.initial, boxes.front().state) || boxes.front().time.lower() != 0) ++bad;
  const StateBox& last = boxes.back().state;
  if (!last(0).subset_of(s.goal(0)) || !last(1).subset_of(s.goal(1))) ++bad;
  return bad;
}

// Runs per start box: the 8 corners and a point on each of the 6 faces, then interior points.
constexpr int kPerFace = 1;

struct MonteCarlo {
  std::mt19937_64 rng;
  double dv, du;
  long long checks = 0, escapes = 0;
  long pieces = 0;  // flow calls since the run's start state

  /// Start state of run `run` from b (corners, faces, interior in turn); its disturbance draw.
  Vec3L sample(const StateBox& b, int run, test::DisturbanceDraw& how) {
    const test::RunPlan plan = test::run_plan(run, 3, 1, kPerFace);
    how = test::draw_for_run(plan.pattern);
    pieces = 0;
    return test::box_sample<long double>(b, plan.sample, rng, kPerFace);
  }
  // Runs edge e from x (at the edge's start); checks every switching instant and midpoints
  // against the box of the step they fall in. `next_claimed`: the planner claims the end state
  // is also in the following box (the terminal box, or the next edge when it is chained).
  void run_edge(const PlanEdge& e, const std::vector<TubeBox>& boxes, Vec3L& x,
                test::DisturbanceDraw how, bool next_claimed) {
    const int per_step = static_cast<int>(std::lround(e.step_s / kSwitchPeriod));
    for (int k = 0; k < e.box_count; ++k) {
      const StateBox& box = boxes[e.first_box + k].state;
      for (int j = 0; j < per_step; ++j) {
        const long double v = e.command.v * (1.0L + test::draw_disturbance(dv, how, rng));
        const long double u = e.command.u + test::draw_disturbance(du, how, rng);
        const Vec3L half = DubinsCar::flow<long double>(x, v, u, kSwitchPeriod / 2.0L);
        x = DubinsCar::flow<long double>(x, v, u, kSwitchPeriod);
        ++pieces;
        checks += 2;
        escapes +=
            !test::reference_in_box(box, half, pieces) + !test::reference_in_box(box, x, pieces);
      }
    }
    if (!next_claimed) return;
    ++checks;
    escapes += !test::reference_in_box(boxes[e.first_box + e.box_count].state, x, pieces);
  }
};

Scenario with_seed(std::uint64_t seed) {
  Scenario s = test::reference_scenario();
  s.planner.seed = seed;
  return s;
}

TEST(ReferenceValidation, TwentySeedsProvedAndMonteCarloClean) {
  MonteCarlo mc{std::mt19937_64(7), 0.02, 0.02};
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = with_seed(seed);
    BoxRrt planner = make_box_rrt(s);
    const PlanResult r = planner.solve(make_termination(s.planner));
    ASSERT_EQ(r.status, PlannerStatus::kSolved) << "seed " << seed << ": " << r.message;
    ++solved;
    EXPECT_EQ(independent_violations(r, s), 0) << "seed " << seed;
    for (std::size_t i = 0; i < r.edges.size(); ++i) {  // each edge from its start box
      const bool next = i + 1 == r.edges.size() || r.edges[i + 1].chained;
      for (int run = 0; run < 20; ++run) {
        test::DisturbanceDraw how;
        Vec3L x = mc.sample(r.edges[i].start_box, run, how);
        mc.run_edge(r.edges[i], r.tube.boxes, x, how, next);
      }
    }
    for (int run = 0; run < 20; ++run) {  // chained certificate from the initial box
      test::DisturbanceDraw how;
      Vec3L x = mc.sample(s.initial, run, how);
      for (std::size_t i = 0; i < r.edges.size() && r.edges[i].chained; ++i) {
        const bool next = i + 1 == r.edges.size() || r.edges[i + 1].chained;
        mc.run_edge(r.edges[i], r.tube.boxes, x, how, next);
      }
    }
  }
  EXPECT_EQ(solved, 20);
  EXPECT_EQ(mc.escapes, 0) << "escapes in " << mc.checks << " checks";
  EXPECT_GT(mc.checks, 100000);
  std::printf("20 seeds: %lld Monte Carlo containment checks, %lld escapes\n", mc.checks,
              mc.escapes);
}

TEST(ReferenceValidation, BoxesContainTheTrackingRegionAroundTheNominal) {
  // plan.hpp's promise to the tracker: at time t into edge i, every state whose heading is within
  // margin.theta of the nominal heading and whose position is within margin - v t margin.theta
  // (per axis) of the nominal position lies in the tube box of that instant.
  const Scenario s = with_seed(3);
  BoxRrt planner = make_box_rrt(s);
  const PlanResult r = planner.solve(make_termination(s.planner));
  ASSERT_EQ(r.status, PlannerStatus::kSolved);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PoseHalfWidths& m = s.tracking_margin;
  long long misses = 0, checks = 0;
  for (const PlanEdge& e : r.edges) {
    for (int k = 0; k < e.box_count; ++k) {
      const StateBox& box = r.tube.boxes[e.first_box + k].state;
      for (int q = 0; q < 200; ++q) {
        const double t = e.step_s * (k + 0.5 * (unit(rng) + 1.0));
        const Eigen::Vector3d n = dubins_nominal_flow(e.nominal_start, e.command, t);
        const double rx = m.x - e.command.v * t * m.theta, ry = m.y - e.command.v * t * m.theta;
        ASSERT_GT(std::min(rx, ry), 0.0);
        Vec3L x;
        x << n(0) + rx * unit(rng), n(1) + ry * unit(rng), n(2) + m.theta * unit(rng);
        ++checks;
        misses += !test::reference_in_box(box, x, -1);  // a point, not a flow: exact
      }
    }
  }
  EXPECT_EQ(misses, 0) << "of " << checks;
}

TEST(ReferenceValidation, TaylorModelEnclosureTubesProvedAndMonteCarloClean) {
  // The same certificate built with the general validated integrator (core/ode, disturbances
  // time-varying) instead of the closed form: an independent enclosure method, same checks.
  MonteCarlo mc{std::mt19937_64(5), 0.02, 0.02};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario s = with_seed(seed);
    s.planner.enclosure = EdgeEnclosure::kTaylorModel;
    BoxRrt planner = make_box_rrt(s);
    const PlanResult r = planner.solve(make_termination(s.planner));
    ASSERT_EQ(r.status, PlannerStatus::kSolved) << "seed " << seed << ": " << r.message;
    EXPECT_EQ(independent_violations(r, s), 0) << "seed " << seed;
    for (std::size_t i = 0; i < r.edges.size(); ++i) {
      const bool next = i + 1 == r.edges.size() || r.edges[i + 1].chained;
      for (int run = 0; run < 14; ++run) {  // the boundary samples
        test::DisturbanceDraw how;
        Vec3L x = mc.sample(r.edges[i].start_box, run, how);
        mc.run_edge(r.edges[i], r.tube.boxes, x, how, next);
      }
    }
  }
  std::printf("taylor model, 5 seeds: %lld checks, %lld escapes\n", mc.checks, mc.escapes);
  EXPECT_EQ(mc.escapes, 0);
  EXPECT_GT(mc.checks, 10000);
}

TEST(ReferenceValidation, OpenLoopTubesHoldEndToEnd) {
  // kOpenLoop: every edge chains, so runs from the initial box under the recorded controls must
  // stay in the tube from start to goal. The open-loop boxes grow with the path (about 0.3 m per
  // metre here), so the goal is 3 m ahead, along the first obstacle, instead of the far corner.
  MonteCarlo mc{std::mt19937_64(11), 0.02, 0.02};
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s = with_seed(seed);
    s.planner.mode = NodeBoxMode::kOpenLoop;
    s.goal = test::state({0.0, 2.4}, {3.5, 6.0}, Interval::entire());
    s.planner.max_iterations = 5000;
    BoxRrt planner = make_box_rrt(s);
    const PlanResult r = planner.solve(make_termination(s.planner));
    if (r.status != PlannerStatus::kSolved) continue;
    ++solved;
    EXPECT_EQ(independent_violations(r, s), 0) << "seed " << seed;
    for (int run = 0; run < 50; ++run) {
      test::DisturbanceDraw how;
      Vec3L x = mc.sample(s.initial, run, how);
      for (const PlanEdge& e : r.edges) {
        ASSERT_TRUE(e.chained);
        mc.run_edge(e, r.tube.boxes, x, how, true);
      }
    }
  }
  std::printf("open loop, short goal: %d of 20 seeds solved, %lld checks, %lld escapes\n", solved,
              mc.checks, mc.escapes);
  EXPECT_GE(solved, 15);
  EXPECT_EQ(mc.escapes, 0);
}

}  // namespace
}  // namespace vtt::planning
