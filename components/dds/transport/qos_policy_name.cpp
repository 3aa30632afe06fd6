#include "dds/transport/qos_policy_name.hpp"

#include <array>
#include <string_view>

namespace vtt::dds::detail {

std::string standard_qos_policy_name(int id) {
  static constexpr std::array<std::string_view, 23> kNames = {"INVALID",
                                                              "USER_DATA",
                                                              "DURABILITY",
                                                              "PRESENTATION",
                                                              "DEADLINE",
                                                              "LATENCY_BUDGET",
                                                              "OWNERSHIP",
                                                              "OWNERSHIP_STRENGTH",
                                                              "LIVELINESS",
                                                              "TIME_BASED_FILTER",
                                                              "PARTITION",
                                                              "RELIABILITY",
                                                              "DESTINATION_ORDER",
                                                              "HISTORY",
                                                              "RESOURCE_LIMITS",
                                                              "ENTITY_FACTORY",
                                                              "WRITER_DATA_LIFECYCLE",
                                                              "READER_DATA_LIFECYCLE",
                                                              "TOPIC_DATA",
                                                              "GROUP_DATA",
                                                              "TRANSPORT_PRIORITY",
                                                              "LIFESPAN",
                                                              "DURABILITY_SERVICE"};
  if (id >= 0 && id < static_cast<int>(kNames.size())) {
    return std::string(kNames[static_cast<std::size_t>(id)]);
  }
  return "POLICY_" + std::to_string(id);
}

}  // namespace vtt::dds::detail
