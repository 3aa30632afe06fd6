#pragma once
/// Command line of dds_probe (see kProbeUsage).
#include <string>
#include <vector>

#include "dds/transport/participant_options.hpp"
#include "tools/dds_probe/probe_samples.hpp"

namespace vtt::probe {

extern const char* const kProbeUsage;

enum class Role { kWriter, kReader };

struct ProbeOptions {
  dds::ParticipantOptions participant;
  Role role = Role::kReader;
  std::vector<std::string> types;  ///< short names: "Tube", "PoseStamped", ...
  std::string topic = "/vtt_probe";
  std::string qos_file;
  std::string profile = "default";
  int count = 3;  ///< writer: samples written; reader: valid samples expected per type
  int period_ms = 10;
  double wait_match_s = 10;         ///< writer: wait for a matched reader first (0: write at once)
  double linger_s = 5;              ///< writer: stay alive after writing (ends once readers left)
  std::vector<Corruption> corrupt;  ///< writer: kinds applied to samples 1, 2, ...
  std::size_t large_boxes = 0;      ///< Tube only: write/expect make_large_tube(i, boxes)
  int rejects = 0;                  ///< reader: rejected samples expected per type
  int deadline_misses = 0;          ///< reader: misses expected after the last expected sample
  bool wait_incompatible = false;   ///< either role: succeed on an incompatible-QoS event
  bool wait_liveliness_lost = false;  ///< reader: succeed once a writer is reported not alive
  double timeout_s = 20;
  int settle_ms = 300;  ///< reader: keep listening this long after success, to catch extras
  int max_index = 64;   ///< reader: indices searched when matching a received sample
};

/// Parses argv (argv[0] excluded). Throws std::invalid_argument with a message for the user.
/// Sets `help` and returns early for --help.
ProbeOptions parse_probe_options(std::vector<std::string> args, bool& help);

/// Every type the probe knows, in a fixed order.
std::vector<std::string> all_probe_types();

}  // namespace vtt::probe
