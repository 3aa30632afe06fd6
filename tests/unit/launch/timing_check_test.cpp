// The launcher's start-up cross-check of the timing a robot's tracker and plant share, on the
// shipped files (they must agree) and on files that disagree in each of the three relations.
#include "launch/timing_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "launch/command_line.hpp"
#include "launch/launch_error.hpp"

namespace vtt::launch {
namespace {

const std::string kConfig = std::string(VTT_SOURCE_DIR) + "/config";

NodeSpec node(const std::string& name, const std::string& ns, std::vector<std::string> files,
              std::vector<InlineParam> params = {}) {
  NodeDescription d;
  d.exec = "vtt_" + name;
  d.name = name;
  d.ros_namespace = ns;
  d.param_files = std::move(files);
  d.params = std::move(params);
  return {d, build_command(d, 1, "/bin/" + d.exec, {})};
}

std::vector<NodeSpec> robot(const std::string& ns, std::vector<InlineParam> tracker_params,
                            std::vector<InlineParam> plant_params) {
  return {node("tracker", ns, {kConfig + "/timing.yaml", kConfig + "/tracker.yaml"},
               std::move(tracker_params)),
          node("plant", ns, {kConfig + "/timing.yaml", kConfig + "/plant.yaml"},
               std::move(plant_params))};
}

std::string problem(const std::vector<NodeSpec>& specs) {
  try {
    check_shared_timing(specs);
  } catch (const LaunchError& e) {
    return e.what();
  }
  return "";
}

TEST(TimingCheck, TheShippedFilesAgree) { EXPECT_EQ(problem(robot("/", {}, {})), ""); }

TEST(TimingCheck, APosePeriodThatDiffersIsNamedWithBothOrigins) {
  const std::string p = problem(robot("/robot1", {}, {{"pose_period_s", "0.03"}}));
  EXPECT_NE(p.find("the tracker's pose_period_s 0.02 (" + kConfig + "/timing.yaml:"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("differs from the plant's pose_period_s 0.03 (command line"), std::string::npos)
      << p;
  EXPECT_NE(p.find("namespace /robot1"), std::string::npos) << p;
}

TEST(TimingCheck, APoseDeadlineShorterThanThePlantsPeriodCannotMatch) {
  // The tracker's own file keeps pose_deadline_s at 0.04 while both periods become 0.05.
  const std::string p =
      problem(robot("/", {{"pose_period_s", "0.05"}}, {{"pose_period_s", "0.05"}}));
  EXPECT_EQ(p.find("differs"), std::string::npos) << p;
  EXPECT_NE(p.find("pose_deadline_s 0.04 (" + kConfig + "/tracker.yaml:"), std::string::npos) << p;
}

TEST(TimingCheck, AControlPeriodBeyondTheCommandDeadlineCannotMatch) {
  const std::string p = problem(robot("/", {}, {{"command_deadline_s", "0.01"}}));
  EXPECT_NE(p.find("control_period_s 0.02"), std::string::npos) << p;
  EXPECT_NE(p.find("exceeds the plant's command_deadline_s 0.01"), std::string::npos) << p;
}

TEST(TimingCheck, RobotsInOtherNamespacesAreNotCompared) {
  std::vector<NodeSpec> specs = robot("/robot1", {}, {});
  for (NodeSpec& s : robot("/robot2", {{"pose_period_s", "0.05"}, {"pose_deadline_s", "0.1"}},
                           {{"pose_period_s", "0.05"}, {"command_deadline_s", "0.1"}})) {
    specs.push_back(std::move(s));
  }
  EXPECT_EQ(problem(specs), "");
}

TEST(TimingCheck, DefaultsStandInForWhatNoFileSets) {
  // No timing.yaml: the nodes' defaults (config::SharedTiming) are the shipped values.
  const std::vector<NodeSpec> specs = {node("tracker", "/", {kConfig + "/tracker.yaml"}),
                                       node("plant", "/", {kConfig + "/plant.yaml"})};
  EXPECT_EQ(problem(specs), "");
  const std::vector<NodeSpec> bad = {
      node("tracker", "/", {kConfig + "/tracker.yaml"}),
      node("plant", "/", {kConfig + "/plant.yaml"}, {{"pose_period_s", "0.03"}})};
  EXPECT_NE(problem(bad).find("the tracker's pose_period_s 0.02 (default)"), std::string::npos)
      << problem(bad);
}

}  // namespace
}  // namespace vtt::launch
