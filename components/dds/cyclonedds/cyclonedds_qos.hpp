#pragma once
/// Mapping between vtt's vendor-neutral QoS/GUID types and Cyclone DDS 0.10's C API.
#include <dds/dds.h>

#include <memory>
#include <string>

#include "dds/transport/guid.hpp"
#include "dds/transport/qos_profile.hpp"

namespace vtt::dds::cyclonedds {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosHandle = std::unique_ptr<dds_qos_t, QosDeleter>;

/// A Cyclone QoS object with every policy of `profile` set. A transient-local profile also
/// sets the durability service history to the profile's history, so a Cyclone writer keeps
/// as many samples for late joiners as its history (Cyclone's default is only KEEP_LAST 1).
QosHandle make_qos(const QosProfile& profile);

/// The GUID of any Cyclone entity; throws std::runtime_error if Cyclone refuses.
Guid entity_guid(dds_entity_t entity);
Guid to_guid(const dds_guid_t& guid);

/// "RELIABILITY", "DEADLINE", ..., also for Cyclone's own ids above the standard range.
std::string policy_name(dds_qos_policy_id_t id);

/// Throws std::runtime_error("cyclonedds: <what>: <Cyclone's reason>") when rc < 0.
void check(dds_return_t rc, const std::string& what);

}  // namespace vtt::dds::cyclonedds
