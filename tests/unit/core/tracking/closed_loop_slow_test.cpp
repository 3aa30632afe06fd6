// The must-show closed loop: 1000 start states in the reference scenario's start box, against the
// planner's reference tube, disturbances inside the declared bounds (uniform, at the bounds, and
// adversarially switching at the bounds). Every run reaches the goal and the true state never
// leaves the tube on a 1 ms grid with the closed-form flow. Split in 4 x 250 so ctest can run the
// parts in parallel.
#include <gtest/gtest.h>

#include "closed_loop_cases.hpp"
#include "reference_setup.hpp"

namespace vtt::plant {
namespace {

class ReferenceThousand : public ::testing::TestWithParam<int> {};

TEST_P(ReferenceThousand, EveryRunArrivesWithoutExit) {
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  const int part = GetParam();
  std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(part));
  std::uint64_t exits = 0, arrived = 0, grid = 0;
  for (int i = 0; i < 250; ++i) {
    ClosedLoopSettings cs;
    cs.mode = test::mode_for(i);
    cs.seed = 10000 * static_cast<std::uint64_t>(part + 1) + static_cast<std::uint64_t>(i);
    const Eigen::Vector3d x0 = test::start_state(rng);
    const ClosedLoopResult r = run_closed_loop(ts, ref.plan.tube, ref.scenario.goal, x0, cs);
    test::expect_good_run(r, x0);
    exits += r.exits;
    arrived += r.arrived ? 1 : 0;
    grid += r.grid_points;
  }
  std::printf("part %d: 250 runs, %llu arrived, %llu exits on %llu grid points\n", part,
              static_cast<unsigned long long>(arrived), static_cast<unsigned long long>(exits),
              static_cast<unsigned long long>(grid));
}

INSTANTIATE_TEST_SUITE_P(Parts, ReferenceThousand, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace vtt::plant
