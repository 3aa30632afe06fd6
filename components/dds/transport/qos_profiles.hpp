#pragma once
/// Named QoS profiles loaded from YAML (config/qos/*.yaml). File format:
///
///   profiles:
///     default: {reliability: reliable, durability: volatile, history: keep_last, depth: 10}
///     tube:
///       base: default              # start from a profile defined earlier in the file
///       durability: transient_local
///       depth: 1
///     pose:
///       deadline: 50 ms            # "<number> <ns|us|ms|s>" or "infinite"
///       liveliness: automatic      # or manual_by_topic
///       lease: 500 ms
///       lifespan: infinite
///
/// Unknown keys, wrong types, bad values and unknown base profiles are vtt::config::ConfigError
/// ("file:line:column: profiles.tube.depth: ..."), like every other vtt configuration file.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "dds/transport/qos_profile.hpp"

namespace vtt::dds {

/// The profiles of one file, by name.
class QosProfiles {
 public:
  QosProfiles() = default;
  QosProfiles(std::string source, std::map<std::string, QosProfile, std::less<>> profiles);

  /// The profile called `name`; throws std::out_of_range naming the file and the known profiles.
  const QosProfile& at(std::string_view name) const;
  bool contains(std::string_view name) const { return profiles_.find(name) != profiles_.end(); }
  std::vector<std::string> names() const;
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::map<std::string, QosProfile, std::less<>> profiles_;
};

/// Loads profiles from a YAML file. Throws vtt::config::ConfigError (file:line:column and key
/// path) on any problem, including a missing or unreadable file.
QosProfiles load_qos_profiles(const std::string& path);

/// Same, from YAML text; `source` is the name used in error messages.
QosProfiles parse_qos_profiles(const std::string& yaml_text, const std::string& source);

/// Parses "20 ms", "1.5 s", "250us", "infinite" (= nullopt). Throws std::invalid_argument
/// naming the text when it has no unit, a negative or non-finite number, or an unknown unit.
OptionalDuration parse_duration(std::string_view text);

}  // namespace vtt::dds
