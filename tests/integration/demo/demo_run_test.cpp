// The main demo as real processes: planner, tracker and plant started by vtt_launch from the
// bringup files, for each vendor mix, watched by the demo monitor on the ground-truth, pose,
// command and status topics. Passes only if the plant reported the goal, the true state was in
// the tube on every ground-truth sample, no command deadline was missed and no command refused
// but for timing (the timing rule, ../timing_rule.hpp), and the launch was clean (every process
// exited, and on SIGINT).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../plant/domain_lease.hpp"
#include "../stall_probe.hpp"
#include "../timing_rule.hpp"
#include "config/parameter_file.hpp"
#include "demo_monitor/demo_monitor.hpp"
#include "demo_monitor/figure6.hpp"
#include "demo_monitor/run_summary.hpp"

namespace vtt::demo {
namespace {

using launch::testing::LauncherProcess;
using launch::testing::TempDir;

const std::string kSource = VTT_SOURCE_DIR;

struct Mix {
  const char* name;
  const char* launch_file;
};

// The demo tests' domains: 150-159, one per running test, so that ctest -j and runs from other
// build trees at the same time never share one (domain_lease.hpp).

/// The last `n` lines of a process's output, for failure messages.
std::string tail(const std::string& text, std::size_t n = 60) {
  std::size_t pos = text.size();
  for (std::size_t k = 0; k <= n && pos != std::string::npos && pos > 0; ++k) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos || pos == 0 ? text : text.substr(pos + 1);
}

/// A parameter of the plant in the bringup's parameter file, in ms.
double plant_parameter_ms(const std::string& name) {
  return 1e3 * config::load_node_parameters(
                   {kSource + "/config/timing.yaml", kSource + "/config/plant.yaml"}, "/plant")
                   .required<double>(name);
}

class DemoRun : public ::testing::TestWithParam<Mix> {};

TEST_P(DemoRun, ReachesTheGoalInsideTheTubeWithoutDeadlineMisses) {
  const Mix mix = GetParam();
  const ::vtt::testing::DomainLease lease(150, 10);
  const int domain = lease.domain();
  const std::string vendor_xml = kSource + "/config/dds/loopback.{vendor}.xml";
  ::setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  ::setenv("VTT_DDS_CONFIG", vendor_xml.c_str(), 1);
  TempDir logs;
  const ::vtt::testing::StallProbe stalls;
  DemoMonitor monitor({{dds::Vendor::kCycloneDds, domain, "demo_test", "/", vendor_xml},
                       kSource + "/config/qos/vtt.yaml"});
  LauncherProcess launch(VTT_LAUNCH_EXE, {"--timeout", "240", "--log-dir", logs.path(),
                                          kSource + "/bringup/" + mix.launch_file});
  const int status = launch.wait(300);
  const RunRecord record = monitor.snapshot();
  RunSummary s = summarize(record);
  s.launcher_exit = status;
  s.launch = mix.launch_file;

  // Kept for a look after the test: build/.../demo/<mix>/summary.json, fig6.png.
  const std::filesystem::path out = std::filesystem::path(VTT_TEST_OUTPUT_DIR) / mix.name;
  std::filesystem::create_directories(out);
  std::ofstream(out / "summary.json") << to_json(s);
  if (record.tube) write_figure6(record, (out / "fig6.png").string(), mix.launch_file);
  RecordProperty("truth_samples", std::to_string(s.truth_samples));
  RecordProperty("robot_time_s", std::to_string(s.duration_s));
  RecordProperty("min_margin_m", s.min_margin_m ? std::to_string(*s.min_margin_m) : "none");
  RecordProperty("commands_accepted", std::to_string(s.commands_accepted));

  const std::string context = to_text(s) + "\n--- launcher stderr (tail) ---\n" +
                              tail(launch.err()) + "\n--- launcher stdout (tail) ---\n" +
                              tail(launch.out());
  EXPECT_EQ(status, 0) << context;
  EXPECT_TRUE(s.goal_reached) << context;
  ASSERT_TRUE(record.tube.has_value()) << context;
  EXPECT_GT(s.truth_samples, 100u) << context;
  EXPECT_EQ(s.truth_outside, 0u) << context;
  EXPECT_TRUE(s.always_inside_tube) << context;
  // The worst case at the declared bounds (config/plant.yaml): nothing contradicts the model.
  EXPECT_EQ(s.disturbance_mode, "worst_case") << context;
  EXPECT_EQ(s.sensor_mode, "corner") << context;
  EXPECT_EQ(s.model_violations, 0u) << context;
  EXPECT_FALSE(s.assumption_violated()) << context;
  // The timing rule (../timing_rule.hpp): a nominal run fails on a command deadline miss unless
  // a measured stall explains it, and on every refusal but timing ones. Commands follow poses.
  RecordProperty("command_deadline_misses", std::to_string(s.command_deadline_misses));
  RecordProperty("plant_max_pose_lateness_ms", std::to_string(s.plant_max_pose_lateness_ms));
  RecordProperty("machine_worst_stall_ms", std::to_string(stalls.worst_stall_ms()));
  ::vtt::testing::expect_deadline_misses_explained(
      s.command_deadline_misses, {s.plant_max_pose_lateness_ms, stalls.worst_stall_ms()},
      plant_parameter_ms("command_deadline_s"), plant_parameter_ms("pose_period_s"), context);
  RecordProperty("timing_refusals",
                 ::vtt::testing::expect_only_timing_refusals(s.refused_by_reason, context));
  EXPECT_GT(s.commands_accepted, 10u) << context;
  EXPECT_EQ(launch::testing::count_of(launch.err(), "SIGTERM"), 0) << "a node needed SIGTERM\n"
                                                                   << context;
}

INSTANTIATE_TEST_SUITE_P(Vendors, DemoRun,
                         ::testing::Values(Mix{"cyclonedds", "demo_cyclonedds.launch.yaml"},
                                           Mix{"fastdds", "demo_fastdds.launch.yaml"},
                                           Mix{"mixed", "demo_mixed.launch.yaml"},
                                           // Nav2's depot map served on /map (issue 16).
                                           Mix{"depot", "depot.launch.yaml"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(DemoProgram, RunsTheDefaultDemoAndWritesSummaryAndFigure) {
  const ::vtt::testing::DomainLease lease(150, 10);
  TempDir out;
  const std::string vendor_xml = kSource + "/config/dds/loopback.{vendor}.xml";
  LauncherProcess demo(VTT_DEMO_EXE,
                       {"--out", out.path(), "--domain", std::to_string(lease.domain()),
                        "--dds-config", vendor_xml, "--timeout", "240"});
  const int status = demo.wait(300);
  std::ifstream json(out.file("summary.json"));
  std::stringstream text;
  text << json.rdbuf();
  const std::string context = text.str() + "\n" + tail(demo.out()) + "\n" + tail(demo.err());
  EXPECT_EQ(status, 0) << context;
  EXPECT_NE(text.str().find("\"success\": true"), std::string::npos) << context;
  EXPECT_NE(demo.out().find("[demo] t "), std::string::npos) << "no progress line\n" << context;
  EXPECT_NE(demo.out().find("results in " + out.path()), std::string::npos) << context;
  EXPECT_GT(std::filesystem::file_size(out.file("fig6.svg")), 1000u);
  EXPECT_GT(std::filesystem::file_size(out.file("fig6.png")), 1000u);
  // Each node's vendor as it reported it: bringup/demo.launch.yaml's mixed default.
  EXPECT_NE(text.str().find(R"("vendors": {"planner": "fastdds", "tracker": "cyclonedds", )"
                            R"("plant": "fastdds"})"),
            std::string::npos)
      << context;
  EXPECT_NE(text.str().find(R"("node_failures": [])"), std::string::npos) << context;
}

TEST(DemoProgram, EndsAtOnceNamingTheNodeThatFailedAndSetsEveryVendor) {
  // The planner finds no tube and exits 1: the demo ends within seconds (not at the plant's
  // max_run_time_s), says which node failed with its last line, and calls the run not started.
  const ::vtt::testing::DomainLease lease(150, 10);
  TempDir out;
  const std::string vendor_xml = kSource + "/config/dds/loopback.{vendor}.xml";
  const auto started = std::chrono::steady_clock::now();
  LauncherProcess demo(VTT_DEMO_EXE,
                       {"--out", out.path(), "--domain", std::to_string(lease.domain()),
                        "--dds-config", vendor_xml, "--dds", "fastdds", "--timeout", "120", "--",
                        "scenario:=" + kSource + "/config/scenarios/unsolvable.yaml"});
  const int status = demo.wait(150);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::ifstream json(out.file("summary.json"));
  std::stringstream text;
  text << json.rdbuf();
  const std::string context = text.str() + "\n" + tail(demo.out()) + "\n" + tail(demo.err());
  EXPECT_EQ(status, 1) << context;
  EXPECT_LT(took_s, 60.0) << context;  // the planner's 5000 iterations, then the shutdown
  EXPECT_NE(demo.out().find("FAILURE: not started: no tube was received"), std::string::npos)
      << context;
  EXPECT_NE(demo.out().find("NODE FAILED: planner (exit code 1): planner: no tube"),
            std::string::npos)
      << context;
  EXPECT_NE(text.str().find(R"("node_failures": [{"node": "planner", "how": "exit code 1")"),
            std::string::npos)
      << context;
  EXPECT_NE(text.str().find(R"("started": false)"), std::string::npos) << context;
  EXPECT_EQ(text.str().find("-1"), std::string::npos) << "a sentinel figure\n" << context;
  // --dds fastdds: the monitor and every node on Fast DDS (the planner's command line is shown
  // with its death; the others may be stopped before they say which vendor they run).
  EXPECT_NE(demo.out().find("[demo] monitor on fastdds"), std::string::npos) << context;
  EXPECT_NE(demo.out().find("planner_dds:=fastdds tracker_dds:=fastdds plant_dds:=fastdds"),
            std::string::npos)
      << context;
  EXPECT_NE(demo.err().find("VTT_DDS_VENDOR=fastdds /"), std::string::npos) << context;
}

}  // namespace
}  // namespace vtt::demo
