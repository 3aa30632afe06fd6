#include "launch/timing_check.hpp"

#include <exception>
#include <map>
#include <optional>
#include <string>

#include "config/node_identity.hpp"
#include "config/node_parameters.hpp"
#include "config/ros_arguments.hpp"
#include "config/shared_timing.hpp"
#include "launch/launch_error.hpp"

namespace vtt::launch {

namespace {

struct LoadedNode {
  std::string ros_namespace;
  config::ParameterSet parameters;
};

/// The node's identity and parameters as the node itself will load them from its argv.
std::optional<LoadedNode> load(const NodeSpec& spec) {
  if (spec.desc.name.empty()) return std::nullopt;
  try {
    const config::RosArguments args = config::parse_ros_arguments(spec.cmd.argv);
    const config::NodeIdentity identity(spec.desc.name, "/", args);
    return LoadedNode{identity.name_space(), config::load_node_parameters(args, identity)};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

void check_shared_timing(const std::vector<NodeSpec>& specs) {
  std::map<std::string, LoadedNode> trackers;
  std::map<std::string, LoadedNode> plants;
  for (const NodeSpec& spec : specs) {
    if (spec.desc.name != "tracker" && spec.desc.name != "plant") continue;
    std::optional<LoadedNode> node = load(spec);
    if (!node) continue;
    auto& by_namespace = spec.desc.name == "tracker" ? trackers : plants;
    by_namespace.emplace(node->ros_namespace, std::move(*node));
  }
  std::string problems;
  for (const auto& [ns, tracker] : trackers) {
    const auto plant = plants.find(ns);
    if (plant == plants.end()) continue;
    try {
      const config::RobotTiming timing =
          config::robot_timing(ns, tracker.parameters, plant->second.parameters);
      for (const std::string& problem : config::shared_timing_problems(timing)) {
        problems += "\n  " + problem;
      }
    } catch (const std::exception&) {
      continue;  // a value of the wrong type: the node reports it at its line
    }
  }
  if (!problems.empty()) {
    throw LaunchError(
        "the tracker and the plant disagree on their shared timing "
        "(config/timing.yaml states it once for all nodes):" +
        problems);
  }
}

}  // namespace vtt::launch
