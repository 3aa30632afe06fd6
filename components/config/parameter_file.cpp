#include "config/parameter_file.hpp"

#include <utility>

#include "config/yaml_loader.hpp"

namespace vtt::config {
namespace {

constexpr std::string_view kParametersKey = "ros__parameters";
// Node names nest at most a few namespaces; a bound keeps a hostile file from recursing deeply.
constexpr int kMaxNesting = 64;

void flatten(const ConfigNode& map, const std::string& prefix, bool wildcard,
             std::vector<Parameter>& out, int depth) {
  if (depth > kMaxNesting) map.fail("parameters nested too deeply");
  for (const auto& [key, value] : map.entries()) {
    std::string name = prefix;
    if (!name.empty()) name += '.';
    name += key;
    if (value.is_map()) {
      flatten(value, name, wildcard, out, depth + 1);
    } else {
      out.push_back(Parameter{name, parameter_value_from(value), value.location(), wildcard});
    }
  }
}

void collect_blocks(const ConfigNode& map, const std::string& node_path,
                    std::vector<ParameterBlock>& out, int depth) {
  if (depth > kMaxNesting) map.fail("node names nested too deeply");
  for (const auto& [key, value] : map.entries()) {
    if (key == kParametersKey) {
      if (node_path.empty()) value.fail("ros__parameters must be under a node name");
      if (!value.is_map() && !value.is_null()) {
        value.fail("expected a mapping of parameter names to values, got " + value.describe());
      }
      ParameterBlock block{node_path, value.location(), {}};
      // Only a block that can reach nodes of other names holds keys those nodes may use.
      flatten(value, "", reaches_other_node_names(node_path), block.parameters, 0);
      out.push_back(std::move(block));
      continue;
    }
    std::string path = node_path;
    if (key.empty() || key.front() != '/') path += '/';
    path += key;
    if (!value.is_map()) {
      if (node_path.empty()) {
        value.fail("expected \"ros__parameters:\" under node name \"" + path + "\", got " +
                   value.describe());
      }
      std::string problem = '"' + key;
      problem += "\" of node \"";
      problem += node_path;
      problem += "\" is not under \"ros__parameters:\"";
      value.fail(problem);
    }
    collect_blocks(value, path, out, depth + 1);
  }
}

std::vector<std::string_view> tokens_of(std::string_view name) {
  std::vector<std::string_view> tokens;
  while (!name.empty()) {
    const std::size_t slash = name.find('/');
    const std::string_view token = name.substr(0, slash);
    if (!token.empty()) tokens.push_back(token);
    if (slash == std::string_view::npos) break;
    name.remove_prefix(slash + 1);
  }
  return tokens;
}

}  // namespace

std::vector<ParameterBlock> read_parameter_blocks(const ConfigNode& root) {
  if (!root.is_map() && !root.is_null()) {
    root.fail("expected a mapping of node names (\"/node_name:\") to \"ros__parameters:\", got " +
              root.describe());
  }
  std::vector<ParameterBlock> blocks;
  collect_blocks(root, "", blocks, 0);
  return blocks;
}

std::vector<ParameterBlock> read_parameter_file(const std::filesystem::path& file) {
  return read_parameter_blocks(load_yaml_file(file));
}

bool is_wildcard_pattern(std::string_view pattern) {
  return pattern.find('*') != std::string_view::npos;
}

bool reaches_other_node_names(std::string_view pattern) {
  const std::size_t slash = pattern.rfind('/');
  const std::string_view last =
      slash == std::string_view::npos ? pattern : pattern.substr(slash + 1);
  return last.find('*') != std::string_view::npos;
}

bool node_pattern_matches(std::string_view pattern, std::string_view node_fqn) {
  const std::vector<std::string_view> want = tokens_of(pattern);
  const std::vector<std::string_view> have = tokens_of(node_fqn);
  // match[i][j]: the pattern tokens from i match the name tokens from j (glob matching by
  // dynamic programming, so `/**/**/...` cannot blow up).
  std::vector<std::vector<char>> match(want.size() + 1, std::vector<char>(have.size() + 1, 0));
  match[want.size()][have.size()] = 1;
  for (std::size_t i = want.size(); i-- > 0;) {
    for (std::size_t j = have.size() + 1; j-- > 0;) {
      if (want[i] == "**") {
        match[i][j] = static_cast<char>(match[i + 1][j] || (j < have.size() && match[i][j + 1]));
      } else if (j < have.size() && (want[i] == "*" || want[i] == have[j])) {
        match[i][j] = match[i + 1][j + 1];
      }
    }
  }
  return match[0][0] != 0;
}

void merge_blocks(const std::vector<ParameterBlock>& blocks, std::string_view node_fqn,
                  ParameterSet& into) {
  for (const bool exact_pass : {false, true}) {
    for (const ParameterBlock& block : blocks) {
      if (is_wildcard_pattern(block.node_pattern) == exact_pass) continue;
      if (!node_pattern_matches(block.node_pattern, node_fqn)) continue;
      // The last block applied is the most specific one: missing parameters are reported there.
      into.set_block_location(block.where);
      for (const Parameter& parameter : block.parameters) into.set(parameter);
    }
  }
}

ParameterSet load_node_parameters(const std::vector<std::filesystem::path>& files,
                                  std::string_view node_fqn) {
  std::string origin;
  std::vector<ParameterBlock> blocks;
  for (const std::filesystem::path& file : files) {
    if (!origin.empty()) origin += ", ";
    origin += file.string();
    std::vector<ParameterBlock> more = read_parameter_file(file);
    blocks.insert(blocks.end(), std::make_move_iterator(more.begin()),
                  std::make_move_iterator(more.end()));
  }
  ParameterSet parameters(std::string(node_fqn), origin.empty() ? "<no parameter file>" : origin);
  merge_blocks(blocks, node_fqn, parameters);
  return parameters;
}

}  // namespace vtt::config
