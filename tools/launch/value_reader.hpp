#pragma once
// Checked values out of the YAML nodes of one launch file: substitutions applied, and every
// error a LaunchError that starts with "file:line:column: ".

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "launch/substitution.hpp"

namespace YAML {
class Node;
}  // namespace YAML

namespace vtt::launch {

class ValueReader {
 public:
  /// `file` names the launch file in messages; `subst` resolves substitutions (it must outlive
  /// the reader, and its variables may change between calls).
  ValueReader(std::string file, const Substitutor& subst);

  [[nodiscard]] const std::string& file() const { return file_; }

  /// "file:line:column" of `n` (just "file" for a node without a position).
  [[nodiscard]] std::string where(const YAML::Node& n) const;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const;
  /// Fails unless `n` is a map whose keys are all in `allowed`, each given once.
  void check_keys(const YAML::Node& n, const std::string& entry,
                  std::initializer_list<const char*> allowed) const;
  /// n[key]; fails when it is missing and `required`.
  [[nodiscard]] YAML::Node child(const YAML::Node& n, const char* key, bool required) const;
  /// A scalar with its substitutions resolved.
  [[nodiscard]] std::string scalar(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] bool boolean(const YAML::Node& n, const std::string& what) const;
  [[nodiscard]] double number(const YAML::Node& n, const std::string& what, double min) const;
  /// A list of two-key maps, e.g. remap's [{from, to}], as (first, second) values in order.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> pair_list(
      const YAML::Node& n, const std::string& entry, const char* first, const char* second) const;
  /// A word list given as a YAML list (taken as is) or a string (split like a shell).
  [[nodiscard]] std::vector<std::string> words(const YAML::Node& n, const std::string& what) const;
  /// ROS 2's `if:` / `unless:` attributes of `n`: false when the entry is to be skipped.
  [[nodiscard]] bool enabled(const YAML::Node& n) const;

 private:
  std::string file_;
  const Substitutor* subst_;  // not owned
};

/// Splits a ROS 2 `args:` string into words: whitespace separates, '...' and "..." group,
/// backslash escapes the next character (like Python's shlex, which ROS 2 uses).
/// Throws LaunchError on an unterminated quote.
[[nodiscard]] std::vector<std::string> split_shell_words(const std::string& text);

}  // namespace vtt::launch
