#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_node.hpp"
#include "config/parameter_set.hpp"
#include "config/parameter_value.hpp"

namespace vtt::config {

/// One `<node pattern>: ros__parameters: {...}` block of a ROS 2 parameter file.
struct ParameterBlock {
  /// Fully qualified, with a leading '/': `planner:` gives "/planner", `ns: {node: ...}` gives
  /// "/ns/node", `/**:` stays "/**".
  std::string node_pattern;
  SourceLocation where;
  std::vector<Parameter> parameters;  ///< in file order, nested maps flattened to dotted names
};

/// The blocks of a ROS 2 parameter file, in file order:
/// ```yaml
/// /robot1/planner:        # or planner:, /**:, /*/planner:, /robot1/*:, robot1: {planner: ...}
///   ros__parameters:
///     max_iterations: 5000
///     sampling: {seed: 7}  # -> "sampling.seed"
/// ```
/// Throws ConfigError (file:line:column, key path) for malformed files.
std::vector<ParameterBlock> read_parameter_file(const std::filesystem::path& file);
std::vector<ParameterBlock> read_parameter_blocks(const ConfigNode& root);

/// Whether a node pattern matches a fully qualified node name, by ROS 2's rules: `*` matches
/// exactly one name token, `**` zero or more, anything else literally (`/**` matches every node,
/// `/**/planner` every node called planner, `/robot1/*` every node directly in /robot1).
bool node_pattern_matches(std::string_view pattern, std::string_view node_fqn);

/// True when the pattern contains a wildcard.
bool is_wildcard_pattern(std::string_view pattern);

/// True when the pattern can match nodes of different names: its last token is `*` or `**`
/// (`/**`, `/robot1/*`). Such a block may hold parameters meant for another kind of node, so
/// they are never "unknown"; `/**/plant` names the node, and a typo in it is an error.
bool reaches_other_node_names(std::string_view pattern);

/// Merges, for the node `node_fqn`, the blocks that match it: blocks with an exact node name
/// override wildcard blocks wherever they appear (launch_ros's documented rule), and within each
/// kind a later block (later in the file, or in a later file) overrides an earlier one.
void merge_blocks(const std::vector<ParameterBlock>& blocks, std::string_view node_fqn,
                  ParameterSet& into);

/// The parameters of `node_fqn` from `files`, in order, by merge_blocks.
ParameterSet load_node_parameters(const std::vector<std::filesystem::path>& files,
                                  std::string_view node_fqn);

}  // namespace vtt::config
