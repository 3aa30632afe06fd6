// Statistical test over fixed seeds (OMPL style): the success rate of the box-RRT on the
// reference scenario within its configured iteration budget. No wall-clock assertion.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/planning/box_rrt.hpp"
#include "reference_scenario.hpp"

namespace vtt::planning {
namespace {

TEST(SuccessRate, ReferenceScenarioOverFiftySeeds) {
  int solved = 0;
  std::uint64_t iterations = 0;
  constexpr int kSeeds = 50;
  for (int seed = 100; seed < 100 + kSeeds; ++seed) {
    Scenario s = test::reference_scenario();
    s.planner.seed = seed;
    BoxRrt planner = make_box_rrt(s);
    const PlanResult r = planner.solve(make_termination(s.planner));
    solved += r.status == PlannerStatus::kSolved;
    iterations += r.progress.iterations;
  }
  std::printf("solved %d of %d seeds, mean %.0f iterations\n", solved, kSeeds,
              static_cast<double>(iterations) / kSeeds);
  // With 20000 iterations the planner has never failed on these seeds; 96% leaves room for a
  // change of sampling order without hiding a real regression.
  EXPECT_GE(solved, 48);
}

}  // namespace
}  // namespace vtt::planning
