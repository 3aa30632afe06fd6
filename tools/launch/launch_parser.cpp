#include "launch/launch_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "launch/launch_error.hpp"
#include "launch/ros_namespace.hpp"

namespace vtt::launch {

namespace {

namespace fs = std::filesystem;

// A file includes another at most this deep: deeper is a mistake, not a design.
constexpr std::size_t kMaxIncludeDepth = 16;

std::string parent_dir(const std::string& file) {
  return fs::absolute(file).lexically_normal().parent_path().string();
}

std::string read_whole_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) {
    throw LaunchError(file + ": cannot open launch file: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string joined_keys(const std::map<std::string, std::string>& map) {
  std::string out;
  for (const auto& [key, value] : map) {
    out.append(out.empty() ? "" : ", ").append(key);
  }
  return out.empty() ? "none" : out;
}

}  // namespace

LaunchParser::LaunchParser(std::string file, const ParseOptions& options)
    : options_(options),
      subst_(parent_dir(file), options.packages, options.env),
      file_{ValueReader(file, subst_), {}, false} {
  desc_.file = std::move(file);
  // Command-line values are set before anything is read, as ROS 2 sets them: they reach the
  // `arg` of that name in every file, included ones too.
  for (const auto& [name, value] : options_.arg_overrides) {
    subst_.set_var(name, value);
  }
}

LaunchDescription LaunchParser::parse_file() { return parse_text(read_whole_file(desc_.file)); }

LaunchDescription LaunchParser::parse_text(const std::string& text) {
  include_chain_.push_back(fs::absolute(desc_.file).lexically_normal().string());
  parse_document(text);
  check_overrides_used();
  desc_.args = subst_.vars();
  return desc_;
}

void LaunchParser::parse_document(const std::string& text) {
  const std::string& file = values().file();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw LaunchError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw LaunchError(file + ":1:1: a launch file is a map with one key 'launch:'" +
                      std::string(root.IsNull() ? " (the file is empty)" : ""));
  }
  values().check_keys(root, "launch file", {"launch"});
  parse_entries(values().child(root, "launch", true), "launch");
}

void LaunchParser::parse_entries(const YAML::Node& list, const std::string& key) {
  if (!list.IsSequence()) {
    values().fail(list, "'" + key + "' must be a list of entries (- arg: ..., - node: ...)");
  }
  for (const YAML::Node& entry : list) {
    parse_entry(entry);
  }
}

void LaunchParser::parse_entry(const YAML::Node& entry) {
  if (!entry.IsMap() || entry.size() != 1) {
    values().fail(entry, "each launch entry is a map with exactly one key (arg, node, ...)");
  }
  const auto it = entry.begin();
  const std::string kind = it->first.as<std::string>();
  const YAML::Node body = it->second;
  if (kind == "group") {
    parse_group(body);
    return;
  }
  if (!body.IsMap()) {
    values().fail(body, "'" + kind + "' needs a map of attributes");
  }
  if (kind == "arg") {
    parse_arg(body);
  } else if (kind == "let") {
    parse_let(body);
  } else if (kind == "set_env") {
    parse_set_env(body);
  } else if (kind == "node") {
    parse_node(body, it->first.Mark());
  } else if (kind == "push-ros-namespace" || kind == "push_ros_namespace") {
    parse_push_namespace(body);
  } else if (kind == "include") {
    parse_include(body);
  } else {
    values().fail(it->first, "unknown launch entry '" + kind +
                                 "' (supported: arg, let, set_env, node, group, "
                                 "push-ros-namespace, include; see bringup/README.md)");
  }
}

void LaunchParser::parse_arg(const YAML::Node& n) {
  values().check_keys(n, "arg", {"name", "default", "description"});
  const std::string name = values().scalar(values().child(n, "name", true), "arg name");
  auto& declared = file_.declared_args;
  if (declared.contains(name)) {
    values().fail(
        n, "launch argument '" + name + "' declared twice (first at " + declared[name] + ")");
  }
  declared[name] = values().where(n);
  all_declared_args_.insert(name);
  if (subst_.has_var(name)) {
    return;  // given on the command line, by the include, or set around this file (ROS 2)
  }
  const YAML::Node def = values().child(n, "default", false);
  if (!def) {
    values().fail(n, "launch argument '" + name + "' has no default; give it as " + name +
                         ":=VALUE" + (file_.included ? " or in the include's 'arg'" : ""));
  }
  subst_.set_var(name, values().scalar(def, "default of '" + name + "'"));
}

void LaunchParser::parse_let(const YAML::Node& n) {
  values().check_keys(n, "let", {"name", "value"});
  const std::string name = values().scalar(values().child(n, "name", true), "let name");
  subst_.set_var(name,
                 values().scalar(values().child(n, "value", true), "value of '" + name + "'"));
}

// At the top of the file given to vtt_launch, set_env is for every node (bringup/README.md);
// inside a group or an included file it is for the nodes after it in that scope, as in ROS 2.
void LaunchParser::parse_set_env(const YAML::Node& n) {
  values().check_keys(n, "set_env", {"name", "value"});
  EnvVar var{values().scalar(values().child(n, "name", true), "set_env name"),
             values().scalar(values().child(n, "value", true), "set_env value")};
  (nested_ ? scope_.env : desc_.env).push_back(std::move(var));
}

void LaunchParser::parse_node(const YAML::Node& n, const YAML::Mark& at) {
  std::optional<NodeDescription> node = read_node_entry(n, at, values(), scope_);
  if (node) {
    check_unique_name(*node, n, at);
    desc_.nodes.push_back(std::move(*node));
  }
}

void LaunchParser::parse_push_namespace(const YAML::Node& n) {
  values().check_keys(n, "push-ros-namespace", {"namespace"});
  const YAML::Node ns = values().child(n, "namespace", true);
  const std::string pushed = push_namespace(scope_.ros_namespace, values().scalar(ns, "namespace"));
  if (!valid_namespace(pushed)) {
    values().fail(ns, "invalid namespace '" + pushed +
                          "' (segments of letters, digits and '_', not starting with a digit)");
  }
  scope_.ros_namespace = pushed;
}

// ROS 2's GroupAction: `- group: [entries]` or `- group: {scoped, forwarding, keep, if, unless,
// children: [entries]}`. Scoped (the default), what the children set ends with the group;
// forwarding: false starts the children with no variables and no namespace but those in `keep`.
void LaunchParser::parse_group(const YAML::Node& body) {
  bool scoped = true;
  bool forwarding = true;
  std::vector<std::pair<std::string, std::string>> keep;
  if (body.IsMap()) {
    values().check_keys(body, "group",
                        {"scoped", "forwarding", "keep", "children", "if", "unless"});
    if (!values().enabled(body)) {
      return;
    }
    if (const YAML::Node v = values().child(body, "scoped", false)) {
      scoped = values().boolean(v, "scoped");
    }
    if (const YAML::Node v = values().child(body, "forwarding", false)) {
      forwarding = values().boolean(v, "forwarding");
      if (!forwarding && !scoped) {
        values().fail(v, "forwarding: false needs a scoped group (scoped: true)");
      }
    }
    if (const YAML::Node k = values().child(body, "keep", false)) {
      keep = include_args(k, "keep");  // evaluated before the group clears anything, as in ROS 2
    }
  } else if (!body.IsSequence()) {
    values().fail(body, "'group' needs a list of entries or a map with 'children'");
  }
  // (YAML::Node's assignment writes through to the node, hence one initialisation here.)
  const YAML::Node children = body.IsMap() ? values().child(body, "children", true) : body;
  const auto saved_vars = subst_.vars();
  const NodeScope saved_scope = scope_;
  const bool saved_nested = std::exchange(nested_, true);
  if (!forwarding) {
    subst_.replace_vars({});
    scope_ = {};
  }
  for (const auto& [name, value] : keep) {
    subst_.set_var(name, value);
  }
  parse_entries(children, "children");
  nested_ = saved_nested;
  if (scoped) {
    subst_.replace_vars(saved_vars);
    scope_ = saved_scope;
  }
}

std::vector<std::pair<std::string, std::string>> LaunchParser::include_args(
    const YAML::Node& args, const std::string& entry) const {
  std::vector<std::pair<std::string, std::string>> out;
  if (args.IsMap()) {
    for (auto it = args.begin(); it != args.end(); ++it) {
      out.emplace_back(values().scalar(it->first, "argument name"),
                       values().scalar(it->second, "argument value"));
    }
    return out;
  }
  return values().pair_list(args, entry, "name", "value");
}

// ROS 2's IncludeLaunchDescription: the arguments become variables of the current scope, then
// the file's entries run in that scope. vtt refuses an argument the file does not declare (a
// typo would otherwise be ignored) and files that are not YAML launch files.
void LaunchParser::parse_include(const YAML::Node& n) {
  values().check_keys(n, "include", {"file", "arg", "if", "unless"});
  if (!values().enabled(n)) {
    return;
  }
  const YAML::Node file_node = values().child(n, "file", true);
  const std::string given = values().scalar(file_node, "include file");
  if (!given.ends_with(".yaml") && !given.ends_with(".yml")) {
    values().fail(file_node, "only YAML launch files can be included, not '" + given + "'");
  }
  const fs::path path =
      fs::path(given).is_absolute() ? fs::path(given) : fs::path(subst_.launch_dir()) / given;
  const YAML::Node args_node = values().child(n, "arg", false);
  const auto args = args_node ? include_args(args_node, "arg")
                              : std::vector<std::pair<std::string, std::string>>{};
  for (const auto& [name, value] : args) {
    subst_.set_var(name, value);
  }
  const auto declared = parse_included_file(path.lexically_normal().string(), file_node);
  for (const auto& [name, value] : args) {
    if (!declared.contains(name)) {
      std::string what = "argument '";
      what.append(name).append("' is not declared by ").append(given);
      values().fail(args_node, what.append(" (declared: ").append(joined_keys(declared)) + ")");
    }
  }
}

std::map<std::string, std::string> LaunchParser::parse_included_file(const std::string& path,
                                                                     const YAML::Node& at) {
  if (std::find(include_chain_.begin(), include_chain_.end(), path) != include_chain_.end()) {
    values().fail(at, "'" + path + "' includes itself (through " + include_chain_.back() + ")");
  }
  if (include_chain_.size() >= kMaxIncludeDepth) {
    values().fail(at, "includes nested deeper than " + std::to_string(kMaxIncludeDepth));
  }
  std::string text;
  try {
    text = read_whole_file(path);
  } catch (const LaunchError& e) {
    values().fail(at, e.what());
  }
  const std::string from = values().where(at);
  FileState outer = std::exchange(file_, FileState{ValueReader(path, subst_), {}, true});
  const std::string outer_dir = subst_.launch_dir();
  const bool outer_nested = std::exchange(nested_, true);
  subst_.set_launch_dir(parent_dir(path));
  include_chain_.push_back(path);
  try {
    parse_document(text);
  } catch (const LaunchError& e) {
    throw LaunchError(std::string(e.what()) + " (included from " + from + ")");
  }
  include_chain_.pop_back();
  subst_.set_launch_dir(outer_dir);
  nested_ = outer_nested;
  return std::exchange(file_, std::move(outer)).declared_args;
}

void LaunchParser::check_unique_name(const NodeDescription& node, const YAML::Node& n,
                                     const YAML::Mark& at) {
  if (node.name.empty()) {
    return;
  }
  const std::string full = node.ros_namespace + "/" + node.name;
  const auto it = node_names_.find(full);
  if (it != node_names_.end()) {
    values().fail(n, "node name '" + full + "' already used at " + it->second);
  }
  node_names_[full] = values().file() + ":" + std::to_string(at.line + 1);
}

void LaunchParser::check_overrides_used() const {
  for (const auto& [name, value] : options_.arg_overrides) {
    if (!all_declared_args_.contains(name)) {
      std::string known;
      for (const auto& d : all_declared_args_) {
        known.append(known.empty() ? "" : ", ").append(d);
      }
      std::string msg = desc_.file;
      msg.append(": launch argument '").append(name).append(":=").append(value);
      msg.append("' given on the command line is not declared (declared: ");
      msg.append(known.empty() ? "none" : known).append(")");
      throw LaunchError(msg);
    }
  }
}

}  // namespace vtt::launch
