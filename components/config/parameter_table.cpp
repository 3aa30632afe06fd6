#include "config/parameter_table.hpp"

#include <algorithm>
#include <cmath>

#include "config/scalar_text.hpp"

namespace vtt::config {

std::string Range::text() const {
  return (positive && lo == 0.0 ? "(" : "[") + shown_number(lo) + ", " + shown_number(hi) + "]";
}

std::string shown_number(double value) {
  if (std::abs(value) < 1e6 && value == std::trunc(value)) {
    return std::to_string(static_cast<std::int64_t>(value));
  }
  return format_real(value);
}

void fail_rule(const ParameterSet& p, const std::vector<std::string_view>& names,
               const std::string& problem) {
  for (const std::string_view name : names) {
    if (const Parameter* parameter = p.find(name)) p.fail(*parameter, problem);
  }
  throw ConfigError({p.origin(), 0, 0}, names.empty() ? "" : std::string(names.front()), problem);
}

std::string parameters_help(std::string_view block,
                            const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t width = 0;
  for (const auto& row : rows) width = std::max(width, row.first.size());
  std::string text = "Parameters (ROS 2 parameter file, block " + std::string(block) +
                     "; -p name:=value overrides):\n";
  const std::string indent(width + 4, ' ');
  for (const auto& [name, help] : rows) {
    text += "  " + name + std::string(width - name.size() + 2, ' ');
    for (const char c : help) text += c == '\n' ? '\n' + indent : std::string(1, c);
    text += '\n';
  }
  return text + "Relative paths in a parameter file are relative to that file's folder.\n";
}

}  // namespace vtt::config
