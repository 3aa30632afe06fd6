#pragma once
/// What every node process's main does around its work (vtt_planner, vtt_plant, vtt_tracker):
/// line-buffered stdout, run_main's error handling, the node command line and --help, and a stop
/// flag set by SIGINT/SIGTERM. A main is one call:
///
///   int main(int argc, char** argv) {
///     return node::run_node<PlantNode>(
///         argc, argv, {"vtt_plant", "plant", kUsage, plant_parameters_help}, plant_settings_from);
///   }
#include <atomic>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "config/node_log.hpp"
#include "core/scenario/scenario.hpp"
#include "node/node_command_line.hpp"
#include "ros2/graph/rosout_log.hpp"
#include "scenario/scenario_loader.hpp"

namespace vtt::node {

/// Makes stdout line-buffered, so every log line reaches a launcher's pipe when it happens, then
/// returns run_main(program, body).
int run_node_main(std::string_view program, const std::function<int()>& body);

/// Installs SIGINT and SIGTERM handlers that set the returned flag (how ros2 launch stops a
/// node) and returns it. Call it when setup is done, right before the node runs: until then a
/// signal ends the process the default way.
const std::atomic<bool>& stop_flag_on_signals();

/// What a node's main says about itself; run_node does the rest.
struct NodeProgram {
  std::string_view program;  ///< the executable, in error lines: "vtt_plant"
  std::string name;          ///< the node's default name: "plant"
  /// --help text, before the parameters' help; "{node options}" in it stands for the options
  /// and conventions every node shares (--dds, --domain, --dds-config, names, parameter files).
  std::string_view usage;
  std::function<std::string()> parameters_help;  ///< the node's parameters, for --help
  /// Program options that set a parameter (read_node_command_line).
  std::vector<ParameterOption> options = {{"--scenario", "scenario_file"}};
};

/// A node process's main, inside run_node_main: reads the command line of `node`; with --help
/// prints its usage and parameters and returns 0, otherwise returns body(command line).
int run_node(int argc, char** argv, const NodeProgram& node,
             const std::function<int(const NodeCommandLine&)>& body);

/// run_node for a node class built as Node(participant, identity, settings, scenario) that runs
/// as run(stop, out, err): settings = settings_from(parameters), the scenario is read from
/// settings.scenario_file, and the signal handlers are installed right before the node is built.
template <class Node, class SettingsFrom>
int run_node(int argc, char** argv, const NodeProgram& node, SettingsFrom settings_from) {
  return run_node(argc, argv, node, [&settings_from](const NodeCommandLine& command_line) {
    const auto settings = settings_from(command_line.parameters);
    const Scenario scenario = scenario::load_scenario(settings.scenario_file);
    const std::atomic<bool>& stop = stop_flag_on_signals();
    Node running(command_line.participant, command_line.identity, settings, scenario);
    config::NodeLog log(command_line.identity, command_line.ros, config::LogSeverity::kWarn);
    const ros2::RosoutLog rosout(log.logger(), running.participant(), running.graph());
    return running.run(stop, log.out(), log.err());
  });
}

}  // namespace vtt::node
