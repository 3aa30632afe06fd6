#include "dds/transport/qos_profiles.hpp"

#include <charconv>
#include <cmath>

#include "config/config_node.hpp"
#include "config/yaml_loader.hpp"

namespace vtt::dds {

QosProfiles::QosProfiles(std::string source,
                         std::map<std::string, QosProfile, std::less<>> profiles)
    : source_(std::move(source)), profiles_(std::move(profiles)) {}

const QosProfile& QosProfiles::at(std::string_view name) const {
  const auto it = profiles_.find(name);
  if (it != profiles_.end()) return it->second;
  std::string known;
  for (const auto& [n, p] : profiles_) known += (known.empty() ? "" : ", ") + n;
  throw std::out_of_range(source_ + ": no QoS profile '" + std::string(name) +
                          "' (known: " + known + ")");
}

std::vector<std::string> QosProfiles::names() const {
  std::vector<std::string> out;
  out.reserve(profiles_.size());
  for (const auto& [n, p] : profiles_) out.push_back(n);
  return out;
}

OptionalDuration parse_duration(std::string_view text) {
  if (text == "infinite") return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || !std::isfinite(value) || value < 0) {
    throw std::invalid_argument("'" + std::string(text) +
                                "' is not a duration (expected e.g. '20 ms' or 'infinite')");
  }
  std::string_view unit(end, static_cast<std::size_t>(text.data() + text.size() - end));
  while (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  double scale = 0;
  if (unit == "ns") {
    scale = 1;
  } else if (unit == "us") {
    scale = 1e3;
  } else if (unit == "ms") {
    scale = 1e6;
  } else if (unit == "s") {
    scale = 1e9;
  } else {
    throw std::invalid_argument("'" + std::string(text) + "' needs a unit: ns, us, ms or s");
  }
  const double ns = value * scale;
  if (ns > 1e18) throw std::invalid_argument("'" + std::string(text) + "' is too long");
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(ns)));
}

namespace {

using config::ConfigNode;

template <class Enum>
Enum read_enum(const ConfigNode& node,
               std::initializer_list<std::pair<std::string_view, Enum>> options) {
  const std::string text = node.as_string();
  std::string expected;
  for (const auto& [name, value] : options) {
    if (text == name) return value;
    expected += (expected.empty() ? "" : " | ") + std::string(name);
  }
  node.fail("expected one of " + expected + ", got '" + text + "'");
}

OptionalDuration read_duration(const ConfigNode& node) {
  try {
    return parse_duration(node.as_string());
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

void apply_key(const std::string& key, const ConfigNode& value, QosProfile& p) {
  if (key == "reliability") {
    p.reliability = read_enum<Reliability>(
        value, {{"reliable", Reliability::kReliable}, {"best_effort", Reliability::kBestEffort}});
  } else if (key == "durability") {
    p.durability = read_enum<Durability>(value, {{"volatile", Durability::kVolatile},
                                                 {"transient_local", Durability::kTransientLocal}});
  } else if (key == "history") {
    p.history = read_enum<HistoryKind>(
        value, {{"keep_last", HistoryKind::kKeepLast}, {"keep_all", HistoryKind::kKeepAll}});
  } else if (key == "depth") {
    p.history_depth = value.as<std::int32_t>();
    if (p.history_depth < 1) value.fail("expected a depth >= 1, got " + value.describe());
  } else if (key == "deadline") {
    p.deadline = read_duration(value);
  } else if (key == "lifespan") {
    p.lifespan = read_duration(value);
  } else if (key == "lease") {
    p.liveliness_lease = read_duration(value);
  } else if (key == "liveliness") {
    p.liveliness = read_enum<Liveliness>(value, {{"automatic", Liveliness::kAutomatic},
                                                 {"manual_by_topic", Liveliness::kManualByTopic}});
  }
}

QosProfile read_profile(const ConfigNode& node,
                        const std::map<std::string, QosProfile, std::less<>>& earlier) {
  if (!node.is_map() && !node.is_null()) {
    node.fail("a profile must be a mapping of QoS keys, got " + node.describe());
  }
  node.expect_only({"base", "reliability", "durability", "history", "depth", "deadline", "lifespan",
                    "liveliness", "lease"});
  QosProfile profile;
  if (const auto base = node.find("base")) {
    const std::string base_name = base->as_string();
    const auto it = earlier.find(base_name);
    if (it == earlier.end()) base->fail("no profile '" + base_name + "' defined before this one");
    profile = it->second;
  }
  for (const auto& [key, value] : node.entries()) apply_key(key, value, profile);
  return profile;
}

QosProfiles read_profiles(const ConfigNode& root) {
  root.expect_only({"profiles"});
  std::map<std::string, QosProfile, std::less<>> profiles;
  for (const auto& [name, node] : root.at("profiles").entries()) {
    profiles.emplace(name, read_profile(node, profiles));
  }
  return QosProfiles(root.file(), std::move(profiles));
}

}  // namespace

QosProfiles parse_qos_profiles(const std::string& yaml_text, const std::string& source) {
  return read_profiles(config::parse_yaml_text(yaml_text, source));
}

QosProfiles load_qos_profiles(const std::string& path) {
  return read_profiles(config::load_yaml_file(path));
}

}  // namespace vtt::dds
