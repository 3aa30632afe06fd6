// The plant's own check of every command against the tube must not refuse an honest tracker:
// the core tracker against PlantController in one process on the reference tube (planned from
// config/scenarios/reference.yaml), on the process's timeline (pose at t_p, command received
// 1 ms later, starting at t_p + 20 ms), with the plant's settings built as the process builds
// them (controller_settings). Every command must be accepted, the goal reached, and the true
// state inside the tube at every pose. The cost of the plant's check per command is recorded
// (never asserted: wall-clock).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <vector>

#include "../core/tracking/reference_setup.hpp"
#include "command_helpers.hpp"
#include "core/plant/closed_loop.hpp"
#include "node/tube_message.hpp"
#include "plant/plant_controller.hpp"
#include "plant/plant_settings.hpp"
#include "tracker/tracker_messages.hpp"

namespace vtt::plant_node {
namespace {

using testing::kEpoch;
using testing::kMs;

/// CPU time of this thread [us]: immune to preemption by the other processes on the machine.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(PlantDefenceClosedLoop, AcceptsEveryCommandOfTheTrackerOnTheReferenceTube) {
  const test::ReferenceSetup& ref = test::reference_setup();
  ASSERT_EQ(ref.plan.status, planning::PlannerStatus::kSolved) << ref.plan.message;
  Tube tube = ref.plan.tube;
  tube.plan_id = 1;
  PlantSettings ps;
  ps.frame_id = "map";
  ControllerSettings cs = controller_settings(ref.scenario, ps);  // seed 1, start drawn
  PlantController plant(cs, kEpoch);
  plant.measure();
  plant.on_tube(node::tube_message(ref.scenario, tube, node::time_from_ns(kEpoch), "map"), kEpoch);
  ASSERT_TRUE(plant.tube_check().has_tube()) << plant.take_events().back().text;
  tracking::TrackerSettings ts;
  tracking::apply_scenario(ref.scenario, ts);
  ts.uncertain_prefix = true;  // as the tracker process
  tracking::Tracker tracker(ts, tube, ref.scenario.goal);

  std::vector<double> judge_us, judge_cpu_us;
  std::size_t hint = 0, outside = 0, sent = 0;
  constexpr std::int64_t kPeriod = 20 * kMs;
  for (std::int64_t k = 0; k < 6000 && !plant.goal_reached(); ++k) {
    const std::int64_t t_p = kEpoch + k * kPeriod;
    plant.advance(t_p);
    if (plant::tube_margin(tube, plant.true_state(), tracking::CoverDims::kPose, hint) < 0.0) {
      ++outside;
    }
    const StateBox pose = plant.measure();
    const tracking::CycleReport r =
        tracker.cycle(pose, t_p, t_p + kPeriod);  // one clock: the plant's
    if (!r.command) continue;
    ++sent;
    const msg::Command c =
        tracker_node::command_message(*r.command, t_p + kPeriod, t_p + kMs, 1, "map");
    const auto begin = std::chrono::steady_clock::now();
    const double cpu_begin = thread_cpu_us();
    const Verdict v = plant.on_command(c, t_p + kMs);
    judge_cpu_us.push_back(thread_cpu_us() - cpu_begin);
    judge_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin)
            .count());
    EXPECT_TRUE(v.accepted()) << "cycle " << k << ": " << to_string(*v.refusal) << ": " << v.detail;
  }
  EXPECT_TRUE(plant.goal_reached());
  EXPECT_TRUE(tracker.arrived());
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(plant.counters().accepted, sent);
  EXPECT_EQ(plant.counters().refused_total(), 0u);
  ASSERT_GT(sent, 500u);
  EXPECT_EQ(plant.tube_check().cost().count, sent);
  RecordProperty("commands", std::to_string(sent));
  for (const auto& [name, v] : {std::pair{"wall", &judge_us}, std::pair{"cpu", &judge_cpu_us}}) {
    const double median = quantile(*v, 0.5), p99 = quantile(*v, 0.99);
    const double max = *std::max_element(v->begin(), v->end());
    RecordProperty(std::string("judge_") + name + "_median_us", std::to_string(median));
    RecordProperty(std::string("judge_") + name + "_p99_us", std::to_string(p99));
    RecordProperty(std::string("judge_") + name + "_max_us", std::to_string(max));
    std::cout << sent << " commands, all accepted; the plant's judgement of one (" << name
              << " time): median " << median << " us, p99 " << p99 << " us, max " << max << " us"
              << std::endl;
  }
}

}  // namespace
}  // namespace vtt::plant_node
