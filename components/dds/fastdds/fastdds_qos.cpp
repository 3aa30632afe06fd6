#include "dds/fastdds/fastdds_qos.hpp"

#include <algorithm>

#include "dds/transport/qos_policy_name.hpp"

namespace vtt::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;

namespace {

eprosima::fastrtps::Duration_t to_duration(const OptionalDuration& d) {
  if (!d) return eprosima::fastrtps::c_TimeInfinite;
  const auto ns = d->count();
  return {static_cast<std::int32_t>(ns / 1'000'000'000),
          static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

// The policies readers and writers share.
template <class Qos>
void apply_common(const QosProfile& p, Qos& qos) {
  qos.reliability().kind = p.reliability == Reliability::kReliable
                               ? fdds::RELIABLE_RELIABILITY_QOS
                               : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = p.durability == Durability::kVolatile
                              ? fdds::VOLATILE_DURABILITY_QOS
                              : fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = p.history == HistoryKind::kKeepLast ? fdds::KEEP_LAST_HISTORY_QOS
                                                           : fdds::KEEP_ALL_HISTORY_QOS;
  qos.history().depth = p.history_depth;
  if (p.history == HistoryKind::kKeepLast) {
    // Keep resource limits consistent with the depth (Fast DDS rejects depth > max samples).
    auto& limits = qos.resource_limits();
    limits.max_samples_per_instance = std::max(limits.max_samples_per_instance, p.history_depth);
    limits.max_samples = std::max(limits.max_samples, p.history_depth);
  }
  qos.deadline().period = to_duration(p.deadline);
  qos.lifespan().duration = to_duration(p.lifespan);
  qos.liveliness().kind = p.liveliness == Liveliness::kAutomatic
                              ? fdds::AUTOMATIC_LIVELINESS_QOS
                              : fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = to_duration(p.liveliness_lease);
  if (p.liveliness_lease) {
    // Assert liveliness well within the lease, as rmw_fastrtps does (2/3 of it).
    qos.liveliness().announcement_period = to_duration(*p.liveliness_lease * 2 / 3);
  } else {
    qos.liveliness().announcement_period = eprosima::fastrtps::c_TimeInfinite;
  }
  // Unbounded sequences: let the history grow with the sample instead of preallocating a maximum.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

}  // namespace

void apply(const QosProfile& profile, fdds::DataWriterQos& qos) {
  apply_common(profile, qos);
  // Fast DDS's default heartbeat period is 3 s: a reliable reader that missed the first
  // heartbeat (e.g. a Cyclone reader still matching) then waits up to 3 s for data that was
  // already sent (BENCHMARKS.md, "Figures behind code comments"). rmw_fastrtps uses 100 ms; so
  // do we.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
}

void apply(const QosProfile& profile, fdds::DataReaderQos& qos) { apply_common(profile, qos); }

Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Guid out{};
  std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), out.begin());
  std::copy(std::begin(guid.entityId.value), std::end(guid.entityId.value), out.begin() + 12);
  return out;
}

std::string policy_name(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY_ENFORCEMENT";
    default:
      return detail::standard_qos_policy_name(static_cast<int>(id));
  }
}

}  // namespace vtt::dds::fastdds
