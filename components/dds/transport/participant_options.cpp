#include "dds/transport/participant_options.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include "dds/transport/command_line.hpp"

namespace vtt::dds {

namespace {

int parse_domain(std::string_view text, std::string_view what) {
  int id = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc{} || end != text.data() + text.size() || id < 0 || id > 232) {
    throw std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                                "' is not a DDS domain id (0..232)");
  }
  return id;
}

const char* env(const char* name) {
  return std::getenv(name);  // NOLINT(concurrency-mt-unsafe): read at start-up
}

}  // namespace

ParticipantOptions participant_options_from_environment(std::string node_name,
                                                        std::string node_namespace) {
  ParticipantOptions options;
  options.vendor = default_vendor();
  options.node_name = std::move(node_name);
  options.node_namespace = std::move(node_namespace);
  if (const char* domain = env("ROS_DOMAIN_ID"); domain != nullptr && *domain != '\0') {
    options.domain_id = parse_domain(domain, "ROS_DOMAIN_ID");
  }
  if (const char* config = env("VTT_DDS_CONFIG"); config != nullptr) options.config_file = config;
  return options;
}

std::string resolved_config_file(const ParticipantOptions& options) {
  std::string path = options.config_file;
  static constexpr std::string_view kPlaceholder = "{vendor}";
  for (std::size_t at = path.find(kPlaceholder); at != std::string::npos;
       at = path.find(kPlaceholder, at)) {
    const std::string_view name = to_string(options.vendor);
    path.replace(at, kPlaceholder.size(), name);
    at += name.size();
  }
  return path;
}

void consume_participant_args(std::vector<std::string>& args, ParticipantOptions& options) {
  if (const auto vendor = consume_option(args, "--dds")) options.vendor = parse_vendor(*vendor);
  if (const auto domain = consume_option(args, "--domain")) {
    options.domain_id = parse_domain(*domain, "--domain");
  }
  if (const auto config = consume_option(args, "--dds-config")) options.config_file = *config;
}

}  // namespace vtt::dds
