#include "config/node_parameters.hpp"

#include <filesystem>
#include <vector>

#include "config/parameter_file.hpp"

namespace vtt::config {

ParameterSet load_node_parameters(const RosArguments& args, const NodeIdentity& node) {
  const std::string fqn = node.fully_qualified_name();
  const std::vector<std::filesystem::path> files(args.params_files.begin(),
                                                 args.params_files.end());
  ParameterSet parameters = load_node_parameters(files, fqn);
  for (const ParameterOverride& override_rule : args.parameters) {
    const std::string& target = override_rule.node;
    const bool applies = target.empty() || target == node.name() ||
                         node_pattern_matches(target.front() == '/' ? target : '/' + target, fqn);
    if (applies) parameters.set(override_rule.parameter);
  }
  return parameters;
}

}  // namespace vtt::config
