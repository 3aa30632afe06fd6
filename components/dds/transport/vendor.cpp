#include "dds/transport/vendor.hpp"

#include <cstdlib>
#include <stdexcept>

#include "dds/transport/command_line.hpp"

namespace vtt::dds {

std::string_view to_string(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds";
}

Vendor parse_vendor(std::string_view text) {
  if (text == "fastdds" || text == "fastrtps" || text == "rmw_fastrtps_cpp" ||
      text == "rmw_fastrtps_dynamic_cpp") {
    return Vendor::kFastDds;
  }
  if (text == "cyclonedds" || text == "cyclone" || text == "rmw_cyclonedds_cpp") {
    return Vendor::kCycloneDds;
  }
  throw std::invalid_argument("unknown DDS vendor '" + std::string(text) +
                              "' (expected fastdds or cyclonedds)");
}

namespace {
// An environment variable's value, or empty when unset.
std::string_view env(const char* name) {
  const char* value = std::getenv(name);  // NOLINT(concurrency-mt-unsafe): read before threads
  return value == nullptr ? std::string_view{} : std::string_view{value};
}
}  // namespace

Vendor default_vendor() {
  for (const char* name : {"VTT_DDS_VENDOR", "RMW_IMPLEMENTATION"}) {
    const std::string_view value = env(name);
    if (value.empty()) continue;
    try {
      return parse_vendor(value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(name) + ": " + e.what());
    }
  }
  return Vendor::kCycloneDds;
}

Vendor consume_vendor_arg(std::vector<std::string>& args) {
  const std::optional<std::string> value = consume_option(args, "--dds");
  return value ? parse_vendor(*value) : default_vendor();
}

}  // namespace vtt::dds
