#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "config/config_node.hpp"

namespace vtt::config {

/// Loads the YAML file at `path` (reported as given, so relative paths stay short). Throws
/// ConfigError for an unreadable file, malformed YAML (at yaml-cpp's file:line:column), a key that
/// appears twice in one mapping (yaml-cpp would silently keep the first), and pathological
/// documents (more than kMaxNodes nodes counting alias expansions). An empty file gives a null
/// root, which reads as an empty mapping.
ConfigNode load_yaml_file(const std::filesystem::path& path);

/// The same for YAML held in memory; `source_name` stands in for the file name in errors
/// (e.g. "<command line>").
ConfigNode parse_yaml_text(std::string_view text, std::string source_name);

/// Upper bound on nodes visited when checking a document, aliases counted at each use.
inline constexpr std::size_t kMaxNodes = 2'000'000;

}  // namespace vtt::config
