// A ROS 2 map stack in processes: vtt_map_server publishes Nav2's depot map on /map, the planner
// (map_source: topic, goal_source: topic) takes its obstacles from it and its goals from
// /goal_pose, on every pair of vendors. The test reads the same map file itself (map_io, then
// core/map) and checks what went over the wire: the tube carries exactly the map's boxes, a goal
// in an occupied cell is refused, and the tube to a free goal stays in free space.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../planner/planner_test_support.hpp"
#include "core/map/grid_boxes.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "map_io/map_file.hpp"

namespace vtt {
namespace {

using launch::testing::LauncherProcess;
using launch::testing::TempDir;

const std::string kSource = VTT_SOURCE_DIR;

// A start and a goal in a free corridor of the depot map (x 1..5.75 m, y 1..2 m: every cell free),
// and the bounds and tuning of the reference scenario. Workspace and obstacles are the map's.
constexpr const char* kScenario = R"(name: depot_corridor
workspace: {x: [0, 30], y: [0, 15]}  # replaced by the map's extent
obstacles: []                       # replaced by the map's occupied and unknown cells
initial: {x: [1.4, 1.6], y: [1.4, 1.6], theta: [-0.05, 0.05]}
goal: {x: [5, 5.5], y: [1.25, 1.75], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.1, y: 0.1, theta: 0.15}
planner:
  seed: 1
  max_iterations: 20000
  max_time_s: 60
  edge_duration_s: 1.0
  steps_per_edge: 4
  goal_bias: 0.2
  heading_weight: 0.5
  max_edge_attempts: 3
  progress_every: 500
  mode: tracking_margin
)";

using ::vtt::testing::eventually;
using ::vtt::testing::goal_pose;

// The wire's box holds the file's (the receiver encloses what the float32 resolution may have
// rounded) and is at most `slack` wider on each side.
bool holds_closely(const msg::PlanarBox& a, const PlanarBox& b, double slack) {
  return a.x.lower <= b(0).lower() && b(0).upper() <= a.x.upper && a.y.lower <= b(1).lower() &&
         b(1).upper() <= a.y.upper && b(0).lower() - a.x.lower <= slack &&
         a.x.upper - b(0).upper() <= slack && b(1).lower() - a.y.lower <= slack &&
         a.y.upper - b(1).upper() <= slack;
}

// The workspace is rounded inward: the wire's lies in the file's.
bool inside_closely(const msg::PlanarBox& a, const PlanarBox& b, double slack) {
  return b(0).lower() <= a.x.lower && a.x.upper <= b(0).upper() && b(1).lower() <= a.y.lower &&
         a.y.upper <= b(1).upper() && a.x.lower - b(0).lower() <= slack &&
         b(0).upper() - a.x.upper <= slack && a.y.lower - b(1).lower() <= slack &&
         b(1).upper() - a.y.upper <= slack;
}

struct Vendors {
  const char* map_server;
  const char* planner;
  int domain;
};

class MapPlanner : public ::testing::TestWithParam<Vendors> {};

TEST_P(MapPlanner, PlansAroundTheMapAndRefusesGoalsInOccupiedCells) {
  const Vendors v = GetParam();
  const std::string xml = kSource + "/config/dds/loopback.{vendor}.xml";
  const std::string domain = std::to_string(v.domain);
  TempDir dir;
  const std::string scenario = dir.write("depot_corridor.yaml", kScenario);
  const std::string map_file = kSource + "/config/maps/depot.yaml";
  LauncherProcess map_server(VTT_MAP_SERVER_EXE, {"--map", map_file, "--dds", v.map_server,
                                                  "--domain", domain, "--dds-config", xml});
  ASSERT_TRUE(map_server.wait_for("604 x 307 cells", 30)) << map_server.err();
  LauncherProcess planner(VTT_PLANNER_EXE, {"--scenario", scenario, "--dds", v.planner, "--domain",
                                            domain, "--dds-config", xml, "--ros-args", "-p",
                                            "goal_source:=topic", "-p", "map_source:=topic"});
  ASSERT_TRUE(planner.wait_for("obstacle boxes", 30)) << planner.out() << planner.err();

  // What the map is, read here independently of the processes.
  const map::MapBoxes expected = map::map_boxes(map_io::load_map(map_file).grid);
  dds::ParticipantOptions options;
  options.vendor = dds::parse_vendor(v.planner);
  options.domain_id = v.domain;
  options.node_name = "map_planner_test";
  options.config_file = xml;
  dds::Participant participant(options);
  const dds::QosProfiles qos = dds::load_qos_profiles(kSource + "/config/qos/vtt.yaml");
  std::mutex m;
  std::vector<msg::Tube> tubes;
  std::vector<msg::OccupancyGrid> maps;
  auto tube_reader = participant.create_reader<msg::Tube>(
      "/vtt/tube", qos.at("tube"), [&](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard<std::mutex> lock(m);
        tubes.push_back(t);
      });
  auto map_reader = participant.create_reader<msg::OccupancyGrid>(
      "/map", qos.at("map"), [&](const msg::OccupancyGrid& g, const dds::SampleInfo&) {
        const std::lock_guard<std::mutex> lock(m);
        maps.push_back(g);
      });
  auto goals = participant.create_writer<msg::PoseStamped>("/goal_pose", qos.at("goal"));
  ASSERT_TRUE(eventually([&] { return goals.matched_count() > 0; }, 20));
  ASSERT_TRUE(eventually(
      [&] {
        const std::lock_guard<std::mutex> lock(m);
        return !maps.empty();
      },
      20))
      << "no /map for a late joiner (transient local)";
  {
    const std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(maps[0].info.width, 604U);
    EXPECT_EQ(maps[0].info.height, 307U);
    EXPECT_FLOAT_EQ(maps[0].info.resolution, 0.05F);
    EXPECT_EQ(std::ranges::count(maps[0].data, std::int8_t{100}), 5947);
  }

  goals.write(goal_pose(7.725, 0.525));  // the centre of a 3 x 3 block of occupied cells
  EXPECT_TRUE(planner.wait_for("goal refused: goal (7.725, 0.525) is inside obstacle", 20))
      << planner.err();
  goals.write(goal_pose(5.25, 1.5));
  ASSERT_TRUE(eventually(
      [&] {
        const std::lock_guard<std::mutex> lock(m);
        return !tubes.empty();
      },
      90))
      << planner.out() << planner.err();
  const std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(tubes.size(), 1U) << "the refused goal published a tube";
  const msg::Tube& t = tubes[0];
  // Map -> boxes on the wire: the tube carries the boxes the map file gives, each holding the
  // file's cells (float32 resolution on /map: the receiver's enclosure is a few ulps wider, here
  // at most 10 um over the 30 m map).
  ASSERT_EQ(t.obstacles.size(), expected.obstacles.size());
  for (std::size_t k = 0; k < t.obstacles.size(); ++k) {
    const msg::PlanarBox& a = t.obstacles[k];
    const PlanarBox& b = expected.obstacles[k];
    EXPECT_TRUE(holds_closely(a, b, 1e-5))
        << std::setprecision(17) << "obstacle " << k << ": wire x [" << a.x.lower << ", "
        << a.x.upper << "] y [" << a.y.lower << ", " << a.y.upper << "], file x [" << b(0).lower()
        << ", " << b(0).upper() << "] y [" << b(1).lower() << ", " << b(1).upper() << "]";
  }
  EXPECT_TRUE(inside_closely(t.workspace, expected.workspace, 1e-5));
  // Every tube box in the map and clear of every occupied or unknown cell (closed boxes).
  for (std::size_t k = 0; k < t.boxes.size(); ++k) {
    const msg::StateBox& s = t.boxes[k].state;
    EXPECT_GE(s.x.lower, expected.workspace(0).lower()) << k;
    EXPECT_LE(s.x.upper, expected.workspace(0).upper()) << k;
    EXPECT_GE(s.y.lower, expected.workspace(1).lower()) << k;
    EXPECT_LE(s.y.upper, expected.workspace(1).upper()) << k;
    for (const PlanarBox& o : expected.obstacles) {
      const bool meets = s.x.lower <= o(0).upper() && o(0).lower() <= s.x.upper &&
                         s.y.lower <= o(1).upper() && o(1).lower() <= s.y.upper;
      ASSERT_FALSE(meets) << "tube box " << k << " meets an obstacle";
    }
  }
  EXPECT_GE(t.goal.x.lower, 5.25 - 0.5 - 1e-9);
  EXPECT_LE(t.goal.x.upper, 5.25 + 0.5 + 1e-9);
  planner.signal(SIGINT);
  map_server.signal(SIGINT);
  EXPECT_EQ(planner.wait(30), 0) << planner.err();
  EXPECT_EQ(map_server.wait(30), 0) << map_server.err();
}

INSTANTIATE_TEST_SUITE_P(Vendors, MapPlanner,
                         ::testing::Values(Vendors{"cyclonedds", "cyclonedds", 93},
                                           Vendors{"fastdds", "fastdds", 94},
                                           Vendors{"fastdds", "cyclonedds", 95}),
                         [](const auto& p) {
                           return std::string(p.param.map_server) + "_to_" + p.param.planner;
                         });

}  // namespace
}  // namespace vtt
