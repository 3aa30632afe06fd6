#include "dds/transport/qos_profile.hpp"

namespace vtt::dds {

std::string_view to_string(Reliability value) {
  return value == Reliability::kReliable ? "reliable" : "best_effort";
}
std::string_view to_string(Durability value) {
  return value == Durability::kVolatile ? "volatile" : "transient_local";
}
std::string_view to_string(HistoryKind value) {
  return value == HistoryKind::kKeepLast ? "keep_last" : "keep_all";
}
std::string_view to_string(Liveliness value) {
  return value == Liveliness::kAutomatic ? "automatic" : "manual_by_topic";
}

}  // namespace vtt::dds
