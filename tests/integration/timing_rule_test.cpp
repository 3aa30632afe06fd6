// The timing rule (timing_rule.hpp) against the plant's own list of refusal reasons: the three
// timing reasons are reasons the plant gives, every other reason is a bug, and the judgement
// fails a test on a bug refusal beyond the provoked ones only.
#include "timing_rule.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "plant/command_gate.hpp"
#include "stall_probe.hpp"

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

TEST(TimingRule, ADeadlineMissFailsANominalRunUnlessAMeasuredStallExplainsIt) {
  // Deadline 80 ms, a command every 20 ms: a stall of 60 ms or more makes an 80 ms gap.
  expect_deadline_misses_explained(0, {}, 80, 20, "");
  expect_deadline_misses_explained(2, {.plant_ms = 69.5, .machine_ms = 0}, 80, 20, "");
  expect_deadline_misses_explained(1, {.plant_ms = 3, .machine_ms = 104}, 80, 20, "");
  EXPECT_NONFATAL_FAILURE(
      expect_deadline_misses_explained(1, {.plant_ms = 59, .machine_ms = 40}, 80, 20, ""),
      "no measured stall explains");
}

TEST(StallProbe, MeasuresACpuTakenFromNormalThreads) {
  // A real-time thread pinned to CPU 0 spins for 30 ms: no normal thread runs there meanwhile,
  // as when the hypervisor stops the CPU. Short enough not to disturb a test running beside.
  const StallProbe probe;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  bool real_time = false;
  std::thread hog([&] {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(0, &set);
    const sched_param fifo{.sched_priority = 1};
    real_time = ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set) == 0 &&
                ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &fifo) == 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(30);
    while (real_time && std::chrono::steady_clock::now() < until) {
    }
  });
  hog.join();
  std::this_thread::sleep_for(
      std::chrono::milliseconds(10));  // the probe wakes, late, and notes it
  if (!real_time) GTEST_SKIP() << "SCHED_FIFO not permitted here (needs root or CAP_SYS_NICE)";
  EXPECT_GE(probe.worst_stall_ms(), 25.0);
  EXPECT_LT(probe.worst_stall_ms(), 1000.0);
}

}  // namespace
}  // namespace vtt::testing
