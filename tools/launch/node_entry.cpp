#include "launch/node_entry.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <utility>

#include "launch/ros_namespace.hpp"

namespace vtt::launch {

namespace {

// A YAML scalar the user quoted stays a string for ROS 2: re-quote it in YAML syntax.
std::string yaml_single_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    out += c;
    if (c == '\'') {
      out += '\'';
    }
  }
  return out + "'";
}

// Parameter values use ROS 2's `-p name:=value` syntax, which is YAML: lists become
// "[a, b]" and a quoted scalar stays a string.
std::string param_value(const YAML::Node& v, const ValueReader& r) {
  if (v.IsSequence()) {
    std::string out = "[";
    for (const YAML::Node& item : v) {
      if (!item.IsScalar()) {
        r.fail(item, "parameter list items must be scalars");
      }
      out += (out.size() > 1 ? ", " : "") + param_value(item, r);
    }
    return out + "]";
  }
  const std::string s = r.scalar(v, "parameter value");
  return v.Tag() == "!" ? yaml_single_quote(s) : s;
}

void read_params(const YAML::Node& list, const std::string& prefix, const ValueReader& r,
                 NodeDescription& node) {
  if (!list.IsSequence()) {
    r.fail(list, "'param' must be a list of {name, value}, {name, param: [...]} or {from: FILE}");
  }
  for (const YAML::Node& p : list) {
    r.check_keys(p, "param", {"name", "value", "param", "from"});
    if (const YAML::Node from = r.child(p, "from", false)) {
      if (p.size() != 1) {
        r.fail(p, "a {from: FILE} parameter entry takes no other keys");
      }
      node.param_files.push_back(r.scalar(from, "param file"));
      continue;
    }
    const std::string name = prefix + r.scalar(r.child(p, "name", true), "param name");
    const YAML::Node value = r.child(p, "value", false);
    const YAML::Node nested = r.child(p, "param", false);
    if (value && nested) {
      r.fail(p, "parameter '" + name + "' has both 'value' and nested 'param'");
    }
    if (nested) {
      read_params(nested, name + ".", r, node);
    } else if (value) {
      node.params.push_back({name, param_value(value, r)});
    } else {
      r.fail(p, "parameter '" + name + "' needs 'value' (or nested 'param')");
    }
  }
}

void read_lists(const YAML::Node& n, const ValueReader& r, NodeDescription& node) {
  if (const YAML::Node args = r.child(n, "args", false)) {
    node.args = r.words(args, "args");
  }
  if (const YAML::Node params = r.child(n, "param", false)) {
    read_params(params, "", r, node);
  }
  if (const YAML::Node remaps = r.child(n, "remap", false)) {
    for (auto& [from, to] : r.pair_list(remaps, "remap", "from", "to")) {
      node.remaps.push_back({std::move(from), std::move(to)});
    }
  }
  if (const YAML::Node env = r.child(n, "env", false)) {
    for (auto& [name, value] : r.pair_list(env, "env", "name", "value")) {
      node.env.push_back({std::move(name), std::move(value)});
    }
  }
}

OutputMode output_mode(const YAML::Node& v, const ValueReader& r) {
  const std::string out = r.scalar(v, "output");
  if (out == "screen") {
    return OutputMode::kScreen;
  }
  if (out == "log") {
    return OutputMode::kLog;
  }
  if (out == "both") {
    return OutputMode::kBoth;
  }
  r.fail(v, "output must be screen, log or both, not '" + out + "'");
}

void read_options(const YAML::Node& n, const ValueReader& r, NodeDescription& node) {
  if (const YAML::Node v = r.child(n, "respawn", false)) {
    node.respawn = r.boolean(v, "respawn");
  }
  if (const YAML::Node v = r.child(n, "respawn_delay", false)) {
    node.respawn_delay_s = r.number(v, "respawn_delay", 0.0);
  }
  if (const YAML::Node v = r.child(n, "respawn_max_retries", false)) {
    const double retries = r.number(v, "respawn_max_retries", -1.0);
    if (retries != std::floor(retries) || retries > 1e6) {
      r.fail(v, "respawn_max_retries must be a whole number (or -1 for unlimited)");
    }
    node.respawn_max_retries = static_cast<int>(retries);
  }
  if (const YAML::Node v = r.child(n, "output", false)) {
    node.output = output_mode(v, r);
  }
  if (const YAML::Node v = r.child(n, "on_exit", false)) {
    const std::string action = r.scalar(v, "on_exit");
    if (action != "shutdown") {
      r.fail(v, "on_exit supports only 'shutdown', not '" + action + "'");
    }
    node.on_exit_shutdown = true;
    if (node.respawn) {
      r.fail(v, "a node cannot both respawn and shut the launch down on exit");
    }
  }
  if (const YAML::Node v = r.child(n, "dds", false)) {
    const std::string dds = r.scalar(v, "dds");
    if (dds != "fastdds" && dds != "cyclonedds") {
      r.fail(v, "dds must be fastdds or cyclonedds, not '" + dds + "'");
    }
    node.dds = dds;
  }
  if (const YAML::Node v = r.child(n, "launch-prefix", false)) {
    node.launch_prefix = r.words(v, "launch-prefix");
  }
  if (const YAML::Node v = r.child(n, "ros_args", false)) {
    node.ros_args = r.words(v, "ros_args");
  }
}

}  // namespace

std::optional<NodeDescription> read_node_entry(const YAML::Node& n, const YAML::Mark& at,
                                               const ValueReader& r, const NodeScope& scope) {
  r.check_keys(n, "node",
               {"pkg", "exec", "name", "namespace", "args", "param", "remap", "env", "respawn",
                "respawn_delay", "respawn_max_retries", "output", "on_exit", "dds", "if", "unless",
                "launch-prefix", "ros_args"});
  if (!r.enabled(n)) {
    return std::nullopt;
  }
  NodeDescription node;
  node.where = {r.file(), at.line + 1};
  node.exec = r.scalar(r.child(n, "exec", true), "exec");
  if (node.exec.empty()) {
    r.fail(r.child(n, "exec", true), "'exec' is empty");
  }
  if (const YAML::Node pkg = r.child(n, "pkg", false)) {
    node.pkg = r.scalar(pkg, "pkg");
  }
  if (const YAML::Node name = r.child(n, "name", false)) {
    node.name = r.scalar(name, "name");
    if (!valid_ros_name(node.name)) {
      r.fail(name, "invalid node name '" + node.name +
                       "' (letters, digits and '_', not starting with a digit)");
    }
  }
  node.ros_namespace = scope.ros_namespace;
  if (const YAML::Node ns = r.child(n, "namespace", false)) {
    node.ros_namespace = push_namespace(scope.ros_namespace, r.scalar(ns, "namespace"));
  }
  node.env = scope.env;
  read_lists(n, r, node);
  read_options(n, r, node);
  return node;
}

}  // namespace vtt::launch
