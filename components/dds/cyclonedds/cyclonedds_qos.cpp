#include "dds/cyclonedds/cyclonedds_qos.hpp"

#include <algorithm>
#include <stdexcept>

#include "dds/transport/qos_policy_name.hpp"

namespace vtt::dds::cyclonedds {

namespace {

dds_duration_t to_duration(const OptionalDuration& d) { return d ? d->count() : DDS_INFINITY; }

// How long a reliable writer may block on a full history (KEEP_ALL): ROS's default.
constexpr dds_duration_t kMaxBlocking = DDS_MSECS(100);

}  // namespace

QosHandle make_qos(const QosProfile& p) {
  QosHandle qos(dds_create_qos());
  dds_qset_reliability(qos.get(),
                       p.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                               : DDS_RELIABILITY_BEST_EFFORT,
                       kMaxBlocking);
  const bool transient = p.durability == Durability::kTransientLocal;
  dds_qset_durability(qos.get(),
                      transient ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  const dds_history_kind_t history =
      p.history == HistoryKind::kKeepLast ? DDS_HISTORY_KEEP_LAST : DDS_HISTORY_KEEP_ALL;
  dds_qset_history(qos.get(), history, p.history_depth);
  if (transient) {
    dds_qset_durability_service(qos.get(), 0, history, p.history_depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  dds_qset_deadline(qos.get(), to_duration(p.deadline));
  dds_qset_lifespan(qos.get(), to_duration(p.lifespan));
  dds_qset_liveliness(qos.get(),
                      p.liveliness == Liveliness::kAutomatic ? DDS_LIVELINESS_AUTOMATIC
                                                             : DDS_LIVELINESS_MANUAL_BY_TOPIC,
                      to_duration(p.liveliness_lease));
  return qos;
}

Guid entity_guid(dds_entity_t entity) {
  dds_guid_t guid{};
  check(dds_get_guid(entity, &guid), "dds_get_guid");
  return to_guid(guid);
}

Guid to_guid(const dds_guid_t& guid) {
  Guid out{};
  std::copy(std::begin(guid.v), std::end(guid.v), out.begin());
  return out;
}

std::string policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_PROPERTY_QOS_POLICY_ID:
      return "PROPERTY";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY_ENFORCEMENT";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    default:
      return detail::standard_qos_policy_name(static_cast<int>(id));
  }
}

void check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("cyclonedds: " + what + ": " + dds_strretcode(rc));
}

}  // namespace vtt::dds::cyclonedds
