// vtt_launch end to end with real processes: command lines, exit status, respawn, output.

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "launch_test_fixture.hpp"

namespace vtt::launch::testing {
namespace {

TEST_F(LaunchTest, HelpAndUsageErrors) {
  LauncherProcess help(VTT_LAUNCH_EXE, {"--help"});
  EXPECT_EQ(help.wait(30), 0);
  EXPECT_NE(help.out().find("usage: vtt_launch"), std::string::npos);
  LauncherProcess bad(VTT_LAUNCH_EXE, {"--frobnicate"});
  EXPECT_EQ(bad.wait(30), 2);
  EXPECT_NE(bad.err().find("unknown option '--frobnicate'"), std::string::npos) << bad.err();
}

TEST_F(LaunchTest, DryRunPrintsResolvedCommandLines) {
  const int status = run(R"(launch:
  - arg: {name: dds, default: fastdds}
  - node:
      exec: vtt_fake_node
      name: planner
      namespace: vtt
      args: "--lines 1"
      param: [{from: /cfg/planner.yaml}, {name: rate, value: 10}]
      remap: [{from: tube, to: /vtt/tube}]
      dds: $(var dds)
)",
                         {"--dry-run", "dds:=cyclonedds"});
  EXPECT_EQ(status, 0) << last_->err();
  const std::string expected = std::string("[planner-1] VTT_DDS_VENDOR=cyclonedds ") +
                               VTT_FAKE_NODE_DIR +
                               "/vtt_fake_node --lines 1 --dds cyclonedds --ros-args -r "
                               "__node:=planner -r __ns:=/vtt --params-file /cfg/planner.yaml -p "
                               "rate:=10 -r tube:=/vtt/tube\n";
  EXPECT_NE(last_->out().find(expected), std::string::npos) << last_->out();
  EXPECT_EQ(last_->err().find("process started"), std::string::npos);  // nothing was started
}

// bringup/two_robots.launch.yaml: each robot is one include of demo.launch.yaml inside a group
// that pushes its namespace; stand-in executables of the three node names make the check
// independent of what else is built.
TEST_F(LaunchTest, DryRunOfTwoRobotsPutsEachIncludeInItsNamespace) {
  std::filesystem::create_directories(dir_.file("bin"));
  for (const char* exe : {"vtt_planner", "vtt_tracker", "vtt_plant"}) {
    const std::string path = dir_.write(std::string("bin/") + exe, "#!/bin/sh\n");
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  }
  LauncherProcess dry(VTT_LAUNCH_EXE,
                      {"--dry-run", "--share-dir", VTT_SOURCE_DIR, "--exec-path", dir_.file("bin"),
                       "seed2:=5", VTT_SOURCE_DIR "/bringup/two_robots.launch.yaml"});
  ASSERT_EQ(dry.wait(30), 0) << dry.err();
  const std::string bin = dir_.file("bin/");
  const std::string scenario =
      std::string("--scenario ") + VTT_SOURCE_DIR + "/config/scenarios/reference.yaml --dds ";
  const std::regex command(R"(\[(\w+)-(\d)\] VTT_DDS_VENDOR=(\w+) (\S+) (.*))");
  std::vector<std::string> seen;
  std::istringstream lines(dry.out());
  for (std::string l; std::getline(lines, l);) {
    std::smatch m;
    if (!std::regex_match(l, m, command)) {
      continue;
    }
    const std::string ns = m[2].str() < "4" ? "/robot1" : "/robot2";
    EXPECT_EQ(m[4].str(), bin + "vtt_" + m[1].str()) << l;
    // The tracker and the plant read the shared timing first (config/timing.yaml).
    const std::string timing = m[1].str() == "planner" ? std::string()
                                                       : std::string(" --params-file ") +
                                                             VTT_SOURCE_DIR + "/config/timing.yaml";
    EXPECT_NE(
        l.find(scenario + m[3].str() + " --ros-args -r __node:=" + m[1].str() + " -r __ns:=" + ns +
               timing + " --params-file " + VTT_SOURCE_DIR + "/config/" + m[1].str() + ".yaml"),
        std::string::npos)
        << l;
    seen.push_back(m[1].str() + ns + " " + m[3].str());
    if (m[1].str() == "plant") {
      EXPECT_TRUE(l.ends_with(ns == "/robot1" ? "-p seed:=1" : "-p seed:=5")) << l;
    }
  }
  // robot2 swaps robot1's vendors: every link crosses vendors in both robots.
  EXPECT_EQ(seen, (std::vector<std::string>{"planner/robot1 fastdds", "tracker/robot1 cyclonedds",
                                            "plant/robot1 fastdds", "planner/robot2 cyclonedds",
                                            "tracker/robot2 fastdds", "plant/robot2 cyclonedds"}))
      << dry.out();
}

TEST_F(LaunchTest, ChildGetsRosArgsEnvironmentAndVendor) {
  const int status = run(R"(launch:
  - set_env: {name: VTT_TEST_GLOBAL, value: g}
  - node:
      exec: vtt_fake_node
      name: tracker
      args: "--exit-after 0 --print-args --print-env VTT_DDS_VENDOR --print-env VTT_TEST_GLOBAL --print-env X"
      env: [{name: X, value: "x 1"}]
      param: [{name: gains, value: [1, 2]}]
      dds: fastdds
      on_exit: shutdown
)");
  EXPECT_EQ(status, 0) << last_->err();
  const std::string& out = last_->out();
  for (const char* l :
       {"arg: --dds", "arg: fastdds", "arg: --ros-args", "arg: __node:=tracker",
        "arg: gains:=[1, 2]", "env VTT_DDS_VENDOR=fastdds", "env VTT_TEST_GLOBAL=g", "env X=x 1"}) {
    EXPECT_NE(out.find(line("tracker-1", l)), std::string::npos) << l << "\n" << out;
  }
}

TEST_F(LaunchTest, OnExitShutdownPropagatesTheExitCodeAndStopsTheOthers) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: plant, args: "--exit-after 0.3 --exit-code 7",
           on_exit: shutdown}
  - node: {exec: vtt_fake_node, name: tracker}
)");
  EXPECT_EQ(status, 7) << last_->err();
  EXPECT_NE(last_->out().find("[tracker-2] signal SIGINT"), std::string::npos) << last_->out();
  EXPECT_NE(last_->err().find("exit status 7: plant-1 (on_exit: shutdown) exited with status 7"),
            std::string::npos)
      << last_->err();
}

TEST_F(LaunchTest, SuccessfulRunExitsZero) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: plant, args: "--exit-after 0.2", on_exit: shutdown}
  - node: {exec: vtt_fake_node, name: tracker}
)");
  EXPECT_EQ(status, 0) << last_->err();
}

TEST_F(LaunchTest, TriggerKilledBySignalGives128PlusSignal) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: plant, args: "--abort-after 0.2", on_exit: shutdown}
)");
  EXPECT_EQ(status, 128 + SIGABRT) << last_->err();
  EXPECT_NE(last_->err().find("killed by SIGABRT"), std::string::npos) << last_->err();
}

TEST_F(LaunchTest, AnotherNodeFailingMakesACleanTriggerFail) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: plant, args: "--exit-after 1.0", on_exit: shutdown}
  - node: {exec: vtt_fake_node, name: planner, args: "--exit-after 0 --exit-code 3"}
)");
  EXPECT_EQ(status, 1) << last_->err();
  EXPECT_NE(last_->err().find("failed: planner-2 exit code 3"), std::string::npos) << last_->err();
}

TEST_F(LaunchTest, RespawnRestartsUpToTheRetryLimit) {
  const std::string count = dir_.file("starts");
  const int status = run(R"(launch:
  - node:
      exec: vtt_fake_node
      name: tracker
      args: "--exit-after 0.05 --exit-code 3 --count-file )" +
                         count + R"("
      respawn: true
      respawn_delay: 0.2
      respawn_max_retries: 2
)");
  // 1 start + 2 respawns; then its death is final and counts as a failure.
  EXPECT_EQ(status, 1) << last_->err();
  std::ifstream in(count);
  int lines = 0;
  for (std::string l; std::getline(in, l);) {
    ++lines;
  }
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(count_of(last_->err(), "[INFO] [tracker-1]: process started with pid"), 3);
  EXPECT_EQ(count_of(last_->err(), "respawning in 0.2 s"), 2);
  EXPECT_NE(last_->err().find("respawn_max_retries (2) reached"), std::string::npos);
}

TEST_F(LaunchTest, RespawnBringsBackAKilledNodeAndTheRunStillSucceeds) {
  auto l = launch(R"(launch:
  - node: {exec: vtt_fake_node, name: tracker, respawn: true, respawn_delay: 0.1}
  - node: {exec: vtt_fake_node, name: plant, args: "--exit-after 3", on_exit: shutdown}
)");
  ASSERT_TRUE(l->wait_for("[tracker-1] ready", 30));
  const pid_t first = started_pid(l->err(), "tracker-1");
  ASSERT_GT(first, 0);
  ::kill(first, SIGKILL);
  ASSERT_TRUE(l->wait_for("[tracker-1] ready", 30, 2)) << l->err();
  const pid_t second = started_pid(l->err(), "tracker-1", 2);
  EXPECT_GT(second, 0);
  EXPECT_NE(second, first);
  EXPECT_EQ(l->wait(60), 0) << l->err();
  EXPECT_NE(l->err().find("killed by SIGKILL"), std::string::npos);
  EXPECT_NE(l->err().find("fastdds shm clean"), std::string::npos) << l->err();
}

// Three children write lines in pieces at the same time; each forwarded line must be whole.
TEST_F(LaunchTest, OutputLinesStayWholeAndPrefixed) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: a, args: "--partial 40 --exit-after 0.1"}
  - node: {exec: vtt_fake_node, name: b, args: "--partial 40 --exit-after 0.1"}
  - node: {exec: vtt_fake_node, name: c, args: "--partial 40 --stderr --lines 500 --tail end --exit-after 0.1"}
)");
  EXPECT_EQ(status, 0) << last_->err();
  const std::regex ok(R"(\[(a-1|b-2|c-3)\] (part-a part-b part-c \d+|ready|end))");
  std::istringstream out(last_->out());
  int parts = 0;
  for (std::string l; std::getline(out, l);) {
    EXPECT_TRUE(std::regex_match(l, ok)) << "torn or unprefixed line: '" << l << "'";
    parts += l.find("part-c") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(parts, 80);  // c's partial lines went to stderr
  EXPECT_NE(last_->out().find("[c-3] end\n"), std::string::npos);  // last line had no '\n'
  EXPECT_EQ(count_of(last_->err(), "[c-3] part-a part-b part-c "), 40);
  EXPECT_EQ(count_of(last_->err(), "[c-3] line "), 500);
}

TEST_F(LaunchTest, OutputLogGoesToFilesOnly) {
  const int status = run(R"(launch:
  - node: {exec: vtt_fake_node, name: quiet, args: "--lines 3 --exit-after 0", output: log}
)");
  EXPECT_EQ(status, 0) << last_->err();
  EXPECT_EQ(last_->out().find("[quiet-1]"), std::string::npos) << last_->out();
  std::ifstream log(dir_.file("logs/quiet-1-stdout.log"));
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_EQ(text.str(), "line 0\nline 1\nline 2\nready\n");
  EXPECT_TRUE(std::filesystem::exists(dir_.file("logs/launch.log")));
}

TEST_F(LaunchTest, BadLaunchFilesSayFileLineAndWhat) {
  const std::string file = dir_.file("test.launch.yaml");
  EXPECT_EQ(run("launch:\n  - node:\n      exec: vtt_fake_node\n      respwan: true\n"), 2);
  EXPECT_NE(last_->err().find(file + ":4:7: unknown key 'respwan' in 'node'"), std::string::npos)
      << last_->err();
  EXPECT_EQ(run("launch:\n  - node: {exec: no_such_program_here}\n"), 2);
  EXPECT_NE(last_->err().find(file + ":2: executable 'no_such_program_here' not found"),
            std::string::npos)
      << last_->err();
  EXPECT_EQ(run("launch:\n  - node: {exec: vtt_fake_node\n"), 2);
  EXPECT_NE(last_->err().find(file + ":3:1: malformed YAML"), std::string::npos) << last_->err();
  EXPECT_EQ(run("launch:\n  - arg: {name: dds}\n"), 2);
  EXPECT_NE(last_->err().find("give it as dds:=VALUE"), std::string::npos) << last_->err();
}

}  // namespace
}  // namespace vtt::launch::testing
