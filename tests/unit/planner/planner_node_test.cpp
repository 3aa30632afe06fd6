// PlannerNode with a recording publisher: what goes on the wire for a solved and a failed plan.
#include "planner/planner_node.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "../core/planning/reference_scenario.hpp"
#include "config/config_error.hpp"
#include "config/parameter_file.hpp"
#include "config/yaml_loader.hpp"
#include "dds/messages/traits.hpp"
#include "node/planner_interface.hpp"
#include "planner/plan_messages.hpp"
#include "scenario/tube_file.hpp"

namespace vtt::planner_node {
namespace {

class Recorder final : public PlanPublisher {
 public:
  void publish_tube(const msg::Tube& t) override { tubes.push_back(t); }
  void publish_markers(const msg::MarkerArray& m) override { markers.push_back(m); }
  void publish_status(const msg::DiagnosticArray& s) override { statuses.push_back(s); }
  std::vector<msg::Tube> tubes;
  std::vector<msg::MarkerArray> markers;
  std::vector<msg::DiagnosticArray> statuses;
};

std::string value(const msg::DiagnosticArray& a, std::string_view key) {
  for (const msg::KeyValue& kv : a.status.at(0).values) {
    if (kv.key == key) return kv.value;
  }
  return "<missing>";
}

int count_ns(const msg::MarkerArray& a, const std::string& ns) {
  int n = 0;
  for (const msg::Marker& m : a.markers) n += m.ns == ns;
  return n;
}

TEST(PlannerNode, SolvedPlanPublishesACheckedTubeSceneAndStatus) {
  Recorder rec;
  PlannerSettings settings;
  settings.save_tube =
      (std::filesystem::temp_directory_path() / "vtt_planner_node_test.yaml").string();
  PlannerNode node(settings, test::reference_scenario(), "/planner", &rec);
  std::ostringstream out, err;
  const planning::PlanResult& r = node.plan(out, err);
  ASSERT_EQ(r.status, planning::PlannerStatus::kSolved) << err.str();
  ASSERT_EQ(rec.tubes.size(), 1U);
  const msg::Tube& t = rec.tubes[0];
  EXPECT_FALSE(msg::validate(t).has_value()) << *msg::validate(t);
  ASSERT_EQ(t.boxes.size(), r.tube.boxes.size());
  for (std::size_t k = 0; k < t.boxes.size(); ++k) {  // bounds copied exactly
    EXPECT_EQ(t.boxes[k].state.x.lower, r.tube.boxes[k].state(0).lower());
    EXPECT_EQ(t.boxes[k].state.theta.upper, r.tube.boxes[k].state(2).upper());
    EXPECT_EQ(t.boxes[k].time.upper, r.tube.boxes[k].time.upper());
    EXPECT_EQ(t.boxes[k].flat.dz2.lower, r.tube.boxes[k].flat(3).lower());
  }
  EXPECT_EQ(t.plan_id, r.tube.plan_id);
  EXPECT_NE(t.plan_id, 0U);
  EXPECT_EQ(t.obstacles.size(), 2U);
  EXPECT_EQ(t.goal.theta.upper, std::numeric_limits<double>::infinity());
  ASSERT_EQ(rec.markers.size(), 2U);  // the scene before planning, then with the tube
  EXPECT_EQ(rec.markers[0].markers.front().action, msg::Marker::kDeleteall);
  EXPECT_EQ(count_ns(rec.markers[0], "obstacles"), 2);
  EXPECT_EQ(count_ns(rec.markers[0], "tube"), 0);
  EXPECT_EQ(count_ns(rec.markers[1], "tube"), 1);
  for (const msg::Marker& m : rec.markers[1].markers) {
    if (m.ns == "tube") {
      EXPECT_EQ(m.points.size(), 8 * t.boxes.size());
    } else if (m.ns == "tube_centres") {
      EXPECT_EQ(m.points.size(), t.boxes.size());
    }
  }
  ASSERT_FALSE(rec.statuses.empty());
  const msg::DiagnosticArray& last = rec.statuses.back();
  EXPECT_EQ(last.status.at(0).level, msg::DiagnosticStatus::kOk);
  EXPECT_EQ(last.status.at(0).name, "/planner");
  EXPECT_EQ(value(last, status_key::kState), "solved");
  EXPECT_EQ(value(last, status_key::kBoxes), std::to_string(t.boxes.size()));
  EXPECT_NE(out.str().find("solved in"), std::string::npos) << out.str();
  const scenario::TubeFile f = scenario::read_tube_file(settings.save_tube);
  EXPECT_EQ(f.tube.boxes.size(), t.boxes.size());
  std::filesystem::remove(settings.save_tube);
}

// Runs the node on `s`, which has no tube: exit one, no tube message, an error status `state`,
// `why` on stderr; returns stdout.
std::string expect_no_tube(const Scenario& s, const std::string& state, const std::string& why) {
  Recorder rec;
  PlannerNode node(PlannerSettings{}, s, "/planner", &rec);
  std::ostringstream out, err;
  const std::atomic<bool> stop{true};
  EXPECT_EQ(node.run(stop, out, err), kExitNoTube);
  EXPECT_TRUE(rec.tubes.empty());
  EXPECT_FALSE(rec.statuses.empty());
  if (rec.statuses.empty()) return out.str();
  EXPECT_EQ(rec.statuses.back().status.at(0).level, msg::DiagnosticStatus::kError);
  EXPECT_EQ(value(rec.statuses.back(), status_key::kState), state);
  EXPECT_NE(err.str().find(why), std::string::npos) << err.str();
  return out.str();
}

TEST(PlannerNode, NoTubeMeansNoTubeMessageAnErrorStatusAndExitOne) {
  Scenario s = test::reference_scenario();
  s.initial = test::state({2.4, 2.6}, {0.9, 1.1}, {1.5, 1.6});
  expect_no_tube(s, "start_in_collision", "no tube: start_in_collision");
}

TEST(PlannerNode, AWalledOffGoalIsReportedUnsolvableWithoutASearch) {
  Scenario s = test::reference_scenario();
  s.obstacles.push_back(test::planar(6.5, 10, 3, 4));  // the walls of unsolvable.yaml
  s.obstacles.push_back(test::planar(3.5, 5.5, 0, 4));
  const std::string out = expect_no_tube(
      s, "unsolvable",
      "no tube: unsolvable: the goal is not connected to the start (proved by a paving of ");
  EXPECT_EQ(out.find("iterations, tree"), std::string::npos) << "searched: " << out;
}

TEST(PlannerNode, SettingsOverrideTheScenario) {
  PlannerSettings settings;
  settings.seed = 7;
  settings.max_iterations = 3;
  Scenario s = test::reference_scenario();
  PlannerNode node(settings, s, "/planner", nullptr);
  EXPECT_EQ(node.scenario().planner.seed, 7U);
  std::ostringstream out, err;
  EXPECT_EQ(node.plan(out, err).status, planning::PlannerStatus::kTimeout);
  EXPECT_NE(err.str().find("3 iterations"), std::string::npos) << err.str();
}

TEST(PlannerSettings, UnknownParameterAndRelativePaths) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vtt_planner_cfg";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "planner.yaml";
  {
    std::ofstream(file) << "/planner:\n  ros__parameters:\n    scenario_file: s/ref.yaml\n"
                           "    qos_file: /abs/qos.yaml\n    exit_after_s: 2.5\n";
  }
  const config::ParameterSet p = config::load_node_parameters({file}, "/planner");
  const PlannerSettings s = planner_settings_from(p);
  EXPECT_EQ(s.scenario_file, (dir / "s/ref.yaml").string());
  EXPECT_EQ(s.qos_file, "/abs/qos.yaml");
  EXPECT_EQ(s.exit_after_s, 2.5);
  {
    std::ofstream(file) << "/planner:\n  ros__parameters:\n    scenario_file: a.yaml\n"
                           "    qos_file: q.yaml\n    max_iteration: 5\n";
  }
  try {
    planner_settings_from(config::load_node_parameters({file}, "/planner"));
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_iteration"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vtt::planner_node
