#pragma once
// Reads a launch file in the ROS 2 YAML launch subset described in bringup/README.md.

#include <map>
#include <string>
#include <vector>

#include "launch/launch_description.hpp"
#include "launch/substitution.hpp"

namespace YAML {
class Node;
struct Mark;
}  // namespace YAML

namespace vtt::launch {

/// Inputs of parsing besides the file itself.
struct ParseOptions {
  std::map<std::string, std::string> arg_overrides;  ///< `name:=value` from the command line
  std::map<std::string, std::string> packages;       ///< $(find-pkg-share NAME) -> folder
  Substitutor::EnvLookup env;                        ///< empty: the process environment
};

/// Parses one launch file. Every error throws LaunchError whose message starts with
/// "file:line:column: " and says what is wrong (unknown keys included).
class LaunchParser {
 public:
  /// `file` is used in messages and for $(dirname).
  LaunchParser(std::string file, const ParseOptions& options);

  /// Reads and parses the file named in the constructor.
  [[nodiscard]] LaunchDescription parse_file();
  /// Parses `text` as if it were the content of the file (for tests and stdin).
  [[nodiscard]] LaunchDescription parse_text(const std::string& text);

 private:
  void parse_root(const YAML::Node& root);
  void parse_entry(const YAML::Node& entry);
  void parse_arg(const YAML::Node& n);
  void parse_let(const YAML::Node& n);
  void parse_set_env(const YAML::Node& n);
  void parse_node(const YAML::Node& n, const YAML::Mark& at);
  void parse_node_lists(const YAML::Node& n, NodeDescription& node);
  void parse_node_options(const YAML::Node& n, NodeDescription& node);
  void parse_params(const YAML::Node& list, const std::string& prefix, NodeDescription& node);
  std::string param_value(const YAML::Node& v);
  void check_unique_name(const NodeDescription& node, const YAML::Node& n, const YAML::Mark& at);
  void check_overrides_used() const;

  [[nodiscard]] std::string where(const YAML::Node& n) const;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const;
  void check_keys(const YAML::Node& n, const std::string& entry,
                  std::initializer_list<const char*> allowed) const;
  [[nodiscard]] YAML::Node child(const YAML::Node& n, const char* key, bool required) const;
  [[nodiscard]] std::string scalar(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] bool boolean(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] double number(const YAML::Node& n, const std::string& what, double min) const;
  /// A word list given as a YAML list (taken as is) or a string (split like a shell).
  [[nodiscard]] std::vector<std::string> words(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] bool enabled(const YAML::Node& n) const;

  std::string file_;
  ParseOptions options_;
  Substitutor subst_;
  LaunchDescription desc_;
  std::map<std::string, std::string> declared_args_;  ///< name -> where declared
  std::map<std::string, std::string> node_names_;     ///< full name -> where declared
};

/// Splits a ROS 2 `args:` string into words: whitespace separates, '...' and "..." group,
/// backslash escapes the next character (like Python's shlex, which ROS 2 uses).
/// Throws LaunchError on an unterminated quote.
[[nodiscard]] std::vector<std::string> split_shell_words(const std::string& text);

}  // namespace vtt::launch
