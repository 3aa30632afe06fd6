#include "dds/transport/command_line.hpp"

#include <stdexcept>

namespace vtt::dds {

std::optional<std::string> consume_option(std::vector<std::string>& args, std::string_view flag) {
  std::optional<std::string> value;
  const std::string prefix = std::string(flag) + "=";
  for (std::size_t i = 1; i < args.size();) {
    const auto at = args.begin() + static_cast<std::ptrdiff_t>(i);
    if (args[i] == flag) {
      if (i + 1 >= args.size()) throw std::invalid_argument(std::string(flag) + " needs a value");
      value = args[i + 1];
      args.erase(at, at + 2);
    } else if (args[i].rfind(prefix, 0) == 0) {
      value = args[i].substr(prefix.size());
      args.erase(at);
    } else {
      ++i;
    }
  }
  return value;
}

}  // namespace vtt::dds
