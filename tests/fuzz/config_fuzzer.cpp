// libFuzzer target: YAML text -> the vtt::config loader -> every reader of configuration:
// scenario, tube file, ROS 2 parameter file -> planner/tracker/plant settings (and the plant's
// controller settings), QoS profiles, launch file.
//
// What must hold for every input: each reader either returns or throws vtt::config::ConfigError
// (launch files: vtt::launch::LaunchError) whose message starts with the file name and a line.
// Anything else (another exception, a crash, a sanitizer report, a hang) is a bug: the mains
// would print "error: ..." without file:line, or die. Every reader gets every input, so a seed
// of one kind (a scenario) mutated into another (a parameter file) still explores something.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "config/parameter_file.hpp"
#include "config/yaml_loader.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "launch/launch_error.hpp"
#include "launch/launch_parser.hpp"
#include "planner/planner_settings.hpp"
#include "plant/plant_settings.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/tube_file.hpp"
#include "tracker/node_settings.hpp"

namespace {

constexpr std::string_view kFile = "fuzz.yaml";

[[noreturn]] void violated(const char* reader, const std::string& what) {
  std::fprintf(stderr, "config_fuzzer: %s: %s\n", reader, what.c_str());
  std::abort();
}

/// An error message must say where: "fuzz.yaml:<line>" (the whole document may fail at line 0,
/// e.g. "document too large", which still names the file).
void check_message(const char* reader, const std::string& message) {
  if (message.rfind(kFile, 0) != 0) violated(reader, "error without the file name: " + message);
}

void run(const char* reader, const std::function<void()>& body) {
  try {
    body();
  } catch (const vtt::config::ConfigError& e) {
    check_message(reader, e.what());
  } catch (const vtt::launch::LaunchError& e) {
    check_message(reader, e.what());
  } catch (const std::exception& e) {
    violated(reader, std::string("escaped as a ") + typeid(e).name() + ": " + e.what());
  }
}

const vtt::Scenario& reference_scenario() {
  static const vtt::Scenario scenario = vtt::scenario::scenario_from(vtt::config::parse_yaml_text(
      R"(name: reference
workspace: {x: [0, 10], y: [0, 10]}
obstacles: [{x: [2.5, 3.5], y: [0, 6]}]
initial: {x: [0.9, 1.1], y: [0.9, 1.1], theta: [1.52, 1.62]}
goal: {x: [8, 9.5], y: [0.5, 2.5], theta: any}
controls: {v: [0.2, 1.0], u: [-1, 1]}
disturbance: {speed_relative: 0.02, turn_rate: 0.02}
sensor: {x: 0.02, y: 0.02, theta: 0.01}
tracking_margin: {x: 0.25, y: 0.25, theta: 0.15}
)",
      "reference"));
  return scenario;
}

vtt::config::ParameterSet parameters_for(const std::vector<vtt::config::ParameterBlock>& blocks,
                                         const char* node) {
  vtt::config::ParameterSet set(node, std::string(kFile));
  vtt::config::merge_blocks(blocks, node, set);
  return set;
}

void read_parameters(const vtt::config::ConfigNode& root) {
  const std::vector<vtt::config::ParameterBlock> blocks = vtt::config::read_parameter_blocks(root);
  run("planner settings",
      [&] { (void)vtt::planner_node::planner_settings_from(parameters_for(blocks, "/planner")); });
  run("tracker settings",
      [&] { (void)vtt::tracker_node::node_settings_from(parameters_for(blocks, "/tracker")); });
  run("plant settings", [&] {
    const auto plant = vtt::plant_node::plant_settings_from(parameters_for(blocks, "/plant"));
    (void)vtt::plant_node::controller_settings(reference_scenario(), plant);
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<vtt::config::ConfigNode> root;
  run("yaml", [&] { root = vtt::config::parse_yaml_text(text, std::string(kFile)); });
  if (root) {
    run("scenario", [&] { (void)vtt::scenario::scenario_from(*root); });
    run("tube file", [&] { (void)vtt::scenario::tube_file_from(*root); });
    run("parameter file", [&] { read_parameters(*root); });
  }
  run("qos profiles", [&] { (void)vtt::dds::parse_qos_profiles(text, std::string(kFile)); });
  run("launch file", [&] {
    vtt::launch::ParseOptions options;
    options.env = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
    options.packages["vtt"] = "/vtt";
    (void)vtt::launch::LaunchParser(std::string(kFile), options).parse_text(text);
  });
  return 0;
}
