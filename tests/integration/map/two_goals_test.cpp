// A robot sent from goal to goal, as a ROS 2 user does it: bringup/robot.launch.yaml (map server
// on Nav2's depot map, planner on /map and /goal_pose, tracker, plant with after_goal: wait) in
// processes; the test sends two goals on /goal_pose, the second once the plant reports the first
// reached. What must hold whatever the timing: each goal is reached, the true state lies in a box
// of a tube the planner published on every ground-truth sample, and the plant refuses no command
// but for timing (the timing rule, ../timing_rule.hpp).
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "../launch/launcher_process.hpp"
#include "../planner/planner_test_support.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/plant_interface.hpp"

namespace vtt {
namespace {

using launch::testing::LauncherProcess;
using ::vtt::testing::eventually;
using ::vtt::testing::goal_pose;

const std::string kSource = VTT_SOURCE_DIR;

struct Seen {
  std::mutex m;
  std::vector<msg::Tube> tubes;
  std::vector<msg::StateStamped> truth;
  std::map<std::string, std::string> plant;  // the plant's latest status values
  int goals_reached = 0;                     // goal_reached false -> true transitions
  bool was_reached = false;
};

bool in_some_tube(const std::vector<msg::Tube>& tubes, const msg::StateStamped& x) {
  for (const msg::Tube& t : tubes) {
    for (const msg::TubeBox& b : t.boxes) {
      const msg::StateBox& s = b.state;
      if (s.x.lower <= x.x && x.x <= s.x.upper && s.y.lower <= x.y && x.y <= s.y.upper &&
          s.theta.lower <= x.theta && x.theta <= s.theta.upper) {
        return true;
      }
    }
  }
  return false;
}

TEST(TwoGoals, TheRobotGoesFromGoalToGoalInsideItsTubes) {
  const int domain = 98;
  const std::string xml = kSource + "/config/dds/loopback.{vendor}.xml";
  ::setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  ::setenv("VTT_DDS_CONFIG", xml.c_str(), 1);
  LauncherProcess launch(VTT_LAUNCH_EXE, {kSource + "/bringup/robot.launch.yaml"});
  dds::ParticipantOptions options;
  options.vendor = dds::Vendor::kCycloneDds;
  options.domain_id = domain;
  options.node_name = "two_goals_test";
  options.config_file = xml;
  dds::Participant participant(options);
  const dds::QosProfiles qos = dds::load_qos_profiles(kSource + "/config/qos/vtt.yaml");
  Seen seen;
  auto tubes = participant.create_reader<msg::Tube>(
      "/vtt/tube", qos.at("tube"), [&](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard lock(seen.m);
        seen.tubes.push_back(t);
      });
  auto truth = participant.create_reader<msg::StateStamped>(
      "/vtt/debug/ground_truth", qos.at("default"),  // reliable: every sample, as the demo's
      [&](const msg::StateStamped& x, const dds::SampleInfo&) {
        const std::lock_guard lock(seen.m);
        seen.truth.push_back(x);
      });
  auto status = participant.create_reader<msg::DiagnosticArray>(
      "/diagnostics", qos.at("status"), [&](const msg::DiagnosticArray& a, const dds::SampleInfo&) {
        const std::lock_guard lock(seen.m);
        for (const msg::DiagnosticStatus& st : a.status) {
          if (st.name != "/plant") continue;
          for (const msg::KeyValue& kv : st.values) seen.plant[kv.key] = kv.value;
          const bool reached =
              seen.plant[std::string(plant_node::status_key::kGoalReached)] == "true";
          if (reached && !seen.was_reached) ++seen.goals_reached;
          seen.was_reached = reached;
        }
      });
  auto goals = participant.create_writer<msg::PoseStamped>("/goal_pose", qos.at("goal"));
  ASSERT_TRUE(eventually([&] { return goals.matched_count() > 0; }, 30)) << launch.err();
  ASSERT_TRUE(launch.wait_for("obstacle boxes", 30)) << launch.out() << launch.err();
  // Waits for the plant's n-th goal, reading the launcher's output meanwhile (an unread pipe
  // would block the launcher and then the nodes).
  const auto reached = [&](int n, int seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    for (;;) {
      {
        const std::lock_guard lock(seen.m);
        if (seen.goals_reached >= n) return true;
      }
      if (std::chrono::steady_clock::now() > until) return false;
      launch.wait_for("\x01 (nothing: only pumps the pipes)", 0.1);
    }
  };
  // Two goals along a free corridor of the depot map (x 1 to 9 m around y = 1.5 m).
  goals.write(goal_pose(5.25, 1.5));
  ASSERT_TRUE(reached(1, 90)) << launch.out() << launch.err();
  goals.write(goal_pose(8.25, 1.5));
  ASSERT_TRUE(reached(2, 90)) << launch.out() << launch.err();
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(60), 130) << launch.err();  // ros2 launch's status after SIGINT
  EXPECT_EQ(launch.out().find("needed SIGTERM"), std::string::npos) << launch.out();

  const std::lock_guard lock(seen.m);
  ASSERT_EQ(seen.tubes.size(), 2U);
  ASSERT_GT(seen.truth.size(), 500U);
  std::size_t outside = 0;
  for (const msg::StateStamped& x : seen.truth) {
    if (!in_some_tube(seen.tubes, x)) ++outside;
  }
  EXPECT_EQ(outside, 0U) << "of " << seen.truth.size() << " ground-truth samples";
  // The robot ended at the second goal: in its box, (8.25, 1.5) +- goal_tolerance_m (0.5 m).
  const msg::StateStamped& last = seen.truth.back();
  EXPECT_NEAR(last.x, 8.25, 0.5);
  EXPECT_NEAR(last.y, 1.5, 0.5);
  // No refusal but for timing (late or expired commands the timing rule explains).
  for (const auto& [key, value] : seen.plant) {
    if (!key.starts_with(plant_node::status_key::kRefusedPrefix) || value == "0") continue;
    // late, expired: the timing rule's; finished: commands sent before the tracker saw the
    // robot stand at the goal.
    EXPECT_TRUE(key.ends_with("late") || key.ends_with("expired") || key.ends_with("finished"))
        << key << " = " << value;
  }
}

}  // namespace
}  // namespace vtt
