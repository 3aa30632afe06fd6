#pragma once
/// How to create a Participant: vendor, domain, ROS node identity and vendor configuration.
#include <string>
#include <vector>

#include "dds/transport/vendor.hpp"

namespace vtt::dds {

struct ParticipantOptions {
  Vendor vendor = Vendor::kCycloneDds;
  int domain_id = 0;                 ///< 0..232 (the RTPS port formula's limit)
  std::string node_name = "vtt";     ///< ROS node name (participant name in logs/tools)
  std::string node_namespace = "/";  ///< ROS namespace; relative topic names resolve against it
  /// Vendor configuration file: Fast DDS XML profiles or Cyclone DDS XML. "{vendor}" in it is
  /// replaced by "fastdds" / "cyclonedds", so one setting can serve processes on either vendor.
  /// Empty: the vendor's own environment applies (FASTRTPS_DEFAULT_PROFILES_FILE,
  /// CYCLONEDDS_URI) or its built-in defaults.
  std::string config_file;
};

/// Options from the environment, as ROS 2 would take them: vendor from VTT_DDS_VENDOR /
/// RMW_IMPLEMENTATION (default cyclonedds), domain from ROS_DOMAIN_ID (default 0), config file
/// from VTT_DDS_CONFIG. Throws std::invalid_argument naming a variable with a bad value.
ParticipantOptions participant_options_from_environment(std::string node_name,
                                                        std::string node_namespace = "/");

/// config_file with "{vendor}" substituted for options.vendor; empty if none given.
std::string resolved_config_file(const ParticipantOptions& options);

/// Consumes "--dds <vendor>", "--domain <id>" and "--dds-config <file>" from args (keeping
/// args[0]) and applies them over `options`. Throws std::invalid_argument for bad values.
void consume_participant_args(std::vector<std::string>& args, ParticipantOptions& options);

}  // namespace vtt::dds
