#include "config/config_error.hpp"

#include <utility>

namespace vtt::config {
namespace {

std::string format_message(const SourceLocation& where, const std::string& key_path,
                           const std::string& problem) {
  std::string text = format_location(where);
  text += ": ";
  if (!key_path.empty()) {
    text += key_path;
    text += ": ";
  }
  text += problem;
  return text;
}

}  // namespace

std::string format_location(const SourceLocation& where) {
  std::string text = where.file.empty() ? std::string("<unknown>") : where.file;
  if (where.line > 0) {
    text += ':' + std::to_string(where.line);
    if (where.column > 0) text += ':' + std::to_string(where.column);
  }
  return text;
}

ConfigError::ConfigError(SourceLocation where, std::string key_path, std::string problem)
    : std::runtime_error(format_message(where, key_path, problem)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)) {}

}  // namespace vtt::config
