#pragma once
// Shared helpers of the multi-process transport tests: start dds_probe with the loopback-only
// vendor configuration, a test QoS file and a domain id of its own.
#include <string>
#include <vector>

#include "probe_process.hpp"

namespace vtt::test {

/// "fastdds" / "cyclonedds".
using VendorName = std::string;

/// Arguments every probe gets: vendor, domain, loopback config, QoS file.
std::vector<std::string> probe_base_args(const VendorName& vendor, int domain);

/// Starts dds_probe with probe_base_args + `args`.
std::unique_ptr<ProbeProcess> start_probe(const VendorName& vendor, int domain,
                                          const std::vector<std::string>& args);

/// The probe's "index=N" values on "sample <type>" lines, in order (-1 for "nomatch").
std::vector<int> sample_indices(const ProbeProcess& probe, const std::string& type);

/// The vendor pairs (writer, reader) every cross-vendor test runs.
struct VendorPair {
  VendorName writer;
  VendorName reader;
};
std::string pair_name(const VendorPair& pair);

}  // namespace vtt::test
