#pragma once
/// Every node's status says which DDS implementation it runs on (key "dds", value "fastdds" or
/// "cyclonedds"), so that a monitor, `vtt_ros topic echo /diagnostics` or rqt shows it.
#include <string>
#include <string_view>

#include "dds/messages/standard.hpp"
#include "dds/transport/vendor.hpp"

namespace vtt::dds {

inline constexpr std::string_view kVendorStatusKey = "dds";

/// Adds kVendorStatusKey = to_string(vendor) to every status of `a`; returns `a`.
inline msg::DiagnosticArray with_vendor(msg::DiagnosticArray a, Vendor vendor) {
  for (msg::DiagnosticStatus& s : a.status) {
    s.values.push_back({std::string(kVendorStatusKey), std::string(to_string(vendor))});
  }
  return a;
}

}  // namespace vtt::dds
