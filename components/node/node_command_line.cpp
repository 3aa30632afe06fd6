#include "node/node_command_line.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "config/argument_error.hpp"
#include "config/node_parameters.hpp"
#include "config/share_dir.hpp"
#include "config/shared_timing.hpp"
#include "dds/transport/command_line.hpp"

namespace vtt::node {
namespace {

bool wants_help(const std::vector<std::string>& args) {
  return std::any_of(args.begin() + 1, args.end(),
                     [](const std::string& a) { return a == "--help" || a == "-h"; });
}

// Removes every occurrence of `flag` from args[1..]; true if there was one.
bool consume_flag(std::vector<std::string>& args, const std::string& flag) {
  const auto end = std::remove(args.begin() + 1, args.end(), flag);
  const bool found = end != args.end();
  args.erase(end, args.end());
  return found;
}

}  // namespace

std::optional<NodeCommandLine> read_node_command_line(int argc, char** argv,
                                                      const std::string& default_name,
                                                      const std::vector<ParameterOption>& options) {
  config::RosArguments ros = config::parse_ros_arguments(argc, argv);
  std::vector<std::string> args = ros.program_args;
  if (wants_help(args)) return std::nullopt;
  std::vector<config::Parameter> overrides;
  for (const ParameterOption& option : options) {
    if (option.flag && consume_flag(args, option.option)) {
      overrides.push_back({option.parameter, true, {}});
    }
  }
  dds::ParticipantOptions participant;
  try {
    participant = dds::participant_options_from_environment(default_name);
    dds::consume_participant_args(args, participant);
    for (const ParameterOption& option : options) {
      if (option.flag) continue;
      if (auto value = dds::consume_option(args, option.option)) {
        overrides.push_back({option.parameter, std::move(*value), {}});
      }
    }
  } catch (const std::invalid_argument& e) {
    throw config::ArgumentError(0, "", e.what());
  }
  if (args.size() > 1) throw config::ArgumentError(1, args[1], "unknown option");
  // Without a parameter file the node runs on its shipped ones (config/timing.yaml, then
  // config/<node>.yaml): the shipped values are the defaults. With one, the given files are the
  // whole configuration.
  if (ros.params_files.empty()) {
    ros.params_files.push_back(config::shipped_timing_file());
    ros.params_files.push_back(config::shipped_parameter_file(default_name));
  }
  config::NodeIdentity identity(default_name, "/", ros);
  participant.node_name = identity.name();
  participant.node_namespace = identity.name_space();
  config::ParameterSet parameters = config::load_node_parameters(ros, identity);
  for (config::Parameter& parameter : overrides) parameters.set(std::move(parameter));
  return NodeCommandLine{std::move(ros), std::move(identity), std::move(participant),
                         std::move(parameters)};
}

}  // namespace vtt::node
