#pragma once

#include <stdexcept>
#include <string>

namespace vtt::config {

/// Where a configuration value came from. `line` and `column` are 1-based; 0 means unknown
/// (a missing file, a command-line override).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A configuration error that says where and what, formatted like a compiler diagnostic:
/// `config/scenario.yaml:12:5: obstacles[1].x: expected a sequence of 2 numbers [lower, upper], got
/// "abc"`. Every loader in vtt throws this (and only this) for bad configuration, so a main can
/// catch it, print what() and exit non-zero.
class ConfigError : public std::runtime_error {
 public:
  /// `key_path` is the dotted/indexed path of the offending value (`obstacles[1].x`), empty for
  /// the document itself; `problem` is the message without the location prefix.
  ConfigError(SourceLocation where, std::string key_path, std::string problem);

  const std::string& file() const noexcept { return where_.file; }
  int line() const noexcept { return where_.line; }
  int column() const noexcept { return where_.column; }
  const SourceLocation& location() const noexcept { return where_; }
  const std::string& key_path() const noexcept { return key_path_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string problem_;
};

/// `file:line:col` (or `file:line`, or `file` when the position is unknown).
std::string format_location(const SourceLocation& where);

}  // namespace vtt::config
