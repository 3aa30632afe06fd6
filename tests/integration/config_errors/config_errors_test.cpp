// Every executable that reads configuration, given bad files written to a temporary folder:
// it must exit non-zero by itself (not by a signal, not by the test's timeout), and its stderr
// must name the file and line and say what is wrong (the key or the value). Table-driven: each
// bad scenario goes to every executable that reads scenarios, each bad parameter file to every
// node, and so on. Errors without a line are accepted only where the file has none to give (a
// missing file).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../plant/domain_lease.hpp"

namespace {

using vtt::launch::testing::LauncherProcess;
using vtt::launch::testing::TempDir;

const std::string kSource = VTT_SOURCE_DIR;

/// One executable run: a label for messages, the program (empty: not built in this tree), args.
struct Invocation {
  std::string label;
  std::string exe;
  std::vector<std::string> args;
};

/// What stderr must contain: `where` is "file:line:" (or "file" alone when there is no line),
/// `what` names the key or value.
struct Expect {
  std::string where;
  std::string what;
};

/// The reference scenario with short numbers; each bad case replaces one line (1-based).
const std::vector<std::string> kScenario = {
    "name: reference",                                               // 1
    "workspace: {x: [0, 10], y: [0, 10]}",                           // 2
    "obstacles:",                                                    // 3
    "  - {x: [2.5, 3.5], y: [0, 6]}",                                // 4
    "  - {x: [5.5, 6.5], y: [4, 10]}",                               // 5
    "initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.52, 1.62]}",  // 6
    "goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}",                // 7
    "controls: {v: [0.2, 1.0], u: [-1, 1]}",                         // 8
    "disturbance: {speed_relative: 0.02, turn_rate: 0.02}",          // 9
    "sensor: {x: 0.02, y: 0.02, theta: 0.01}",                       // 10
    "tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}",              // 11
};

std::string with_line(const std::vector<std::string>& lines, std::size_t line,
                      const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i + 1 == line ? text : lines[i]) + '\n';
  return out;
}

void check_outcome(const Invocation& run, const Expect& expect, LauncherProcess& process) {
  const int status = process.wait(90);
  const std::string& err = process.err();
  const std::string context = run.label + " (expecting \"" + expect.where + "\" and \"" +
                              expect.what + "\")\nstderr:\n" + err;
  EXPECT_NE(status, -1) << "did not exit within 90 s: " << context;
  EXPECT_NE(status, 0) << "accepted the bad input: " << context;
  EXPECT_LT(status, 128) << "killed by signal " << status - 128 << ": " << context;
  EXPECT_NE(err.find(expect.where), std::string::npos) << "no location: " << context;
  EXPECT_NE(err.find(expect.what), std::string::npos) << "no key or value: " << context;
  if (std::getenv("VTT_SHOW_ERRORS") != nullptr) {  // NOLINT(concurrency-mt-unsafe)
    std::printf("%s -> %d: %s", run.label.c_str(), status, err.c_str());
  }
  for (const char* crash : {"terminate called", "uncaught", "Sanitizer",
                            "runtime error:", "Segmentation", "Aborted", "core dumped"}) {
    EXPECT_EQ(err.find(crash), std::string::npos) << "crashed: " << context;
  }
}

/// The runs of one test, started a few at a time (each is mostly process start-up).
class Rejections {
 public:
  void expect(const Invocation& run, const Expect& expect) {
    if (!run.exe.empty()) pending_.emplace_back(run, expect);  // empty: not built here
  }
  ~Rejections() {
    constexpr std::size_t kAtOnce = 4;
    for (std::size_t first = 0; first < pending_.size(); first += kAtOnce) {
      std::vector<std::unique_ptr<LauncherProcess>> running;
      const std::size_t end = std::min(pending_.size(), first + kAtOnce);
      for (std::size_t i = first; i < end; ++i) {
        running.push_back(
            std::make_unique<LauncherProcess>(pending_[i].first.exe, pending_[i].first.args));
      }
      for (std::size_t i = first; i < end; ++i) {
        check_outcome(pending_[i].first, pending_[i].second, *running[i - first]);
      }
    }
  }
  Rejections() = default;
  Rejections(const Rejections&) = delete;
  Rejections& operator=(const Rejections&) = delete;

 private:
  std::vector<std::pair<Invocation, Expect>> pending_;
};

class ConfigErrors : public ::testing::Test {
 protected:
  TempDir dir_;
  vtt::testing::DomainLease lease_{110, 10};
  std::string domain_ = std::to_string(lease_.domain());

  std::string params(const char* node) const { return kSource + "/config/" + node + ".yaml"; }

  /// Every executable that reads a scenario file, reading `file`.
  std::vector<Invocation> scenario_readers(const std::string& file) const {
    return {
        {"vtt_planner",
         VTT_PLANNER_EXE,
         {"--dry-run", "--scenario", file, "--ros-args", "--params-file", params("planner")}},
        {"vtt_tracker",
         VTT_TRACKER_EXE,
         {"--domain", domain_, "--scenario", file, "--ros-args", "--params-file",
          params("tracker")}},
        {"vtt_plant",
         VTT_PLANT_EXE,
         {"--domain", domain_, "--scenario", file, "--ros-args", "--params-file", params("plant")}},
        {"vtt_bench_planner", VTT_BENCH_PLANNER_EXE, {"--scenario", file, "--seeds", "1"}},
        {"vtt_bench_tracker", VTT_BENCH_TRACKER_EXE, {"--scenario", file}},
    };
  }

  /// The node `node` reading the parameter file `file` (and nothing else that could fail).
  Invocation node_with(const std::string& node, const std::string& file) const {
    const std::string exe = node == "planner"   ? VTT_PLANNER_EXE
                            : node == "tracker" ? VTT_TRACKER_EXE
                                                : VTT_PLANT_EXE;
    std::vector<std::string> args = {"--domain", domain_};
    if (node == "planner") args.emplace_back("--dry-run");
    args.insert(args.end(), {"--ros-args", "--params-file", file});
    return {"vtt_" + node, exe, args};
  }
};

TEST_F(ConfigErrors, EveryScenarioReaderRejectsABadScenarioAtItsLine) {
  Rejections rejections;  // runs them all, and checks, when the test body ends
  struct Case {
    const char* name;
    std::size_t line;
    std::string text;
    int expect_line;
    const char* what;
  };
  const std::vector<Case> cases = {
      {"malformed", 2, "workspace: {x: [0, 10], y: [0, 10]", 3, "malformed YAML"},
      {"missing_key", 8, "# no controls", 1, "missing required key \"controls\""},
      {"wrong_type", 1, "name: [1, 2]", 1, "name: expected a string"},
      {"unknown_key", 10, "sensors: {x: 0.02, y: 0.02, theta: 0.01}", 10,
       "unknown key \"sensors\""},
      {"empty_start", 6, "initial: {x: [1.1, 0.9], y: [0.9, 1.1], theta: [1.52, 1.62]}", 6,
       "initial.x: inverted interval"},
      {"inverted_goal", 7, "goal: {x: [8, 9.5], y: [2.5, 0.5], theta: any}", 7,
       "goal.y: inverted interval"},
      {"start_in_obstacle", 6, "initial: {x: [2.9, 3.1], y: [0.9, 1.1], theta: [1.52, 1.62]}", 6,
       "inside obstacles[0]"},
      {"goal_outside", 7, "goal: {x: [18, 19.5], y: [0.5, 2.5], theta: any}", 7,
       "has no point in the workspace"},
      {"negative_disturbance", 9, "disturbance: {speed_relative: 0.02, turn_rate: -0.02}", 9,
       "disturbance.turn_rate"},
      {"nan", 8, "controls: {v: [0.2, .nan], u: [-1, 1]}", 8, "NaN"},
      {"zero_speed", 8, "controls: {v: [0, 1.0], u: [-1, 1]}", 8, "controls.v"},
      {"margin_below_sensor", 11, "tracking_margin: {x: 0.01, y: 0.25, theta: 0.15}", 11,
       "exceed the sensor"},
      {"text_for_number", 9, "disturbance: {speed_relative: abc, turn_rate: 0.02}", 9,
       "disturbance.speed_relative"},
  };
  for (const Case& c : cases) {
    const std::string name = std::string(c.name) + ".yaml";
    const std::string file = dir_.write(name, with_line(kScenario, c.line, c.text));
    for (const Invocation& run : scenario_readers(file)) {
      rejections.expect(run, {name + ":" + std::to_string(c.expect_line) + ":", c.what});
    }
  }
  for (const Invocation& run : scenario_readers(dir_.file("no_such.yaml"))) {
    rejections.expect(run, {"no_such.yaml", "no such file"});
  }
}

TEST_F(ConfigErrors, EveryNodeRejectsABadParameterFileAtItsLine) {
  Rejections rejections;  // runs them all, and checks, when the test body ends
  const std::string scenario = kSource + "/config/scenarios/reference.yaml";
  const std::string qos = kSource + "/config/qos/vtt.yaml";
  struct Case {
    const char* node;
    const char* name;
    std::string line5;  // the line after scenario_file and qos_file
    int expect_line;
    const char* what;
  };
  std::vector<Case> cases;
  for (const char* node : {"planner", "tracker", "plant"}) {
    cases.push_back({node, "negative_period", "    status_period_s: -1.0", 5, "status_period_s"});
    cases.push_back({node, "unknown", "    frame_idd: map", 5, "unknown parameter \"frame_idd\""});
    cases.push_back({node, "wrong_type", "    frame_id: [1, 2]", 5, "frame_id"});
    cases.push_back({node, "malformed", "    frame_id: [map", 6, "malformed YAML"});
    cases.push_back({node, "quoted_number", "    status_period_s: \"0.2\"", 5, "status_period_s"});
  }
  cases.push_back({"planner", "zero_iterations", "    max_iterations: 0", 5, "max_iterations"});
  cases.push_back({"tracker", "huge_order", "    taylor_order: 500000", 5, "taylor_order"});
  cases.push_back({"tracker", "short_horizon", "    horizon_s: 0.001", 5, "horizon_s"});
  cases.push_back({"tracker", "gain", "    k1: -4.0", 5, "k1"});
  cases.push_back(
      {"tracker", "lookahead", "    max_lookahead_boxes: -12", 5, "max_lookahead_boxes"});
  // The shared timing, each node's side: deadlines not shorter than the pose period.
  cases.push_back({"tracker", "pose_deadline", "    pose_deadline_s: 0.01", 5, "pose_deadline_s"});
  cases.push_back(
      {"tracker", "control_period", "    control_period_s: 0.01", 5, "control_period_s"});
  cases.push_back(
      {"plant", "command_deadline", "    command_deadline_s: 0.01", 5, "command_deadline_s"});
  cases.push_back({"plant", "switch_period", "    disturbance_switch_period_s: 1e-300", 5,
                   "disturbance_switch_period_s"});
  cases.push_back(
      {"plant", "huge_horizon", "    max_command_horizon_s: 1e300", 5, "max_command_horizon_s"});
  cases.push_back(
      {"plant", "start_outside", "    initial_state: [5.0, 5.0, 0.0]", 5, "initial_state"});
  cases.push_back({"plant", "mode", "    disturbance_mode: gaussian", 5, "disturbance_mode"});
  for (const Case& c : cases) {
    const std::string name = std::string(c.node) + "_" + c.name + ".yaml";
    const std::vector<std::string> lines = {"/" + std::string(c.node) + ":",
                                            "  ros__parameters:", "    scenario_file: " + scenario,
                                            "    qos_file: " + qos, c.line5};
    const std::string file = dir_.write(name, with_line(lines, 0, ""));
    rejections.expect(node_with(c.node, file),
                      {name + ":" + std::to_string(c.expect_line) + ":", c.what});
  }
  // A missing required parameter is reported at the node's block.
  for (const char* node : {"planner", "tracker", "plant"}) {
    const std::string name = std::string(node) + "_missing.yaml";
    const std::string file = dir_.write(
        name, "/" + std::string(node) + ":\n  ros__parameters:\n    qos_file: " + qos + "\n");
    rejections.expect(node_with(node, file), {name + ":3:", "scenario_file"});
  }
}

TEST_F(ConfigErrors, QosLaunchAndTubeFilesAreRejectedAtTheirLine) {
  Rejections rejections;  // runs them all, and checks, when the test body ends
  const std::string scenario = kSource + "/config/scenarios/reference.yaml";
  const std::string qos = dir_.write(
      "qos.yaml", "profiles:\n  default: {reliability: reliable}\n  tube: {reliability: often}\n");
  const Expect bad_qos{"qos.yaml:3:", "often"};
  for (const char* node : {"planner", "tracker", "plant"}) {
    const std::string name = std::string(node) + "_qos.yaml";
    const std::string file = dir_.write(
        name, "/" + std::string(node) + ":\n  ros__parameters:\n    scenario_file: " + scenario +
                  "\n    qos_file: " + qos + "\n");
    Invocation run = node_with(node, file);
    if (std::string(node) == "planner") run.args.erase(run.args.begin() + 2);  // not --dry-run
    rejections.expect(run, bad_qos);
  }
  rejections.expect({"dds_probe",
                     VTT_DDS_PROBE_EXE,
                     {"--role", "reader", "--type", "Tube", "--domain", domain_, "--qos-file", qos,
                      "--profile", "tube", "--timeout-s", "5"}},
                    bad_qos);
  rejections.expect({"vtt_figure5 --live",
                     VTT_FIGURE5_EXE,
                     {"--live", "--domain", domain_, "--qos", qos, "--timeout", "5", "--out",
                      dir_.file("figure")}},
                    bad_qos);

  const std::string tube =
      dir_.write("tube.yaml",
                 "format: vtt_tube\nversion: 1\nscenario: x\nplan_id: 0\n"
                 "workspace: {x: [0, 10], y: [0, 10]}\nobstacles: []\n"
                 "initial: {x: [1, 2], y: [1, 2], theta: [0, 1]}\n"
                 "goal: {x: [8, 9], y: [8, 9], theta: any}\nboxes: []\nedges: []\n");
  rejections.expect(
      {"vtt_figure5 --tube", VTT_FIGURE5_EXE, {"--tube", tube, "--out", dir_.file("figure")}},
      {"tube.yaml:9:", "at least one box"});

  struct LaunchCase {
    const char* name;
    const char* text;
    const char* where;
    const char* what;
  };
  const std::vector<LaunchCase> launches = {
      {"malformed", "launch:\n  - node: {exec: vtt_planner, name: planner\n", ":3:", "map"},
      {"unknown", "launch:\n  - node: {exec: vtt_planner, nmae: planner}\n", ":2:", "nmae"},
      {"wrong_type", "launch:\n  - node: {exec: [vtt_planner], name: planner}\n", ":2:", "exec"},
      {"unknown_action", "launch:\n  - nodes: {exec: vtt_planner}\n", ":2:", "nodes"},
  };
  for (const LaunchCase& c : launches) {
    const std::string name = std::string("launch_") + c.name + ".yaml";
    const std::string file = dir_.write(name, c.text);
    const Expect expect{name + c.where, c.what};
    rejections.expect({"vtt_launch", VTT_LAUNCH_EXE, {file}}, expect);
    rejections.expect(
        {"vtt_demo",
         VTT_DEMO_EXE,
         {"--launch", file, "--domain", domain_, "--timeout", "20", "--out", dir_.file("demo")}},
        expect);
  }
}

TEST_F(ConfigErrors, DataFilesThatAreNotWhatTheySayAreRejected) {
  Rejections rejections;  // runs them all, and checks, when the test body ends
  // vtt_bag plays MCAP files: a file that is not one is named with the problem.
  const std::string bag = dir_.write("garbage.mcap", "this is not an MCAP file\n");
  rejections.expect({"vtt_bag play", VTT_BAG_EXE, {"play", bag, "--domain", domain_}},
                    {"garbage.mcap", "MCAP"});
}

}  // namespace
