// The demo's referee: tube containment of true states (with heading wrap), and the summary of
// a synthetic run record (a sample outside the tube must fail the run; counters from the
// statuses; the JSON keys).
#include "demo_monitor/run_summary.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "demo_monitor/tube_containment.hpp"
#include "node/plant_interface.hpp"

namespace vtt::demo {
namespace {

msg::Tube two_box_tube() {
  msg::Tube t;
  t.workspace = {{0, 10}, {0, 10}};
  t.goal = {{8, 9}, {8, 9}, {-1e300, 1e300}};
  msg::TubeBox a;
  a.time = {0, 1};
  a.state = {{0, 2}, {0, 1}, {-0.5, 0.5}};
  msg::TubeBox b;
  b.time = {1, 2};
  b.state = {{1.5, 4}, {0, 1}, {-0.5, 0.5}};
  t.boxes = {a, b};
  return t;
}

TEST(TubeContainment, LocatesTheLastBoxHoldingAPointAndItsMargin) {
  TubeContainment tube(two_box_tube());
  const Containment first = tube.locate(0.5, 0.5, 0.0);
  ASSERT_TRUE(first.box.has_value());
  EXPECT_EQ(*first.box, 0u);
  EXPECT_DOUBLE_EQ(first.margin_m, 0.5);
  const Containment overlap = tube.locate(1.8, 0.5, 0.0);
  ASSERT_TRUE(overlap.box.has_value());
  EXPECT_EQ(*overlap.box, 1u);                // the furthest box along the tube
  EXPECT_NEAR(overlap.margin_m, 0.3, 1e-12);  // box 1's margin, the better of the two
  EXPECT_FALSE(tube.locate(5.0, 0.5, 0.0).box.has_value());
  EXPECT_FALSE(tube.locate(1.0, 0.5, 0.6).box.has_value());  // heading outside
  EXPECT_FALSE(tube.locate(1.0, 1.0001, 0.0).box.has_value());
  EXPECT_TRUE(tube.locate(1.0, 1.0, 0.0).box.has_value());  // closed boxes
}

TEST(TubeContainment, ComparesHeadingsModuloAFullTurn) {
  TubeContainment tube(two_box_tube());
  EXPECT_TRUE(tube.locate(1.0, 0.5, 0.2 + 2 * std::numbers::pi).box.has_value());
  EXPECT_TRUE(tube.locate(1.0, 0.5, 0.2 - 4 * std::numbers::pi).box.has_value());
  EXPECT_FALSE(tube.locate(1.0, 0.5, 0.2 + std::numbers::pi).box.has_value());
}

TEST(DistanceToGoal, IsZeroInsideAndEuclideanOutside) {
  const msg::StateBox goal{{8, 9}, {8, 9}, {0, 0}};
  EXPECT_EQ(distance_to_goal(goal, 8.5, 8.5), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_goal(goal, 5, 4), 5.0);
}

RunRecord record_with(std::vector<TruthSample> truth) {
  RunRecord r;
  r.tube = two_box_tube();
  r.tubes_received = 1;
  r.truth = std::move(truth);
  msg::DiagnosticStatus plant;
  plant.name = "/plant";
  namespace k = plant_node::status_key;
  plant.values = {{std::string(k::kGoalReached), "true"},
                  {std::string(k::kAccepted), "40"},
                  {std::string(k::kRefused), "2"},
                  {"refused.late", "2"},
                  {std::string(k::kDeadlineMisses), "0"}};
  r.status["/plant"] = plant;
  r.first_motion_ns = r.truth.size() > 1 ? r.truth[1].stamp_ns : 0;
  r.last_truth_ns = r.truth.empty() ? 0 : r.truth.back().stamp_ns;
  return r;
}

TEST(Summarize, PassesARunInsideTheTubeThatReachedTheGoal) {
  const RunSummary s = summarize(
      record_with({{0, 0.5, 0.5, 0}, {10'000'000, 1.0, 0.5, 0.1}, {20'000'000, 3.0, 0.5, 0.1}}));
  EXPECT_TRUE(s.goal_reached);
  EXPECT_TRUE(s.always_inside_tube);
  EXPECT_TRUE(s.success());
  EXPECT_EQ(s.truth_samples, 3u);
  EXPECT_EQ(s.commands_accepted, 40u);
  EXPECT_EQ(s.commands_refused, 2u);
  EXPECT_NEAR(s.duration_s, 0.01, 1e-12);
  EXPECT_NEAR(s.max_truth_gap_s, 0.01, 1e-12);
  const std::string json = to_json(s);
  for (const char* key : {"\"goal_reached\": true", "\"always_inside_tube\": true",
                          "\"commands_refused\": 2", "\"late\": 2", "\"deadline_misses\": 0",
                          "\"fallbacks_per_level\": {}", "\"duration_s\": 0.01"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
}

TEST(Summarize, AViolatedAssumptionIsNeverASuccess) {
  // A run that reached the goal inside the tube proves nothing when the plant simulated beyond
  // the declared bounds, or when the tracker saw the declared model broken.
  const std::vector<TruthSample> inside = {
      {0, 0.5, 0.5, 0}, {10'000'000, 1.0, 0.5, 0.1}, {20'000'000, 3.0, 0.5, 0.1}};
  namespace k = plant_node::status_key;
  for (const char* scale : {"1", "1.5", "25"}) {
    RunRecord r = record_with(inside);
    r.status["/plant"].values.push_back({std::string(k::kAppliedDisturbanceScale), scale});
    const RunSummary s = summarize(r);
    const bool beyond = std::string(scale) != "1";
    EXPECT_EQ(s.assumption_violated(), beyond) << scale;
    EXPECT_EQ(s.success(), !beyond) << scale;
    EXPECT_EQ(to_text(s).find("ASSUMPTION VIOLATED") != std::string::npos, beyond) << to_text(s);
    EXPECT_NE(to_json(s).find(beyond ? "\"assumption_violated\": true"
                                     : "\"assumption_violated\": false"),
              std::string::npos);
  }
  RunRecord r = record_with(inside);
  msg::DiagnosticStatus tracker;
  tracker.name = "/tracker";
  tracker.values = {{"model_violations", "1"}};
  r.status["/tracker"] = tracker;
  const RunSummary s = summarize(r);
  EXPECT_EQ(s.model_violations, 1u);
  EXPECT_TRUE(s.assumption_violated());
  EXPECT_FALSE(s.success());
  EXPECT_NE(to_text(s).find("1 model violation(s) seen by the tracker"), std::string::npos)
      << to_text(s);
}

TEST(Summarize, FailsARunWithOneSampleOutsideTheTube) {
  const RunSummary s = summarize(
      record_with({{0, 0.5, 0.5, 0}, {10'000'000, 4.5, 0.5, 0}, {20'000'000, 3.0, 0.5, 0}}));
  EXPECT_FALSE(s.always_inside_tube);
  EXPECT_FALSE(s.success());
  EXPECT_EQ(s.truth_outside, 1u);
  ASSERT_TRUE(s.first_outside_s.has_value());
  EXPECT_NEAR(*s.first_outside_s, 0.01, 1e-12);
}

TEST(Summarize, FailsWithoutTubeOrSamplesOrGoal) {
  RunRecord no_tube = record_with({{0, 0.5, 0.5, 0}});
  no_tube.tube.reset();
  EXPECT_FALSE(summarize(no_tube).success());
  EXPECT_FALSE(summarize(record_with({})).success());
  RunRecord no_goal = record_with({{0, 0.5, 0.5, 0}});
  no_goal.status["/plant"].values[0].value = "false";
  EXPECT_FALSE(summarize(no_goal).success());
  RunSummary unclean = summarize(
      record_with({{0, 0.5, 0.5, 0}, {10'000'000, 1.0, 0.5, 0.1}, {20'000'000, 3.0, 0.5, 0.1}}));
  ASSERT_TRUE(unclean.success());
  unclean.launcher_exit = 1;
  EXPECT_FALSE(unclean.success());
}

TEST(Summarize, ARunThatNeverMovedIsNotStartedWithoutSentinelFigures) {
  // A plant reporting standstill poses but no tube: no verdict on the tube, no margin.
  RunRecord no_tube = record_with({{0, 0.5, 0.5, 0}, {10'000'000, 0.5, 0.5, 0}});
  no_tube.tube.reset();
  no_tube.tubes_received = 0;
  no_tube.first_motion_ns = 0;
  const RunSummary s = summarize(no_tube);
  EXPECT_FALSE(s.started);
  EXPECT_FALSE(s.success());
  EXPECT_FALSE(s.min_margin_m.has_value());
  const std::string text = to_text(s);
  EXPECT_NE(text.find("FAILURE: not started: no tube was received"), std::string::npos) << text;
  EXPECT_EQ(text.find("margin"), std::string::npos) << text;
  EXPECT_EQ(text.find("-1"), std::string::npos) << text;
  EXPECT_NE(to_json(s).find("\"min_margin_m\": null"), std::string::npos) << to_json(s);
  EXPECT_NE(to_json(s).find("\"started\": false"), std::string::npos) << to_json(s);
}

TEST(Summarize, AFailedNodeFailsTheRunAndIsNamedWithItsLastLine) {
  RunSummary s = summarize(
      record_with({{0, 0.5, 0.5, 0}, {10'000'000, 1.0, 0.5, 0.1}, {20'000'000, 3.0, 0.5, 0.1}}));
  ASSERT_TRUE(s.success());
  s.node_failures.push_back({"tracker", "exit code 2", "vtt_tracker: tracker.yaml:3:5: typo"});
  EXPECT_FALSE(s.success());
  EXPECT_NE(to_text(s).find("NODE FAILED: tracker (exit code 2): vtt_tracker: tracker.yaml:3:5"),
            std::string::npos)
      << to_text(s);
  EXPECT_NE(to_json(s).find("\"node_failures\": [{\"node\": \"tracker\", \"how\": \"exit code 2\""),
            std::string::npos)
      << to_json(s);
}

TEST(Summarize, ListsEachNodesVendorFromItsStatus) {
  RunRecord r =
      record_with({{0, 0.5, 0.5, 0}, {10'000'000, 1.0, 0.5, 0.1}, {20'000'000, 3.0, 0.5, 0.1}});
  r.status["/plant"].values.push_back({"dds", "fastdds"});
  msg::DiagnosticStatus tracker;
  tracker.name = "/tracker";
  tracker.values = {{"dds", "cyclonedds"}};
  r.status["/tracker"] = tracker;
  const RunSummary s = summarize(r);
  EXPECT_EQ(s.vendors, (std::vector<std::pair<std::string, std::string>>{{"tracker", "cyclonedds"},
                                                                         {"plant", "fastdds"}}));
  EXPECT_NE(to_json(s).find("\"vendors\": {\"tracker\": \"cyclonedds\", \"plant\": \"fastdds\"}"),
            std::string::npos)
      << to_json(s);
}

}  // namespace
}  // namespace vtt::demo
