#include "scenario/tube_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../core/planning/reference_scenario.hpp"
#include "config/config_error.hpp"
#include "core/planning/box_rrt.hpp"

namespace vtt::scenario {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("vtt_tube_file_test_" + name);
}

TEST(TubeFile, RoundTripIsBitIdentical) {
  const Scenario s = test::reference_scenario();
  planning::BoxRrt planner = planning::make_box_rrt(s);
  const planning::PlanResult r = planner.solve(planning::make_termination(s.planner));
  ASSERT_EQ(r.status, planning::PlannerStatus::kSolved);
  const std::filesystem::path path = temp_file("roundtrip.yaml");
  write_tube_file(path, make_tube_file(s, r));
  const TubeFile f = read_tube_file(path);
  EXPECT_EQ(f.scenario_name, "reference");
  EXPECT_TRUE(f.goal == s.goal);
  EXPECT_TRUE(f.initial == s.initial);
  ASSERT_EQ(f.obstacles.size(), s.obstacles.size());
  ASSERT_EQ(f.tube.boxes.size(), r.tube.boxes.size());
  for (std::size_t k = 0; k < f.tube.boxes.size(); ++k) {
    EXPECT_TRUE(f.tube.boxes[k].state == r.tube.boxes[k].state) << k;
    EXPECT_TRUE(f.tube.boxes[k].flat == r.tube.boxes[k].flat) << k;
    EXPECT_TRUE(f.tube.boxes[k].time == r.tube.boxes[k].time) << k;
  }
  ASSERT_EQ(f.edges.size(), r.edges.size());
  for (std::size_t i = 0; i < f.edges.size(); ++i) {
    EXPECT_EQ(f.edges[i].command, r.edges[i].command);
    EXPECT_TRUE(f.edges[i].start_box == r.edges[i].start_box);
    EXPECT_EQ(f.edges[i].nominal_start, r.edges[i].nominal_start);
    EXPECT_EQ(f.edges[i].first_box, r.edges[i].first_box);
    EXPECT_EQ(f.edges[i].chained, r.edges[i].chained);
  }
  std::filesystem::remove(path);
}

TEST(TubeFile, MalformedFileNamesTheLine) {
  const std::filesystem::path path = temp_file("bad.yaml");
  {
    std::ofstream out(path);
    out << "format: vtt_tube\nversion: 1\nscenario: x\nplan_id: 0\n"
        << "workspace: {x: [0, 1], y: [0, 1]}\nobstacles: []\n"
        << "initial: {x: [0, 1], y: [0, 1], theta: [0, 1]}\ngoal: {x: [0, 1], y: [0, 1], theta: "
           "any}\n"
        << "boxes:\n  - {t: [0, 1], x: [0, 1], y: [1, 0], theta: [0, 1], dz1: [0, 1], dz2: [0, "
           "1]}\n"
        << "edges: []\n";
  }
  try {
    read_tube_file(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 10) << e.what();
    EXPECT_NE(std::string(e.what()).find("boxes[0].y"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vtt::scenario
