// vtt_planner as a real process: exit statuses and messages for the shipped scenarios, a bad
// file, and, on both vendors, a late-joining reader that still gets the transient-local tube
// and the planner's log on /rosout.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "core/planning/tube_check.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "planner_test_support.hpp"
#include "ros2/graph/rosout_log.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/tube_file.hpp"

namespace vtt::planner_node {
namespace {

using launch::testing::LauncherProcess;
using launch::testing::TempDir;

const std::string kSource = VTT_SOURCE_DIR;
std::string scenario(const std::string& name) {
  return kSource + "/config/scenarios/" + name + ".yaml";
}

std::unique_ptr<LauncherProcess> planner(std::vector<std::string> args) {
  args.insert(args.end(), {"--ros-args", "--params-file", kSource + "/config/planner.yaml"});
  return std::make_unique<LauncherProcess>(VTT_PLANNER_EXE, args);
}

TEST(PlannerProcess, DryRunSolvesTheReferenceAndSavesACheckedTube) {
  TempDir dir;
  const std::string file = dir.file("tube.yaml");
  auto p = planner({"--dry-run", "--scenario", scenario("reference"), "--save-tube", file});
  EXPECT_EQ(p->wait(60), 0) << p->err();
  EXPECT_NE(p->out().find("solved in"), std::string::npos) << p->out();
  EXPECT_NE(p->out().find("iterations, tree"), std::string::npos) << "no progress: " << p->out();
  const scenario::TubeFile f = scenario::read_tube_file(file);
  const Scenario s = scenario::load_scenario(scenario("reference"));
  const planning::BoxWorldValidityChecker checker(s.workspace, s.obstacles);
  const std::vector<std::string> issues = planning::check_tube(f.tube, checker, s.initial, s.goal);
  EXPECT_TRUE(issues.empty()) << issues.front();
}

TEST(PlannerProcess, WithoutAParameterFileRunsOnTheShippedDefaults) {
  // The README's command as written: config/planner.yaml's values are the defaults.
  TempDir dir;
  const std::string file = dir.file("t.yaml");
  LauncherProcess p(VTT_PLANNER_EXE, {"--dry-run", "--save-tube", file});
  EXPECT_EQ(p.wait(60), 0) << p.err();
  EXPECT_NE(p.out().find("planner: scenario 'reference'"), std::string::npos) << p.out();
  EXPECT_TRUE(std::filesystem::exists(file)) << p.out();
}

TEST(PlannerProcess, NoTubeExitsOneAndSaysWhy) {
  struct Case {
    const char* name;
    const char* why;
  };
  for (const Case& c :
       {Case{"unsolvable", "no tube: unsolvable: the goal is not connected to the start"},
        Case{"start_in_collision", "no tube: start_in_collision"}}) {
    auto p = planner({"--dry-run", "--scenario", scenario(c.name)});
    EXPECT_EQ(p->wait(120), 1) << c.name << ": " << p->err();
    EXPECT_NE(p->err().find(c.why), std::string::npos) << c.name << ": " << p->err();
  }
}

TEST(PlannerProcess, BadInputExitsTwoWithFileAndLine) {
  TempDir dir;
  const std::string bad = dir.write("bad.yaml", "name: x\nworkspace: {x: [0, 10], y: [0]}\n");
  auto p = planner({"--dry-run", "--scenario", bad});
  EXPECT_EQ(p->wait(30), 2);
  EXPECT_NE(p->err().find("bad.yaml:2:"), std::string::npos) << p->err();
  auto q = planner({"--bogus"});
  EXPECT_EQ(q->wait(30), 2);
  EXPECT_NE(q->err().find("--bogus"), std::string::npos) << q->err();
  auto h = std::make_unique<LauncherProcess>(VTT_PLANNER_EXE, std::vector<std::string>{"--help"});
  EXPECT_EQ(h->wait(30), 0);
  EXPECT_NE(h->out().find("Usage: vtt_planner"), std::string::npos);
  EXPECT_NE(h->out().find("exit_after_s"), std::string::npos);
}

class PlannerOverDds : public ::testing::TestWithParam<std::pair<const char*, int>> {};

/// The options of the test's own participant, next to the planner on `domain`.
dds::ParticipantOptions test_participant(const char* vendor, int domain, const std::string& xml) {
  dds::ParticipantOptions options;
  options.vendor = dds::parse_vendor(vendor);
  options.domain_id = domain;
  options.node_name = "planner_test";
  options.config_file = xml;
  return options;
}

TEST_P(PlannerOverDds, LateJoinerGetsTheTubeAndSigintExitsZero) {
  const auto [vendor, domain] = GetParam();
  const std::string xml = kSource + "/config/dds/loopback.{vendor}.xml";
  TempDir dir;
  const std::string file = dir.file("tube.yaml");
  auto p = planner({"--dds", vendor, "--domain", std::to_string(domain), "--dds-config", xml,
                    "--save-tube", file});
  ASSERT_TRUE(p->wait_for("solved in", 60)) << p->err();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // published before we join
  dds::Participant participant(test_participant(vendor, domain, xml));
  const dds::QosProfiles qos = dds::load_qos_profiles(kSource + "/config/qos/vtt.yaml");
  std::mutex m;
  std::vector<msg::Tube> got;
  auto reader = participant.create_reader<msg::Tube>(
      "/vtt/tube", qos.at("tube"), [&](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard<std::mutex> lock(m);
        got.push_back(t);
      });
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (;;) {
    {
      const std::lock_guard<std::mutex> lock(m);
      if (!got.empty() || std::chrono::steady_clock::now() > until) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const scenario::TubeFile f = scenario::read_tube_file(file);
  {
    const std::lock_guard<std::mutex> lock(m);
    ASSERT_EQ(got.size(), 1U) << "late joiner got no tube; planner: " << p->err();
    ASSERT_EQ(got[0].boxes.size(), f.tube.boxes.size());
    EXPECT_EQ(got[0].boxes.back().state.x.upper, f.tube.boxes.back().state(0).upper());
    EXPECT_EQ(got[0].plan_id, f.tube.plan_id);
  }
  // The Figure 5 tool, live from the topic, also joins late and still draws the tube.
  auto fig = std::make_unique<LauncherProcess>(
      VTT_FIGURE5_EXE,
      std::vector<std::string>{"--live", "--dds", vendor, "--domain", std::to_string(domain),
                               "--dds-config", xml, "--qos", kSource + "/config/qos/vtt.yaml",
                               "--timeout", "20", "--out", dir.file("fig5")});
  EXPECT_EQ(fig->wait(60), 0) << fig->err();
  EXPECT_GT(std::filesystem::file_size(dir.file("fig5.png")), 1000U);
  p->signal(SIGINT);
  EXPECT_EQ(p->wait(30), 0) << p->err();
}

// The planner's log as ROS 2 tools read it: rcl_interfaces/msg/Log on /rosout (transient local,
// so a late rqt_console still gets it), named after the node in its namespace, with the text
// and the severity of each console line.
TEST_P(PlannerOverDds, PublishesItsLogOnRosout) {
  const auto [vendor, domain] = GetParam();
  const std::string xml = kSource + "/config/dds/loopback.{vendor}.xml";
  auto p = planner({"--dds", vendor, "--domain", std::to_string(domain), "--dds-config", xml,
                    "--ros-args", "-r", "__ns:=/robot1"});
  ASSERT_TRUE(p->wait_for("solved in", 60)) << p->err();
  dds::Participant participant(test_participant(vendor, domain, xml));
  std::mutex m;
  std::vector<msg::Log> got;
  auto reader = participant.create_reader<msg::Log>("/rosout", ros2::rosout_qos(),
                                                    [&](const msg::Log& l, const dds::SampleInfo&) {
                                                      const std::lock_guard<std::mutex> lock(m);
                                                      got.push_back(l);
                                                    });
  const auto solved = [&] {
    const std::lock_guard<std::mutex> lock(m);
    return std::ranges::any_of(
        got, [](const msg::Log& l) { return l.msg.find("solved in") != std::string::npos; });
  };
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!solved() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  p->signal(SIGINT);
  EXPECT_EQ(p->wait(30), 0) << p->err();
  const std::lock_guard<std::mutex> lock(m);
  ASSERT_TRUE(!got.empty()) << "nothing on /rosout; planner: " << p->out();
  EXPECT_TRUE(got.front().msg.starts_with("planner: scenario 'reference'")) << got.front().msg;
  const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  for (const msg::Log& l : got) {
    EXPECT_EQ(l.name, "robot1.planner");
    EXPECT_EQ(l.level, msg::Log::kInfo) << l.msg;
    EXPECT_LE(now_s - l.stamp.sec, 120) << l.msg;
    // Every record was also a console line of the planner, after rcutils' prefix.
    EXPECT_NE(p->out().find("] [robot1.planner]: " + l.msg + "\n"), std::string::npos) << l.msg;
  }
  EXPECT_TRUE(std::ranges::any_of(
      got, [](const msg::Log& l) { return l.msg.find("solved in") != std::string::npos; }));
}

using ::vtt::testing::eventually;
using ::vtt::testing::goal_pose;

// goal_source: topic, as a ROS 2 user drives it: goals from rviz on /goal_pose, the robot's pose
// enclosure on /vtt/pose. A goal in an obstacle is refused (log and /diagnostics, no tube); a
// valid one gets a checked tube to its box, from the scenario's start before any pose and from
// the robot's enclosure after one.
TEST_P(PlannerOverDds, ServesGoalsFromGoalPose) {
  const auto [vendor, domain] = GetParam();
  const std::string xml = kSource + "/config/dds/loopback.{vendor}.xml";
  auto p = planner({"--dds", vendor, "--domain", std::to_string(domain + 10), "--dds-config", xml,
                    "--ros-args", "-p", "goal_source:=topic", "-p", "goal_tolerance_m:=0.4"});
  ASSERT_TRUE(p->wait_for("waiting for goals", 30)) << p->err();
  dds::Participant participant(test_participant(vendor, domain + 10, xml));
  const dds::QosProfiles qos = dds::load_qos_profiles(kSource + "/config/qos/vtt.yaml");
  std::mutex m;
  std::vector<msg::Tube> tubes;
  std::vector<std::string> states;
  auto tube_reader = participant.create_reader<msg::Tube>(
      "/vtt/tube", qos.at("tube"), [&](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard<std::mutex> lock(m);
        tubes.push_back(t);
      });
  auto status_reader = participant.create_reader<msg::DiagnosticArray>(
      "/diagnostics", qos.at("status"), [&](const msg::DiagnosticArray& a, const dds::SampleInfo&) {
        const std::lock_guard<std::mutex> lock(m);
        for (const auto& st : a.status) {
          for (const auto& kv : st.values) {
            if (kv.key == "state") states.push_back(kv.value);
          }
        }
      });
  auto goals = participant.create_writer<msg::PoseStamped>("/goal_pose", qos.at("goal"));
  auto poses = participant.create_writer<msg::StateEnclosure>("/vtt/pose", qos.at("pose"));
  ASSERT_TRUE(
      eventually([&] { return goals.matched_count() > 0 && poses.matched_count() > 0; }, 20));
  const auto tube_count = [&] {
    const std::lock_guard<std::mutex> lock(m);
    return tubes.size();
  };

  goals.write(goal_pose(3.0, 3.0));  // inside obstacle 0: x [2.5, 3.5], y [0, 6]
  ASSERT_TRUE(p->wait_for("goal refused: goal (3, 3) is inside obstacle 0", 20)) << p->err();
  EXPECT_TRUE(eventually(
      [&] {
        const std::lock_guard<std::mutex> lock(m);
        return std::ranges::find(states, "goal refused") != states.end();
      },
      10));
  EXPECT_EQ(tube_count(), 0U) << "a refused goal published a tube";

  goals.write(goal_pose(8.75, 1.5));
  ASSERT_TRUE(eventually([&] { return tube_count() == 1; }, 60)) << p->err();
  const Scenario s = scenario::load_scenario(scenario("reference"));
  {
    const std::lock_guard<std::mutex> lock(m);
    const msg::Tube& t = tubes[0];
    EXPECT_GE(t.goal.x.lower, 8.35);
    EXPECT_LE(t.goal.x.upper, 9.15);
    EXPECT_GE(t.goal.y.lower, 1.1);
    EXPECT_LE(t.goal.y.upper, 1.9);
    EXPECT_EQ(t.initial.x.lower, s.initial(0).lower());  // no pose yet: the scenario's start
  }

  // The robot stopped at that goal: the next plan starts from its enclosure (grown by its width).
  msg::StateEnclosure at_goal;
  at_goal.header.frame_id = "map";
  at_goal.box = {{8.6, 8.7}, {1.4, 1.5}, {-0.05, 0.05}};
  poses.write(at_goal);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  goals.write(goal_pose(1.0, 1.5));
  ASSERT_TRUE(eventually([&] { return tube_count() == 2; }, 60)) << p->err();
  {
    const std::lock_guard<std::mutex> lock(m);
    const msg::Tube& t = tubes[1];
    EXPECT_NE(t.plan_id, tubes[0].plan_id);
    EXPECT_LE(t.initial.x.lower, 8.5 + 1e-9);
    EXPECT_GE(t.initial.x.upper, 8.8 - 1e-9);
    EXPECT_LE(t.initial.theta.lower, -0.15 + 1e-9);
    // The first box holds the start: the tracker finds the stopped robot inside the tube.
    EXPECT_LE(t.boxes.front().state.x.lower, t.initial.x.lower);
    EXPECT_GE(t.boxes.front().state.x.upper, t.initial.x.upper);
  }
  p->signal(SIGINT);
  EXPECT_EQ(p->wait(30), 0) << p->err();
}

INSTANTIATE_TEST_SUITE_P(Vendors, PlannerOverDds,
                         ::testing::Values(std::make_pair("cyclonedds", 71),
                                           std::make_pair("fastdds", 72)));

}  // namespace
}  // namespace vtt::planner_node
