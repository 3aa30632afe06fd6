#pragma once
/// Vendor-neutral DDS QoS for one endpoint, as ROS 2 describes it (reference: ros2-interop.md).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>

namespace vtt::dds {

enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };
enum class HistoryKind { kKeepLast, kKeepAll };
enum class Liveliness { kAutomatic, kManualByTopic };

/// Durations in nanoseconds; std::nullopt means infinite (DDS's default for deadline, lifespan
/// and liveliness lease).
using OptionalDuration = std::optional<std::chrono::nanoseconds>;

/// QoS of a writer or a reader. Defaults are ROS 2's "default" profile: KEEP_LAST 10, RELIABLE,
/// VOLATILE, no deadline, no lifespan, automatic liveliness with an infinite lease.
/// A transient-local writer keeps `history_depth` samples for late joiners (both vendors).
struct QosProfile {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  HistoryKind history = HistoryKind::kKeepLast;
  std::int32_t history_depth = 10;  ///< used with kKeepLast; >= 1
  OptionalDuration deadline;  ///< max period between samples; reader: requested, writer: offered
  OptionalDuration lifespan;  ///< writer: samples older than this are not delivered
  Liveliness liveliness = Liveliness::kAutomatic;
  OptionalDuration liveliness_lease;
  friend bool operator==(const QosProfile&, const QosProfile&) = default;
};

std::string_view to_string(Reliability value);
std::string_view to_string(Durability value);
std::string_view to_string(HistoryKind value);
std::string_view to_string(Liveliness value);

}  // namespace vtt::dds
