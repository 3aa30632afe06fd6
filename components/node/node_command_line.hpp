#pragma once
/// The command line every node process (vtt_planner, vtt_plant, vtt_tracker) reads the same way:
/// ROS 2 arguments (`--ros-args ...`, see config/ros_arguments.hpp), the participant options
/// (--dds, --domain, --dds-config over the environment) and program options that set a
/// parameter (`--scenario FILE` sets scenario_file).
#include <optional>
#include <string>
#include <vector>

#include "config/node_identity.hpp"
#include "config/parameter_set.hpp"
#include "config/ros_arguments.hpp"
#include "dds/transport/participant_options.hpp"

namespace vtt::node {

/// A program option that sets a parameter over the parameter files and -p: "--scenario FILE"
/// sets the string parameter "scenario_file"; a flag ("--dry-run", no value) sets a boolean
/// parameter to true.
struct ParameterOption {
  std::string option;
  std::string parameter;
  bool flag = false;
};

struct NodeCommandLine {
  config::RosArguments ros;
  config::NodeIdentity identity;        ///< the default name (and "/") after -r __node:= / __ns:=
  dds::ParticipantOptions participant;  ///< node name and namespace are the identity's
  config::ParameterSet parameters;      ///< the node's parameters, then the ParameterOptions given
};

/// Reads argv of the node `default_name`. Returns nullopt when the program arguments hold
/// --help or -h: the caller prints its usage. Throws config::ArgumentError for a bad or unknown
/// program option or a bad DDS environment variable, and what load_node_parameters throws for a
/// bad parameter file.
std::optional<NodeCommandLine> read_node_command_line(int argc, char** argv,
                                                      const std::string& default_name,
                                                      const std::vector<ParameterOption>& options);

}  // namespace vtt::node
