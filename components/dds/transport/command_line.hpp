#pragma once
/// Small helper for the transport's command-line options (--dds, --domain, --dds-config), so
/// every executable accepts them the same way.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtt::dds {

/// Removes "<flag> <value>" or "<flag>=<value>" from args[1..] and returns the value (the last
/// occurrence wins); nullopt when absent. Throws std::invalid_argument when the value is missing.
std::optional<std::string> consume_option(std::vector<std::string>& args, std::string_view flag);

}  // namespace vtt::dds
