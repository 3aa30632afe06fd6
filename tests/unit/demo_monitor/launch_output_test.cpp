// The demo's reading of vtt_launch's output: the lines below are as the launcher writes them
// (tools/launch/supervisor.cpp, output_sink.cpp) for a planner that found no tube.
#include "demo_monitor/launch_output.hpp"

#include <gtest/gtest.h>

namespace vtt::demo {
namespace {

TEST(LaunchOutput, NamesTheNodeThatDiedWithItsLastErrorLine) {
  LaunchOutput out;
  out.on_line("[INFO] [planner-1]: process started with pid [18921]", true);
  out.on_line("[planner-1] planner: 5000 iterations, tree 153 nodes, best 3.4 m from the goal",
              false);
  out.on_line("[planner-1] planner: no tube: timeout: no tube within 5000 iterations", true);
  out.on_line("[tracker-2] tube 77: 91 boxes", false);
  out.on_line(
      "[ERROR] [planner-1]: process has died [pid 18921, exit code 1, cmd '/b/vtt_planner "
      "--scenario x.yaml, with a comma']",
      true);
  out.on_line("[INFO] [launch]: shutting down: process[planner-1] exited and has on_exit: shutdown",
              true);
  out.on_line("[INFO] [tracker-2]: process stopped by the launcher's SIGINT [pid 18922]", true);
  const std::vector<NodeFailure> f = out.failures();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].node, "planner");
  EXPECT_EQ(f[0].how, "exit code 1");
  EXPECT_EQ(f[0].last_line, "planner: no tube: timeout: no tube within 5000 iterations");
}

TEST(LaunchOutput, UsesStdoutWhenANodeWroteNoErrorAndKnowsSignalsAndStartFailures) {
  LaunchOutput out;
  out.on_line("[plant-3] t=1.0 s: moving", false);
  out.on_line("[ERROR] [plant-3]: process has died [pid 7, killed by SIGSEGV (11), cmd 'p']", true);
  out.on_line("[ERROR] [tracker-2]: executable 'vtt_trackr' not found (searched: /a, /b)", true);
  const std::vector<NodeFailure> f = out.failures();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].node, "plant");
  EXPECT_EQ(f[0].how, "killed by SIGSEGV (11)");
  EXPECT_EQ(f[0].last_line, "t=1.0 s: moving");
  EXPECT_EQ(f[1].node, "tracker");
  EXPECT_EQ(f[1].how, "could not be started");
  EXPECT_EQ(f[1].last_line, "executable 'vtt_trackr' not found (searched: /a, /b)");
}

TEST(LaunchOutput, TheLastLineIsTheMessageOfTheNodesLogLine) {
  LaunchOutput out;
  out.on_line("[planner-1] [INFO] [1700000000.123456789] [planner]: planner: scenario 'x'", false);
  out.on_line("[planner-1] [ERROR] [1700000000.223456789] [planner]: planner: no tube: timeout",
              true);
  out.on_line("[plant-3] [WARN] [1700000000.3] [robot1.plant]: stopped: no command", true);
  out.on_line("[plant-3] [NOTICE] [1] [plant]: kept as it is", true);
  out.on_line("[ERROR] [planner-1]: process has died [pid 7, exit code 1, cmd 'p']", true);
  out.on_line("[ERROR] [plant-3]: process has died [pid 8, exit code 2, cmd 'p']", true);
  const auto f = out.failures();
  ASSERT_EQ(f.size(), 2U);
  EXPECT_EQ(f[0].last_line, "planner: no tube: timeout");
  EXPECT_EQ(f[1].last_line, "[NOTICE] [1] [plant]: kept as it is");
}

TEST(LaunchOutput, ACleanRunHasNoFailures) {
  LaunchOutput out;
  out.on_line("[INFO] [plant-3]: process has finished cleanly [pid 3]", true);
  out.on_line("[WARNING] [launch]: received SIGINT", true);
  out.on_line("[ERROR] [launch]: cannot create log folder /x: denied", true);
  out.on_line("[tracker-2] warning: pose deadline missed", true);
  out.on_line("not a launcher line", false);
  EXPECT_TRUE(out.failures().empty());
}

}  // namespace
}  // namespace vtt::demo
