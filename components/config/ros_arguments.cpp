#include "config/ros_arguments.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "config/ros_names.hpp"
#include "config/yaml_loader.hpp"

namespace vtt::config {
namespace {

constexpr std::array<std::string_view, 6> kIgnoredFlags = {
    "--enable-rosout-logs",  "--disable-rosout-logs",      "--enable-stdout-logs",
    "--disable-stdout-logs", "--enable-external-lib-logs", "--disable-external-lib-logs"};
constexpr std::array<std::string_view, 6> kLogLevels = {"debug", "info",  "warn",
                                                        "error", "fatal", "unset"};
constexpr std::string_view kKnownOptions =
    "-r/--remap, -p/--param, --params-file, -e/--enclave, --log-level, --log-config-file, "
    "--log-file-name, --enable-/--disable-{rosout,stdout,external-lib}-logs";

struct Rule {
  std::string node;
  std::string name;
  std::string value;
};

// Splits `[node:]name:=value`; the node prefix is whatever precedes the last ':' before ":=".
Rule split_rule(const std::string& text, std::size_t index, std::string_view what) {
  const std::size_t assign = text.find(":=");
  if (assign == std::string::npos) {
    throw ArgumentError(index, text, "expected " + std::string(what) + " (with \":=\")");
  }
  Rule rule{"", text.substr(0, assign), text.substr(assign + 2)};
  if (const std::size_t colon = rule.name.rfind(':'); colon != std::string::npos) {
    rule.node = rule.name.substr(0, colon);
    rule.name = rule.name.substr(colon + 1);
    if (rule.node.empty()) throw ArgumentError(index, text, "empty node name before ':'");
  }
  if (rule.name.empty()) throw ArgumentError(index, text, "empty name before \":=\"");
  return rule;
}

void check(std::size_t index, const std::string& text, const std::optional<std::string>& problem) {
  if (problem) throw ArgumentError(index, text, *problem);
}

RemapRule parse_remap(std::string text, std::size_t index) {
  const std::string original = text;
  constexpr std::string_view kTopicScheme = "rostopic://";
  if (text.find("rosservice://") != std::string::npos) {
    throw ArgumentError(index, original, "service remaps are not supported (vtt has no services)");
  }
  if (const std::size_t at = text.find(kTopicScheme); at != std::string::npos) {
    text.erase(at, kTopicScheme.size());
  }
  Rule rule = split_rule(text, index, "a remap rule [node:]from:=to");
  if (!rule.node.empty()) check(index, original, node_name_problem(rule.node));
  if (rule.value.empty()) throw ArgumentError(index, original, "empty name after \":=\"");
  if (rule.name == "__node" || rule.name == "__name") {
    check(index, original, node_name_problem(rule.value));
    rule.name = "__node";
  } else if (rule.name == "__ns") {
    // rcl makes a relative namespace absolute.
    if (rule.value.front() != '/') rule.value.insert(0, "/");
    check(index, original, namespace_problem(rule.value));
  } else {
    check(index, original, topic_name_problem(rule.name));
    check(index, original, topic_name_problem(rule.value));
  }
  return RemapRule{rule.node, rule.name, rule.value, index};
}

ParameterOverride parse_parameter(const std::string& text, std::size_t index) {
  const Rule rule = split_rule(text, index, "a parameter NAME:=VALUE");
  const bool valid_name = std::all_of(rule.name.begin(), rule.name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.';
  });
  if (!valid_name) {
    throw ArgumentError(index, text, "parameter names use letters, digits, '_' and '.'");
  }
  if (rule.value.empty()) {
    throw ArgumentError(index, text, "empty value (write '' for an empty string)");
  }
  const std::string source = "command line argument " + std::to_string(index);
  try {
    const ConfigNode value = parse_yaml_text(rule.value, source);
    Parameter parameter{rule.name, parameter_value_from(value), SourceLocation{source, 0, 0}};
    return ParameterOverride{rule.node, std::move(parameter)};
  } catch (const ConfigError& error) {
    throw ArgumentError(index, text, error.problem());
  }
}

void parse_log_level(const std::string& text, std::size_t index, RosArguments& out) {
  std::string name;
  std::string level = text;
  if (const std::size_t assign = text.find(":="); assign != std::string::npos) {
    name = text.substr(0, assign);
    level = text.substr(assign + 2);
  }
  std::transform(level.begin(), level.end(), level.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(kLogLevels.begin(), kLogLevels.end(), level) == kLogLevels.end()) {
    throw ArgumentError(index, text, "unknown log level (debug, info, warn, error, fatal, unset)");
  }
  if (name.empty()) {
    out.log_level = level;
  } else {
    out.logger_levels.emplace_back(name, level);
  }
}

// Parses the ROS argument at argv[i]; returns the index of the last argument it consumed.
std::size_t parse_one(const std::vector<std::string>& argv, std::size_t i, RosArguments& out) {
  const std::string& option = argv[i];
  if (std::find(kIgnoredFlags.begin(), kIgnoredFlags.end(), option) != kIgnoredFlags.end()) {
    return i;
  }
  const bool takes_value = option == "-r" || option == "--remap" || option == "-p" ||
                           option == "--param" || option == "--params-file" || option == "-e" ||
                           option == "--enclave" || option == "--log-level" ||
                           option == "--log-config-file" || option == "--log-file-name";
  if (!takes_value) {
    throw ArgumentError(i, option,
                        "unknown ROS argument after --ros-args (known: " +
                            std::string(kKnownOptions) + "; end ROS arguments with --)");
  }
  if (i + 1 >= argv.size()) throw ArgumentError(i, option, "missing value");
  const std::string& value = argv[i + 1];
  if (option == "-r" || option == "--remap") {
    out.remaps.push_back(parse_remap(value, i + 1));
  } else if (option == "-p" || option == "--param") {
    out.parameters.push_back(parse_parameter(value, i + 1));
  } else if (option == "--params-file") {
    out.params_files.push_back(value);
  } else if (option == "-e" || option == "--enclave") {
    out.enclave = value;
  } else if (option == "--log-level") {
    parse_log_level(value, i + 1, out);
  } else if (option == "--log-config-file") {
    out.log_config_file = value;
  }
  return i + 1;
}

}  // namespace

RosArguments parse_ros_arguments(const std::vector<std::string>& argv) {
  RosArguments out;
  bool in_ros = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& argument = argv[i];
    if (i > 0 && argument == "--ros-args") {
      in_ros = true;
    } else if (i == 0 || !in_ros) {
      out.program_args.push_back(argument);  // argv[0] is never a ROS argument
    } else if (argument == "--") {
      in_ros = false;
    } else {
      i = parse_one(argv, i, out);
    }
  }
  return out;
}

RosArguments parse_ros_arguments(int argc, const char* const* argv) {
  std::vector<std::string> arguments;
  arguments.reserve(argc > 0 ? static_cast<std::size_t>(argc) : 0);
  for (int i = 0; i < argc; ++i) arguments.emplace_back(argv[i]);
  return parse_ros_arguments(arguments);
}

}  // namespace vtt::config
