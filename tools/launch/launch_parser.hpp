#pragma once
// Reads a launch file in the ROS 2 YAML launch subset described in bringup/README.md, with the
// files it includes.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "launch/node_entry.hpp"  // NodeScope, ValueReader, LaunchDescription, YAML::Node
#include "launch/substitution.hpp"

namespace vtt::launch {

/// Inputs of parsing besides the file itself.
struct ParseOptions {
  std::map<std::string, std::string> arg_overrides;  ///< `name:=value` from the command line
  std::map<std::string, std::string> packages;       ///< $(find-pkg-share NAME) -> folder
  Substitutor::EnvLookup env;                        ///< empty: the process environment
};

/// Parses one launch file and what it includes. Every error throws LaunchError whose message
/// starts with "file:line:column: " and says what is wrong (unknown keys included); an error in
/// an included file names that file and ends with where it was included from.
///
/// Scoping follows ROS 2 launch: `arg`, `let` and `push-ros-namespace` hold until the end of the
/// enclosing scoped `group` (or of the launch); `include` is not a scope of its own, so its `arg`
/// values and what the included file sets stay visible after it unless a group encloses it. An
/// `arg` whose variable is already set (command line, the include's `arg`, an enclosing scope)
/// keeps that value; its default is used otherwise.
class LaunchParser {
 public:
  /// `file` is used in messages and for $(dirname).
  LaunchParser(std::string file, const ParseOptions& options);

  /// Reads and parses the file named in the constructor.
  [[nodiscard]] LaunchDescription parse_file();
  /// Parses `text` as if it were the content of the file (for tests and stdin).
  [[nodiscard]] LaunchDescription parse_text(const std::string& text);

 private:
  /// What belongs to the file being read: its name (messages, $(dirname)) and its `arg`s.
  struct FileState {
    ValueReader values;
    std::map<std::string, std::string> declared_args;  ///< name -> where declared
    bool included = false;
  };

  void parse_document(const std::string& text);
  void parse_entries(const YAML::Node& list, const std::string& key);
  void parse_entry(const YAML::Node& entry);
  void parse_arg(const YAML::Node& n);
  void parse_let(const YAML::Node& n);
  void parse_set_env(const YAML::Node& n);
  void parse_node(const YAML::Node& n, const YAML::Mark& at);
  void parse_push_namespace(const YAML::Node& n);
  void parse_group(const YAML::Node& body);
  void parse_include(const YAML::Node& n);
  /// An include's `arg` or a group's `keep` (`entry`): a list of {name, value} or a map
  /// name -> value, resolved here.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> include_args(
      const YAML::Node& args, const std::string& entry) const;
  /// Parses `path` in the current scope; returns the names of the `arg`s it declares.
  std::map<std::string, std::string> parse_included_file(const std::string& path,
                                                         const YAML::Node& at);
  void check_unique_name(const NodeDescription& node, const YAML::Node& n, const YAML::Mark& at);
  void check_overrides_used() const;

  [[nodiscard]] const ValueReader& values() const { return file_.values; }

  ParseOptions options_;
  Substitutor subst_;
  FileState file_;
  NodeScope scope_;                                ///< namespace and env of the current group
  bool nested_ = false;                            ///< inside a group or an included file
  std::vector<std::string> include_chain_;         ///< absolute paths, to refuse a cycle
  std::set<std::string> all_declared_args_;        ///< in every file read
  std::map<std::string, std::string> node_names_;  ///< full name -> where declared
  LaunchDescription desc_;
};

}  // namespace vtt::launch
