#include "config/ros_names.hpp"

#include <algorithm>
#include <stdexcept>

namespace vtt::config {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Tokens between '/' must be non-empty, of name characters, and not start with a digit.
std::optional<std::string> tokens_problem(std::string_view path, bool allow_braces) {
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = std::min(path.find('/', start), path.size());
    const std::string_view token = path.substr(start, slash - start);
    if (token.empty()) return "empty name token (\"//\" or a trailing '/')";
    if (is_digit(token.front())) return "token \"" + std::string(token) + "\" starts with a digit";
    for (const char c : token) {
      if (!is_name_char(c) && !(allow_braces && (c == '{' || c == '}'))) {
        return "character '" + std::string(1, c) + "' is not allowed (letters, digits, '_', '/')";
      }
    }
    start = slash + 1;
  }
  return std::nullopt;
}

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace

std::optional<std::string> node_name_problem(std::string_view name) {
  if (name.empty()) return "node name is empty";
  if (name.find('/') != std::string_view::npos) return "node name must not contain '/'";
  return tokens_problem(name, false);
}

std::optional<std::string> namespace_problem(std::string_view ns) {
  if (ns.empty() || ns.front() != '/') return "namespace must be absolute (start with '/')";
  if (ns == "/") return std::nullopt;
  return tokens_problem(ns.substr(1), false);
}

std::optional<std::string> topic_name_problem(std::string_view name) {
  if (name.empty()) return "topic name is empty";
  if (name == "~") return std::nullopt;
  std::string_view rest = name;
  if (rest.front() == '~') {
    if (rest.size() < 2 || rest[1] != '/') return "'~' must be followed by '/'";
    rest.remove_prefix(2);
  } else if (rest.front() == '/') {
    rest.remove_prefix(1);
  }
  if (rest.find('~') != std::string_view::npos) return "'~' is only allowed at the start";
  return tokens_problem(rest, true);
}

std::string fully_qualified_node_name(std::string_view node_name, std::string_view node_namespace) {
  std::string fqn(node_namespace);
  if (fqn.empty() || fqn.back() != '/') fqn += '/';
  return fqn + std::string(node_name);
}

std::string expand_topic_name(std::string_view name, std::string_view node_name,
                              std::string_view node_namespace) {
  if (const auto problem = topic_name_problem(name)) {
    throw std::invalid_argument("invalid topic name \"" + std::string(name) + "\": " + *problem);
  }
  const std::string fqn = fully_qualified_node_name(node_name, node_namespace);
  std::string expanded(name);
  if (expanded == "~") {
    expanded = fqn;
  } else if (expanded.front() == '~') {
    expanded = fqn + expanded.substr(1);
  }
  // {ns} in the root namespace must not produce "//x".
  const std::string ns_text = node_namespace == "/" ? "" : std::string(node_namespace);
  expanded = replace_all(std::move(expanded), "{node}", node_name);
  expanded = replace_all(std::move(expanded), "{namespace}", ns_text);
  expanded = replace_all(std::move(expanded), "{ns}", ns_text);
  if (expanded.find_first_of("{}") != std::string::npos) {
    throw std::invalid_argument("invalid topic name \"" + std::string(name) +
                                "\": unknown substitution (only {node}, {ns}, {namespace})");
  }
  if (expanded.front() != '/') expanded = (ns_text.empty() ? "" : ns_text) + '/' + expanded;
  if (const auto problem = namespace_problem(expanded); problem || expanded == "/") {
    throw std::invalid_argument("invalid topic name \"" + std::string(name) + "\" (expanded to \"" +
                                expanded + "\"): " + problem.value_or("empty name"));
  }
  return expanded;
}

}  // namespace vtt::config
