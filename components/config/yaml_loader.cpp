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

// Rejects duplicate keys, which yaml-cpp accepts (lookups then see only the first). Iterative, so
// a deeply nested document cannot overflow the stack here.
void check_document(const YAML::Node& root, const std::string& file) {
  std::vector<YAML::Node> pending{root};
  std::size_t visited = 0;
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (++visited > kMaxNodes) {
      throw ConfigError(SourceLocation{file, 0, 0}, "",
                        "document too large: more than " + std::to_string(kMaxNodes) +
                            " nodes counting alias expansions");
    }
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) pending.push_back(item);
    } else if (node.IsMap()) {
      std::vector<std::pair<std::string, YAML::Mark>> seen;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar()) {
          const std::string& key = it->first.Scalar();
          for (const auto& [other, mark] : seen) {
            if (other == key) {
              throw ConfigError(location_of(file, it->first.Mark()), key,
                                "duplicate key \"" + key + "\" (first defined at line " +
                                    std::to_string(mark.line + 1) + ")");
            }
          }
          seen.emplace_back(key, it->first.Mark());
        }
        pending.push_back(it->first);
        pending.push_back(it->second);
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
