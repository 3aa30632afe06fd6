#include "launch/launch_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "launch/launch_error.hpp"

namespace vtt::launch {

namespace {

std::string parent_dir(const std::string& file) {
  std::filesystem::path p = std::filesystem::absolute(file).lexically_normal();
  return p.parent_path().string();
}

// ROS 2 node names: letters, digits and '_', not starting with a digit.
bool valid_ros_name(const std::string& s) {
  if (s.empty() || (std::isdigit(static_cast<unsigned char>(s[0])) != 0)) {
    return false;
  }
  for (const char c : s) {
    if ((std::isalnum(static_cast<unsigned char>(c)) == 0) && c != '_') {
      return false;
    }
  }
  return true;
}

// "ns", "/ns/" and "/ns" all mean "/ns"; "" and "/" mean the root namespace (empty).
std::string normalize_namespace(std::string ns) {
  while (!ns.empty() && ns.back() == '/') {
    ns.pop_back();
  }
  if (!ns.empty() && ns.front() != '/') {
    ns.insert(ns.begin(), '/');
  }
  return ns;
}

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

}  // namespace

LaunchParser::LaunchParser(std::string file, const ParseOptions& options)
    : file_(std::move(file)),
      options_(options),
      subst_(parent_dir(file_), options.packages, options.env) {
  desc_.file = file_;
}

LaunchDescription LaunchParser::parse_file() {
  std::ifstream in(file_);
  if (!in) {
    throw LaunchError(file_ + ": cannot open launch file: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_text(text.str());
}

LaunchDescription LaunchParser::parse_text(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw LaunchError(file_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  parse_root(root);
  check_overrides_used();
  desc_.args = subst_.vars();
  return desc_;
}

void LaunchParser::parse_root(const YAML::Node& root) {
  if (!root.IsMap()) {
    throw LaunchError(file_ + ":1:1: a launch file is a map with one key 'launch:'" +
                      std::string(root.IsNull() ? " (the file is empty)" : ""));
  }
  check_keys(root, "launch file", {"launch"});
  const YAML::Node list = child(root, "launch", true);
  if (!list.IsSequence()) {
    fail(list, "'launch' must be a list of entries (- arg: ..., - node: ...)");
  }
  for (const YAML::Node& entry : list) {
    parse_entry(entry);
  }
}

void LaunchParser::parse_entry(const YAML::Node& entry) {
  if (!entry.IsMap() || entry.size() != 1) {
    fail(entry, "each launch entry is a map with exactly one key: arg, let, set_env or node");
  }
  const auto it = entry.begin();
  const std::string kind = it->first.as<std::string>();
  const YAML::Node body = it->second;
  if (!body.IsMap()) {
    fail(body, "'" + kind + "' needs a map of attributes");
  }
  if (kind == "arg") {
    parse_arg(body);
  } else if (kind == "let") {
    parse_let(body);
  } else if (kind == "set_env") {
    parse_set_env(body);
  } else if (kind == "node") {
    parse_node(body, it->first.Mark());
  } else {
    fail(it->first, "unknown launch entry '" + kind +
                        "' (supported: arg, let, set_env, node; see bringup/README.md)");
  }
}

void LaunchParser::parse_arg(const YAML::Node& n) {
  check_keys(n, "arg", {"name", "default", "description"});
  const std::string name = scalar(child(n, "name", true), "arg name");
  if (declared_args_.count(name) != 0) {
    fail(n,
         "launch argument '" + name + "' declared twice (first at " + declared_args_[name] + ")");
  }
  declared_args_[name] = where(n);
  const auto over = options_.arg_overrides.find(name);
  if (over != options_.arg_overrides.end()) {
    subst_.set_var(name, over->second);
    return;
  }
  const YAML::Node def = child(n, "default", false);
  if (!def) {
    fail(n, "launch argument '" + name + "' has no default; give it as " + name + ":=VALUE");
  }
  subst_.set_var(name, scalar(def, "default of '" + name + "'"));
}

void LaunchParser::parse_let(const YAML::Node& n) {
  check_keys(n, "let", {"name", "value"});
  const std::string name = scalar(child(n, "name", true), "let name");
  subst_.set_var(name, scalar(child(n, "value", true), "value of '" + name + "'"));
}

void LaunchParser::parse_set_env(const YAML::Node& n) {
  check_keys(n, "set_env", {"name", "value"});
  desc_.env.push_back({scalar(child(n, "name", true), "set_env name"),
                       scalar(child(n, "value", true), "set_env value")});
}

void LaunchParser::parse_node(const YAML::Node& n, const YAML::Mark& at) {
  check_keys(n, "node",
             {"pkg", "exec", "name", "namespace", "args", "param", "remap", "env", "respawn",
              "respawn_delay", "respawn_max_retries", "output", "on_exit", "dds", "if", "unless",
              "launch-prefix", "ros_args"});
  if (!enabled(n)) {
    return;
  }
  NodeDescription node;
  node.where = {file_, at.line + 1};
  node.exec = scalar(child(n, "exec", true), "exec");
  if (node.exec.empty()) {
    fail(child(n, "exec", true), "'exec' is empty");
  }
  if (const YAML::Node pkg = child(n, "pkg", false)) {
    node.pkg = scalar(pkg, "pkg");
  }
  if (const YAML::Node name = child(n, "name", false)) {
    node.name = scalar(name, "name");
    if (!valid_ros_name(node.name)) {
      fail(name, "invalid node name '" + node.name +
                     "' (letters, digits and '_', not starting with a digit)");
    }
  }
  if (const YAML::Node ns = child(n, "namespace", false)) {
    node.ros_namespace = normalize_namespace(scalar(ns, "namespace"));
  }
  parse_node_lists(n, node);
  parse_node_options(n, node);
  check_unique_name(node, n, at);
  desc_.nodes.push_back(std::move(node));
}

void LaunchParser::parse_node_lists(const YAML::Node& n, NodeDescription& node) {
  if (const YAML::Node args = child(n, "args", false)) {
    node.args = words(args, "args");
  }
  if (const YAML::Node params = child(n, "param", false)) {
    parse_params(params, "", node);
  }
  if (const YAML::Node remaps = child(n, "remap", false)) {
    if (!remaps.IsSequence()) {
      fail(remaps, "'remap' must be a list of {from, to}");
    }
    for (const YAML::Node& r : remaps) {
      check_keys(r, "remap", {"from", "to"});
      node.remaps.push_back(
          {scalar(child(r, "from", true), "remap from"), scalar(child(r, "to", true), "remap to")});
    }
  }
  if (const YAML::Node env = child(n, "env", false)) {
    if (!env.IsSequence()) {
      fail(env, "'env' must be a list of {name, value}");
    }
    for (const YAML::Node& e : env) {
      check_keys(e, "env", {"name", "value"});
      node.env.push_back({scalar(child(e, "name", true), "env name"),
                          scalar(child(e, "value", true), "env value")});
    }
  }
}

void LaunchParser::parse_node_options(const YAML::Node& n, NodeDescription& node) {
  if (const YAML::Node v = child(n, "respawn", false)) {
    node.respawn = boolean(v, "respawn");
  }
  if (const YAML::Node v = child(n, "respawn_delay", false)) {
    node.respawn_delay_s = number(v, "respawn_delay", 0.0);
  }
  if (const YAML::Node v = child(n, "respawn_max_retries", false)) {
    const double r = number(v, "respawn_max_retries", -1.0);
    if (r != std::floor(r) || r > 1e6) {
      fail(v, "respawn_max_retries must be a whole number (or -1 for unlimited)");
    }
    node.respawn_max_retries = static_cast<int>(r);
  }
  if (const YAML::Node v = child(n, "output", false)) {
    const std::string out = scalar(v, "output");
    if (out == "screen") {
      node.output = OutputMode::kScreen;
    } else if (out == "log") {
      node.output = OutputMode::kLog;
    } else if (out == "both") {
      node.output = OutputMode::kBoth;
    } else {
      fail(v, "output must be screen, log or both, not '" + out + "'");
    }
  }
  if (const YAML::Node v = child(n, "on_exit", false)) {
    const std::string action = scalar(v, "on_exit");
    if (action != "shutdown") {
      fail(v, "on_exit supports only 'shutdown', not '" + action + "'");
    }
    node.on_exit_shutdown = true;
    if (node.respawn) {
      fail(v, "a node cannot both respawn and shut the launch down on exit");
    }
  }
  if (const YAML::Node v = child(n, "dds", false)) {
    const std::string dds = scalar(v, "dds");
    if (dds != "fastdds" && dds != "cyclonedds") {
      fail(v, "dds must be fastdds or cyclonedds, not '" + dds + "'");
    }
    node.dds = dds;
  }
  if (const YAML::Node v = child(n, "launch-prefix", false)) {
    node.launch_prefix = words(v, "launch-prefix");
  }
  if (const YAML::Node v = child(n, "ros_args", false)) {
    node.ros_args = words(v, "ros_args");
  }
}

void LaunchParser::parse_params(const YAML::Node& list, const std::string& prefix,
                                NodeDescription& node) {
  if (!list.IsSequence()) {
    fail(list, "'param' must be a list of {name, value}, {name, param: [...]} or {from: FILE}");
  }
  for (const YAML::Node& p : list) {
    check_keys(p, "param", {"name", "value", "param", "from"});
    if (const YAML::Node from = child(p, "from", false)) {
      if (p.size() != 1) {
        fail(p, "a {from: FILE} parameter entry takes no other keys");
      }
      node.param_files.push_back(scalar(from, "param file"));
      continue;
    }
    const std::string name = prefix + scalar(child(p, "name", true), "param name");
    const YAML::Node value = child(p, "value", false);
    const YAML::Node nested = child(p, "param", false);
    if (value && nested) {
      fail(p, "parameter '" + name + "' has both 'value' and nested 'param'");
    }
    if (nested) {
      parse_params(nested, name + ".", node);
    } else if (value) {
      node.params.push_back({name, param_value(value)});
    } else {
      fail(p, "parameter '" + name + "' needs 'value' (or nested 'param')");
    }
  }
}

// Parameter values use ROS 2's `-p name:=value` syntax, which is YAML: lists become
// "[a, b]" and a quoted scalar stays a string.
std::string LaunchParser::param_value(const YAML::Node& v) {
  if (v.IsSequence()) {
    std::string out = "[";
    for (const YAML::Node& item : v) {
      if (!item.IsScalar()) {
        fail(item, "parameter list items must be scalars");
      }
      out += (out.size() > 1 ? ", " : "") + param_value(item);
    }
    return out + "]";
  }
  const std::string s = scalar(v, "parameter value");
  return v.Tag() == "!" ? yaml_single_quote(s) : s;
}

void LaunchParser::check_unique_name(const NodeDescription& node, const YAML::Node& n,
                                     const YAML::Mark& at) {
  if (node.name.empty()) {
    return;
  }
  const std::string full = node.ros_namespace + "/" + node.name;
  const auto it = node_names_.find(full);
  if (it != node_names_.end()) {
    fail(n, "node name '" + full + "' already used at " + it->second);
  }
  node_names_[full] = file_ + ":" + std::to_string(at.line + 1);
}

void LaunchParser::check_overrides_used() const {
  for (const auto& [name, value] : options_.arg_overrides) {
    if (declared_args_.count(name) == 0) {
      std::string known;
      for (const auto& [d, w] : declared_args_) {
        known.append(known.empty() ? "" : ", ").append(d);
      }
      std::string msg = file_;
      msg.append(": launch argument '").append(name).append(":=").append(value);
      msg.append("' given on the command line is not declared (declared: ");
      msg.append(known.empty() ? "none" : known).append(")");
      throw LaunchError(msg);
    }
  }
}

std::string LaunchParser::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) {
    return file_;
  }
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void LaunchParser::fail(const YAML::Node& n, const std::string& what) const {
  throw LaunchError(where(n) + ": " + what);
}

void LaunchParser::check_keys(const YAML::Node& n, const std::string& entry,
                              std::initializer_list<const char*> allowed) const {
  if (!n.IsMap()) {
    fail(n, "'" + entry + "' must be a map");
  }
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || key == a;
      list.append(list.empty() ? "" : ", ").append(a);
    }
    if (!ok) {
      std::string msg = "unknown key '";
      msg.append(key).append("' in '").append(entry).append("' (allowed: ").append(list);
      fail(it->first, msg + ")");
    }
    if (!seen.insert(key).second) {
      std::string msg = "key '";
      msg.append(key).append("' given twice in '").append(entry);
      fail(it->first, msg + "'");
    }
  }
}

YAML::Node LaunchParser::child(const YAML::Node& n, const char* key, bool required) const {
  YAML::Node c = n[key];
  if (!c && required) {
    fail(n, std::string("missing required key '") + key + "'");
  }
  return c;
}

std::string LaunchParser::scalar(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) {
    fail(n, what + " must be a single value (a string or number), not a " +
                (n.IsSequence() ? "list"
                 : n.IsMap()    ? "map"
                                : "null"));
  }
  try {
    return subst_.resolve(n.Scalar());
  } catch (const LaunchError& e) {
    fail(n, what + ": " + e.what());
  }
}

bool LaunchParser::boolean(const YAML::Node& n, const std::string& what) const {
  const std::string s = scalar(n, what);
  if (s == "true" || s == "True" || s == "TRUE" || s == "1") {
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE" || s == "0") {
    return false;
  }
  fail(n, what + " must be true or false, not '" + s + "'");
}

double LaunchParser::number(const YAML::Node& n, const std::string& what, double min) const {
  const std::string s = scalar(n, what);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || v < min) {
    fail(n, what + " must be a finite number >= " + std::to_string(static_cast<int>(min)) +
                ", not '" + s + "'");
  }
  return v;
}

std::vector<std::string> LaunchParser::words(const YAML::Node& n, const std::string& what) const {
  std::vector<std::string> out;
  if (n.IsSequence()) {
    for (const YAML::Node& a : n) {
      out.push_back(scalar(a, what + " entry"));
    }
    return out;
  }
  try {
    return split_shell_words(scalar(n, what));
  } catch (const LaunchError& e) {
    fail(n, e.what());
  }
}

// ROS 2's `if:`/`unless:` attributes: the node is skipped when the condition says so.
bool LaunchParser::enabled(const YAML::Node& n) const {
  bool on = true;
  if (const YAML::Node c = child(n, "if", false)) {
    on = on && boolean(c, "if");
  }
  if (const YAML::Node c = child(n, "unless", false)) {
    on = on && !boolean(c, "unless");
  }
  return on;
}

std::vector<std::string> split_shell_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else if (c == '\\' && quote == '"' && i + 1 < text.size()) {
        word += text[++i];
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      if (in_word) {
        words.push_back(word);
        word.clear();
        in_word = false;
      }
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote != 0) {
    throw LaunchError(std::string("unterminated ") + quote + " quote in '" + text + "'");
  }
  if (in_word) {
    words.push_back(word);
  }
  return words;
}

}  // namespace vtt::launch
