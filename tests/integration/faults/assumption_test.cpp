// The proof's assumptions watched in the running system: the plant simulates beyond the
// disturbance bound the scenario declares (applied_disturbance_scale), pushing outward or
// switching at the bounds. The tracker must say so (/diagnostics: model_violations, halted, level
// ERROR; its log), stop the robot and halt; and the referee (the demo monitor's summary) must not
// call the run a success, also because the plant reports what it simulated. The plant is started
// by the test with its own parameters; both vendors take part in each arrangement.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <string>

#include "demo_monitor/run_summary.hpp"
#include "fault_run.hpp"
#include "node/tracker_interface.hpp"
#include "truth_motion.hpp"

namespace vtt::faults {
namespace {

struct Beyond {
  const char* name;
  Arrangement arrangement;
  const char* mode;   // the plant's disturbance_mode
  const char* scale;  // applied_disturbance_scale
};

class AssumptionViolated : public ::testing::TestWithParam<Beyond> {};

TEST_P(AssumptionViolated, IsReportedAndTheRunIsNoSuccess) {
  const Beyond b = GetParam();
  FaultRun run(b.arrangement, {"plant:=false"});
  launch::testing::LauncherProcess plant(
      VTT_PLANT_EXE,
      {"--scenario", kSource + "/config/scenarios/reference.yaml", "--dds", b.arrangement.plant,
       "--ros-args", "--params-file", kSource + "/config/plant.yaml", "-p",
       std::string("disturbance_mode:=") + b.mode, "-p",
       std::string("applied_disturbance_scale:=") + b.scale, "-p", "max_run_time_s:=60.0"});
  namespace k = tracker_node::status_key;
  const auto halted = [&] {
    const auto s = run.probe().last_status("tracker");
    return s && count_in(*s, std::string(k::kModelViolations)) > 0;
  };
  const auto arrived = [&] { return demo::summarize(run.monitor().snapshot()).goal_reached; };
  const bool detected = run.wait_until([&] { return halted() || arrived(); }, 90) && halted();
  const std::int64_t at_ns = now_ns();
  run.pump(2.0);  // the stop's horizon, then the plant's brake
  const demo::RunSummary summary = demo::summarize(run.monitor().snapshot());
  std::printf("[assumptions] %s: %s, %s the declared bound: %s; summary: %s\n", b.name, b.mode,
              b.scale, detected ? "model violation reported" : "not detectable (consistent poses)",
              demo::to_text(summary).c_str());
  EXPECT_FALSE(summary.success()) << demo::to_text(summary);
  EXPECT_TRUE(summary.assumption_violated()) << demo::to_text(summary);
  // With the truth on a corner of every pose box (the plant's default sensor) the poses
  // contradict the declared model at every factor tried (core: model_monitor_test).
  ASSERT_TRUE(detected) << run.context() << plant.err();
  {
    const auto status = run.probe().last_status("tracker");
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(status->level, msg::DiagnosticStatus::kError);
    EXPECT_NE(status->message.find("outside the declared model"), std::string::npos)
        << status->message;
    const std::string log = run.lines_of("tracker-2");
    EXPECT_NE(log.find("outside the declared model"), std::string::npos) << log;
    // The robot stops: no motion in the second after the stop's horizon.
    const auto truth = by_stamp(run.monitor().snapshot().truth);
    EXPECT_TRUE(still_from(truth, at_ns + 500'000'000, at_ns + 1'900'000'000).has_value())
        << "the robot still moves after the model violation";
    EXPECT_FALSE(summary.goal_reached);
  }
  plant.signal(SIGINT);
  plant.wait(10);
  run.launch().signal(SIGINT);
  EXPECT_EQ(run.launch().wait(30), 130) << run.context();
}

INSTANTIATE_TEST_SUITE_P(
    Bounds, AssumptionViolated,
    ::testing::Values(Beyond{"outward_1_5x_inverse", kInverse, "worst_case", "1.5"},
                      Beyond{"switching_1_5x_mixed", kMixed, "bang_bang", "1.5"},
                      Beyond{"outward_5x_mixed", kMixed, "worst_case", "5"},
                      Beyond{"switching_5x_inverse", kInverse, "bang_bang", "5"},
                      Beyond{"outward_25x_mixed", kMixed, "worst_case", "25"},
                      Beyond{"switching_25x_inverse", kInverse, "bang_bang", "25"}),
    [](const ::testing::TestParamInfo<Beyond>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace vtt::faults
