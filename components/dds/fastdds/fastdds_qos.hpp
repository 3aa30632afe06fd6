#pragma once
/// Mapping between vtt's vendor-neutral QoS/GUID types and Fast DDS 2.9's.
#include <fastdds/rtps/common/Guid.h>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

#include "dds/transport/guid.hpp"
#include "dds/transport/qos_profile.hpp"

namespace vtt::dds::fastdds {

/// Overwrites the policies QosProfile describes; everything else keeps the XML/default value.
void apply(const QosProfile& profile, eprosima::fastdds::dds::DataWriterQos& qos);
void apply(const QosProfile& profile, eprosima::fastdds::dds::DataReaderQos& qos);

Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& guid);

/// "RELIABILITY", "DEADLINE", ..., also for Fast DDS's own ids above the standard range.
std::string policy_name(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace vtt::dds::fastdds
