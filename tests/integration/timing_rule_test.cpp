// The timing rule (timing_rule.hpp) against the plant's own list of refusal reasons: the three
// timing reasons are reasons the plant gives, every other reason is a bug, and the judgement
// fails a test on a bug refusal beyond the provoked ones only.
#include "timing_rule.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "plant/command_gate.hpp"

namespace vtt::testing {
namespace {

std::set<std::string> plant_reasons() {
  std::set<std::string> names;
  for (int r = 0; r < plant_node::kRefusalKinds; ++r) {
    names.emplace(plant_node::to_string(static_cast<plant_node::Refusal>(r)));
  }
  return names;
}

TEST(TimingRule, TimingReasonsAreThePlantsLateExpiredAndCancelled) {
  const std::set<std::string> names = plant_reasons();
  for (const std::string_view t : kTimingRefusals) EXPECT_EQ(names.count(std::string(t)), 1u) << t;
  std::set<std::string> timing;
  for (const std::string& n : names) {
    if (is_timing_refusal(n)) timing.insert(n);
  }
  EXPECT_EQ(timing, (std::set<std::string>{"late", "expired", "cancelled"}));
  EXPECT_FALSE(is_timing_refusal("a_reason_added_later"));
}

TEST(TimingRule, ReadsTheRefusalCountsOfAStatus) {
  const std::map<std::string, std::string> status = {
      {"refused.late", "2"}, {"refused.old_sequence", "0"}, {"commands_refused", "2"}};
  EXPECT_EQ(refusal_counts(status), (RefusalCounts{{"late", 2}}));
}

TEST(TimingRule, ReportsTimingAndFailsOnBugsBeyondTheProvokedOnes) {
  EXPECT_NE(expect_only_timing_refusals({{"late", 3}, {"cancelled", 1}}, "").find("late=3"),
            std::string::npos);
  EXPECT_EQ(expect_only_timing_refusals({{"late", 1}, {"old_sequence", 3}}, "",
                                        {{"late", 1}, {"old_sequence", 3}}),
            "");
  EXPECT_NONFATAL_FAILURE(
      expect_only_timing_refusals({{"old_sequence", 4}}, "", {{"old_sequence", 3}}),
      "1 command(s) refused for \"old_sequence\"");
  EXPECT_NONFATAL_FAILURE(expect_only_timing_refusals({{"claim_outside_tube", 1}}, ""),
                          "claim_outside_tube");
}

TEST(TimingRule, ADeadlineMissFailsANominalRunUnlessThePlantStalledLonger) {
  expect_deadline_misses_explained(0, 0, 80, "");
  expect_deadline_misses_explained(2, 131, 80, "");
  EXPECT_NONFATAL_FAILURE(expect_deadline_misses_explained(1, 79, 80, ""), "under the 80 ms");
}

}  // namespace
}  // namespace vtt::testing
