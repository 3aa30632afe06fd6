#pragma once

#include "config/node_identity.hpp"
#include "config/parameter_set.hpp"
#include "config/ros_arguments.hpp"

namespace vtt::config {

/// The parameters `node` receives from its ROS 2 arguments: every --params-file in command-line
/// order (merged by merge_blocks: exact node names over wildcards, later over earlier), then the
/// -p overrides that apply to it (no node prefix, or a prefix equal to its name or matching its
/// fully qualified name), in command-line order. Throws ConfigError for a bad parameter file.
ParameterSet load_node_parameters(const RosArguments& args, const NodeIdentity& node);

}  // namespace vtt::config
