#include "config/path_parameter.hpp"

#include <filesystem>

namespace vtt::config {

std::string path_parameter(const ParameterSet& p, std::string_view name, bool required) {
  const Parameter* parameter = p.find(name);
  if (parameter == nullptr) return required ? p.required<std::string>(name) : std::string();
  std::string value = p.required<std::string>(name);
  if (value.empty()) {
    if (required) p.fail(*parameter, "expected a file path, got an empty string");
    return value;
  }
  const std::filesystem::path path(value);
  if (path.is_absolute() || parameter->where.file.empty()) return value;
  return (std::filesystem::path(parameter->where.file).parent_path() / path).lexically_normal();
}

}  // namespace vtt::config
