#pragma once
/// Names of the QoS policies defined by the DDS specification (ids 0..22, the same in both
/// vendors), for incompatible-QoS events.
#include <string>

namespace vtt::dds::detail {

/// "RELIABILITY", "DEADLINE", ...; "POLICY_<id>" for an id outside the standard range.
std::string standard_qos_policy_name(int id);

}  // namespace vtt::dds::detail
