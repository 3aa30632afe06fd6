#pragma once
/// Which DDS implementation a process uses, chosen at run time like ROS 2's RMW_IMPLEMENTATION.
#include <string>
#include <string_view>
#include <vector>

namespace vtt::dds {

/// The DDS implementations vtt can run on. Both interoperate on the wire.
enum class Vendor { kFastDds, kCycloneDds };

/// "fastdds" or "cyclonedds": the name used on command lines, in file names and in logs.
std::string_view to_string(Vendor vendor);

/// Parses "fastdds" / "cyclonedds", and ROS's "rmw_fastrtps_cpp" / "rmw_cyclonedds_cpp"
/// (also "fastrtps", "cyclone"). Throws std::invalid_argument naming the offending text.
Vendor parse_vendor(std::string_view text);

/// The vendor from the environment: VTT_DDS_VENDOR, else RMW_IMPLEMENTATION, else Cyclone DDS.
/// Throws std::invalid_argument (naming the variable) when a set variable holds an unknown name.
Vendor default_vendor();

/// Removes "--dds <vendor>" or "--dds=<vendor>" from args (args[0] is the program name and is
/// kept) and returns the vendor it names, or default_vendor() when absent.
/// Throws std::invalid_argument for a missing or unknown value.
Vendor consume_vendor_arg(std::vector<std::string>& args);

}  // namespace vtt::dds
