#pragma once
// Cyclone DDS's own ping-pong (`ddsperf`, Debian package cyclonedds-tools) as the reference for
// the transport: `ddsperf pong` and `ddsperf ping <rate>Hz size <bytes>` on the same domain and
// vendor configuration, at the control rate, as two processes.
#include <cstddef>
#include <optional>
#include <string>

namespace vtt::bench {

struct DdsperfResult {
  std::optional<double> median_us;  ///< median of ddsperf's per-second round-trip medians
  std::size_t seconds = 0;          ///< per-second reports used
  std::string note;                 ///< why there is no figure, when there is none
};

/// Runs ping/pong for about duration_s at rate_hz with samples of size_bytes, Cyclone configured
/// by cyclone_config (a file path; empty: Cyclone's defaults).
DdsperfResult run_ddsperf(int domain, std::size_t size_bytes, double rate_hz, double duration_s,
                          const std::string& cyclone_config);

}  // namespace vtt::bench
