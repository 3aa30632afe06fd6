#include "config/yaml_loader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

namespace vtt::config {
namespace {

SourceLocation location_of(const std::string& file, const YAML::Mark& mark) {
  SourceLocation where{file, 0, 0};
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + '.' + key;
}

// Rejects duplicate keys, which yaml-cpp accepts (lookups then see only the first). Iterative, so
// a deeply nested document cannot overflow the stack here.
void check_document(const YAML::Node& root, const std::string& file) {
  std::vector<std::pair<YAML::Node, std::string>> pending{{root, ""}};
  std::size_t visited = 0;
  while (!pending.empty()) {
    const auto [node, path] = pending.back();
    pending.pop_back();
    if (++visited > kMaxNodes) {
      throw ConfigError(SourceLocation{file, 0, 0}, "",
                        "document too large: more than " + std::to_string(kMaxNodes) +
                            " nodes counting alias expansions");
    }
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        pending.emplace_back(node[i], path + '[' + std::to_string(i) + ']');
      }
    } else if (node.IsMap()) {
      std::vector<std::pair<std::string, int>> seen;  // key, 1-based line
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
        for (const auto& [other, line] : seen) {
          if (other == key && it->first.IsScalar()) {
            throw ConfigError(location_of(file, it->first.Mark()), child_path(path, key),
                              "duplicate key \"" + key + "\" (first defined at line " +
                                  std::to_string(line) + ")");
          }
        }
        seen.emplace_back(key, it->first.Mark().line + 1);
        pending.emplace_back(it->second, child_path(path, key));
      }
    }
  }
}

}  // namespace

ConfigNode parse_yaml_text(std::string_view text, std::string source_name) {
  auto file = std::make_shared<const std::string>(std::move(source_name));
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    // error.msg is yaml-cpp's message without its own "yaml-cpp: error at line ..." prefix.
    throw ConfigError(location_of(*file, error.mark), "", "malformed YAML: " + error.msg);
  }
  check_document(root, *file);
  return ConfigNode(root, file, "");
}

ConfigNode load_yaml_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code status;
  if (!std::filesystem::is_regular_file(path, status)) {
    const bool exists = std::filesystem::exists(path, status);
    throw ConfigError(SourceLocation{name, 0, 0}, "",
                      exists ? "cannot read: not a regular file" : "cannot read: no such file");
  }
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream contents;
  contents << stream.rdbuf();
  if (!stream.good() && !stream.eof()) {
    throw ConfigError(SourceLocation{name, 0, 0}, "",
                      std::string("cannot read: ") + std::strerror(errno));
  }
  return parse_yaml_text(contents.str(), name);
}

}  // namespace vtt::config
